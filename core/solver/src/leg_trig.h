#pragma once
// One leg configuration's sines and cosines, shared by every per-frame computation that
// needs them (forward kinematics, Jacobian, joint positions).

#include <glm/vec2.hpp>

#include "fast_trig.h"
#include "gaitscope/solver/kinematics.h"

namespace gaitscope::solver::detail {

struct LegTrig {
  SinCos thigh{0.0, 1.0}; ///< of θ
  SinCos shank{0.0, 1.0}; ///< of θ − ζ, the shank's angle from the vertical
  LegTrig() = default;    ///< the straight vertical leg
  explicit LegTrig(const LegAngles& q)
      : thigh(sinCos(q.hipAngle)), shank(sinCos(q.hipAngle - q.kneeFlexion)) {}
  /// sin ζ = sin(θ − (θ − ζ)), with no further trigonometry.
  double sinKnee() const { return thigh.sin * shank.cos - thigh.cos * shank.sin; }
  /// cos ζ = cos(θ − (θ − ζ)).
  double cosKnee() const { return thigh.cos * shank.cos + thigh.sin * shank.sin; }
};

/// solveFootTarget that starts from known trigonometry and returns the final one, so the
/// per-frame path evaluates each configuration once (defined in kinematics.cpp).
IkSolution solveFootTarget(const LegGeometry& leg, const LegAngles& start, const LegTrig& startTrig,
                           glm::dvec2 footTarget, double singularThreshold, double tolerance,
                           LegTrig& finalTrig);
/// describeLeg from known trigonometry.
LegFrame describeLeg(const LegGeometry& leg, const LegAngles& q, const LegTrig& trig,
                     double singularThreshold);

inline glm::dvec2 knee(const LegGeometry& leg, const LegTrig& t) {
  return {leg.upper * t.thigh.sin, -leg.upper * t.thigh.cos};
}

inline glm::dvec2 foot(const LegGeometry& leg, const LegTrig& t) {
  return {leg.upper * t.thigh.sin + leg.lower * t.shank.sin,
          -leg.upper * t.thigh.cos - leg.lower * t.shank.cos};
}

} // namespace gaitscope::solver::detail
