#include "body.h"

#include <cmath>

#include "leg_trig.h"

namespace gaitscope::body {

glm::dvec3 forwardOf(double heading) {
  return {std::cos(heading), 0.0, -std::sin(heading)};
}
glm::dvec3 rightOf(double heading) {
  return {std::sin(heading), 0.0, std::cos(heading)};
}

std::array<glm::dvec3, kJointCount> jointPositions(const GaitParameters& p, glm::dvec2 hip,
                                                   const std::array<LegAngles, 2>& legs,
                                                   const std::array<detail::LegTrig, 2>& trig,
                                                   const Placement& placement) {
  const LegGeometry leg{p.upperLegLength, p.lowerLegLength};
  const BodyDimensions& b = p.body;
  const detail::SinCos yaw = detail::sinCos(placement.heading);
  const glm::dvec3 forward(yaw.cos, 0.0, -yaw.sin);
  const glm::dvec3 right(yaw.sin, 0.0, yaw.cos);
  // Local (forward offset from the hip point, height, lateral offset to the right) → world.
  auto place = [&](double forwardOffset, double height, double lateral) {
    return placement.pelvisGround + (hip.x + forwardOffset) * forward +
           glm::dvec3(0.0, height, 0.0) + lateral * right;
  };
  std::array<glm::dvec3, kJointCount> joints{};
  auto set = [&](Joint j, glm::dvec3 position) { joints[index(j)] = position; };

  const double halfHip = 0.5 * b.hipWidth;
  set(Joint::Pelvis, place(0.0, hip.y, 0.0));
  const std::array<double, 2> lateral = {halfHip, -halfHip};
  const std::array<Joint, 2> hips = {Joint::HipR, Joint::HipL};
  const std::array<Joint, 2> knees = {Joint::KneeR, Joint::KneeL};
  const std::array<Joint, 2> feet = {Joint::FootR, Joint::FootL};
  for (int side = 0; side < 2; ++side) {
    const glm::dvec2 knee = detail::knee(leg, trig[side]);
    const glm::dvec2 foot = detail::foot(leg, trig[side]);
    set(hips[side], place(0.0, hip.y, lateral[side]));
    set(knees[side], place(knee.x, hip.y + knee.y, lateral[side]));
    set(feet[side], place(foot.x, hip.y + foot.y, lateral[side]));
  }
  const double neckHeight = hip.y + b.torsoLength;
  set(Joint::Neck, place(0.0, neckHeight, 0.0));
  set(Joint::Head, place(0.0, neckHeight + b.neckLength + b.headRadius, 0.0));
  // Arms swing against the legs: each arm follows the opposite thigh.
  const double halfShoulder = 0.5 * b.shoulderWidth;
  const std::array<Joint, 2> shoulders = {Joint::ShoulderR, Joint::ShoulderL};
  const std::array<Joint, 2> hands = {Joint::HandR, Joint::HandL};
  const std::array<double, 2> shoulderLateral = {halfShoulder, -halfShoulder};
  for (int side = 0; side < 2; ++side) {
    const detail::SinCos arm = detail::sinCos(b.armSwingGain * legs[1 - side].hipAngle);
    set(shoulders[side], place(0.0, neckHeight, shoulderLateral[side]));
    set(hands[side],
        place(b.armLength * arm.sin, neckHeight - b.armLength * arm.cos, shoulderLateral[side]));
  }
  return joints;
}

} // namespace gaitscope::body
