#include "body.h"

#include <cmath>

#include "leg_trig.h"

using namespace gaitscope::params;

namespace gaitscope::solver {

glm::dvec3 forwardOf(double heading) {
  return {std::cos(heading), 0.0, -std::sin(heading)};
}
glm::dvec3 rightOf(double heading) {
  return {std::sin(heading), 0.0, std::cos(heading)};
}

namespace body {

void jointPositions(const GaitParameters& p, glm::dvec2 hip, const std::array<LegAngles, 2>& legs,
                    const std::array<detail::LegTrig, 2>& trig, const Placement& placement,
                    std::array<glm::dvec3, kJointCount>& joints) {
  const LegGeometry leg{p.upperLegLength, p.lowerLegLength};
  const BodyDimensions& b = p.body;
  const double cosYaw = placement.yaw.cos, sinYaw = placement.yaw.sin;
  const double baseX = placement.pelvisGround.x, baseZ = placement.pelvisGround.z;
  // Local (forward offset from the hip point, height, lateral offset to the right) → world:
  // forward = (cos ψ, 0, −sin ψ), right = (sin ψ, 0, cos ψ).
  auto set = [&](Joint j, double forwardOffset, double height, double lateral) {
    const double ahead = hip.x + forwardOffset;
    joints[index(j)] = glm::dvec3(baseX + ahead * cosYaw + lateral * sinYaw, height,
                                  baseZ - ahead * sinYaw + lateral * cosYaw);
  };

  const double halfHip = 0.5 * b.hipWidth;
  set(Joint::Pelvis, 0.0, hip.y, 0.0);
  const std::array<double, 2> lateral = {halfHip, -halfHip};
  const std::array<Joint, 2> hips = {Joint::HipR, Joint::HipL};
  const std::array<Joint, 2> knees = {Joint::KneeR, Joint::KneeL};
  const std::array<Joint, 2> feet = {Joint::FootR, Joint::FootL};
  for (int side = 0; side < 2; ++side) {
    const glm::dvec2 knee = detail::knee(leg, trig[side]);
    const glm::dvec2 foot = detail::foot(leg, trig[side]);
    set(hips[side], 0.0, hip.y, lateral[side]);
    set(knees[side], knee.x, hip.y + knee.y, lateral[side]);
    set(feet[side], foot.x, hip.y + foot.y, lateral[side]);
  }
  const double neckHeight = hip.y + b.torsoLength;
  set(Joint::Neck, 0.0, neckHeight, 0.0);
  set(Joint::Head, 0.0, neckHeight + b.neckLength + b.headRadius, 0.0);
  // Arms swing against the legs: each arm follows the opposite thigh.
  const double halfShoulder = 0.5 * b.shoulderWidth;
  const std::array<Joint, 2> shoulders = {Joint::ShoulderR, Joint::ShoulderL};
  const std::array<Joint, 2> hands = {Joint::HandR, Joint::HandL};
  const std::array<double, 2> shoulderLateral = {halfShoulder, -halfShoulder};
  for (int side = 0; side < 2; ++side) {
    const detail::SinCos arm = detail::sinCos(b.armSwingGain * legs[1 - side].hipAngle);
    set(shoulders[side], 0.0, neckHeight, shoulderLateral[side]);
    set(hands[side], b.armLength * arm.sin, neckHeight - b.armLength * arm.cos,
        shoulderLateral[side]);
  }
}

} // namespace body
} // namespace gaitscope::solver
