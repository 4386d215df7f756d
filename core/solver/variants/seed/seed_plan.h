#pragma once
// The designed targets of each state, in closed form, shared by validation (which checks
// every target before any frame is solved) and the walk (which tracks them). Sagittal 2D
// coordinates of the current walk: (forward, up), metres; angles in radians.

#include <cmath>
#include <numbers>

#include <glm/vec2.hpp>

#include "gaitscope/params/parameters.h"
#include "gaitscope/params/units.h"
#include "gaitscope/solver/kinematics.h"
#include "walk_body.h"

namespace gaitscope::solver::plan {

using params::degrees;
using params::radians;
using solver::blend;
using solver::standingPose;

inline LegGeometry legGeometry(const params::GaitParameters& p) {
  return {p.upperLegLength, p.lowerLegLength};
}

/// The lifted pose at the end of States 1/4: thigh at θmax, shank vertical.
inline LegAngles liftedPose(const params::GaitParameters& p) {
  const double thetaMax = radians(p.thetaMaxDeg);
  return {thetaMax, thetaMax};
}

/// Lean α of the stance leg from the ground after `frameInState` frames of State 2/5 (eq. 9).
inline double leanAngle(const params::GaitParameters& p, int frameInState) {
  const double t = frameInState * p.timeStep;
  return radians(p.lean.c2DegPerS2 * t * t + p.lean.c1DegPerS * t + p.lean.c0Deg);
}

/// Hip relative to the stance foot in States 2/5 (corrected eq. 10, straight stance leg).
inline glm::dvec2 leaningHipOverFoot(const params::GaitParameters& p, int frameInState) {
  const double alpha = leanAngle(p, frameInState);
  const double leg = p.upperLegLength + p.lowerLegLength;
  return {leg * std::cos(alpha), leg * std::sin(alpha)};
}

/// Angles of the straight stance leg leaning at α: θ = α − 90°, ζ = 0.
inline LegAngles leaningStanceAngles(const params::GaitParameters& p, int frameInState) {
  return {leanAngle(p, frameInState) - std::numbers::pi / 2.0, 0.0};
}

/// What the stepping foot's line in States 2/5 depends on besides the frame: computed once
/// for all the frames of a state (the same numbers as computing it per frame).
struct SteppingLine {
  glm::dvec2 hipStart; ///< the hip over the stance foot at the start of the state
  glm::dvec2 start;    ///< the swing foot in the lifted pose
  glm::dvec2 target;   ///< the step target (s, 0)
  double hipTravel;    ///< the hip's forward travel over the state
};
inline SteppingLine steppingLine(const params::GaitParameters& p) {
  const glm::dvec2 hipStart = leaningHipOverFoot(p, 0);
  return {hipStart, hipStart + footRelativeToHip(legGeometry(p), liftedPose(p)),
          glm::dvec2(p.stepLength, 0.0), leaningHipOverFoot(p, p.stepsPerState).x - hipStart.x};
}

/// Swing foot relative to the stance foot in States 2/5: a straight line from the lifted
/// pose to the step target (s, 0), advanced in step with the hip's forward travel (not
/// uniformly in time), so the foot never runs ahead of what the lean lets the leg reach.
/// `hipOverFoot` is leaningHipOverFoot(p, frameInState).
inline glm::dvec2 steppingFootOverStanceFoot(const params::GaitParameters& p,
                                             const SteppingLine& line, int frameInState,
                                             glm::dvec2 hipOverFoot) {
  const double tau =
      frameInState >= p.stepsPerState ? 1.0 : (hipOverFoot.x - line.hipStart.x) / line.hipTravel;
  return line.start + tau * (line.target - line.start);
}
inline glm::dvec2 steppingFootOverStanceFoot(const params::GaitParameters& p, int frameInState) {
  return steppingFootOverStanceFoot(p, steppingLine(p), frameInState,
                                    leaningHipOverFoot(p, frameInState));
}

/// Exact two-link IK on the ζ ≥ 0 branch (used to plan and validate, never per frame).
/// Returns false when the point is out of reach.
inline bool analyticFootIk(const LegGeometry& leg, glm::dvec2 footOverHip, LegAngles& out) {
  const double distance2 = glm::dot(footOverHip, footOverHip);
  const double cosKnee =
      (distance2 - leg.upper * leg.upper - leg.lower * leg.lower) / (2.0 * leg.upper * leg.lower);
  if (cosKnee > 1.0 || cosKnee < -1.0) {
    return false;
  }
  out.kneeFlexion = std::acos(cosKnee);
  // Direction of the tip from the downward vertical, minus the offset the bent knee adds.
  const double tipDirection = std::atan2(footOverHip.x, -footOverHip.y);
  const double offset = std::atan2(-leg.lower * std::sin(out.kneeFlexion),
                                   leg.upper + leg.lower * std::cos(out.kneeFlexion));
  out.hipAngle = tipDirection - offset;
  return true;
}

/// Landing pose of the stepping leg at the end of State 2/5.
inline bool landingPose(const params::GaitParameters& p, LegAngles& out) {
  const int n = p.stepsPerState;
  return analyticFootIk(legGeometry(p), steppingFootOverStanceFoot(p, n) - leaningHipOverFoot(p, n),
                        out);
}

/// Swing leg of States 3/6 after `frameInState` frames: pulled forward by fixed increments
/// from the straight trailing leg at the end of the lean.
inline LegAngles pulledSwingAngles(const params::GaitParameters& p, int frameInState) {
  const LegAngles trailing = leaningStanceAngles(p, p.stepsPerState);
  return {trailing.hipAngle + frameInState * radians(p.swingDthetaDeg),
          trailing.kneeFlexion + frameInState * radians(p.swingDzetaDeg)};
}

} // namespace gaitscope::solver::plan
