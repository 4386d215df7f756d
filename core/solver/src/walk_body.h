#pragma once
// The walking figure in the sagittal plane of the current walk, and the leg solving every
// model variant shares: what a PhaseStepper moves (variants/<name>/), and what the walk's
// sequencing (walk.cpp) reads and publishes. Private to the solver library.

#include <array>
#include <string>

#include <glm/vec2.hpp>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/kinematics.h"
#include "gaitscope/solver/model_variant.h"
#include "leg_trig.h"

namespace gaitscope::solver {

/// The straight standing leg: thigh vertical, knee straight.
inline LegAngles standingPose() {
  return {0.0, 0.0};
}

/// Linear blend of two leg configurations, τ ∈ [0, 1].
inline LegAngles blend(const LegAngles& from, const LegAngles& to, double tau) {
  return {from.hipAngle + tau * (to.hipAngle - from.hipAngle),
          from.kneeFlexion + tau * (to.kneeFlexion - from.kneeFlexion)};
}

/// "right" or "left", for messages.
inline const char* sideName(int side) {
  return side == static_cast<int>(Side::Right) ? "right" : "left";
}

class WalkBody {
public:
  static constexpr int R = static_cast<int>(Side::Right);
  static constexpr int L = static_cast<int>(Side::Left);
  /// A corrected solve that misses its target by more than this has lost reach.
  static constexpr double kReachTolerance = 1e-9;

  /// Standing at rest: hip above both feet at the origin, legs straight.
  explicit WalkBody(const params::GaitParameters& parameters);

  params::GaitParameters p; ///< held by value, so that a simulator copies member-wise
  LegGeometry leg;

  // Sagittal state of the current walk (forward, up), metres / radians.
  glm::dvec2 hip{0.0};
  std::array<glm::dvec2, 2> feet{}; ///< last planted position of each foot
  std::array<LegAngles, 2> angles{};
  std::array<detail::LegTrig, 2> trig{}; ///< sines and cosines of `angles`, kept in step
  std::array<LegFrame, 2> legFrames{};   ///< each leg's readouts (stance set by the walk)

  // Where the walk is (kept by walk.cpp).
  int frameIndex = 0;                    ///< the frame being solved
  int state = 0;                         ///< its FrameData::state (0 outside the cycle)
  int frameInPhase = 0;                  ///< its frame in the phase (or the stop, the turn), from 1
  std::array<LegAngles, 2> phaseStart{}; ///< angles when the current phase began

  /// Corrected solver: track a foot target (relative to the hip) exactly. Throws
  /// ReachLostError when it misses by more than kReachTolerance.
  void trackFoot(int side, glm::dvec2 footOverHip);

  /// trackFoot toward the straight standing pose, whose angles are known exactly. At full
  /// reach the foot position is second order in ζ, so Newton leaves ζ ≈ √residual (~3e-6 rad)
  /// whichever way it came; once the target is met, take the exact straight leg instead, so
  /// every straightening ends in the same configuration.
  void trackFootToStanding(int side, glm::dvec2 footOverHip);

  /// A leg whose angles are prescribed (straight stance, pulled swing, standing).
  void setAngles(int side, LegAngles q) { setAngles(side, q, detail::LegTrig(q)); }
  void setAngles(int side, LegAngles q, const detail::LegTrig& qTrig);

private:
  std::array<LegAngles, 2> lastSolvedStart_{}; ///< angles before each leg's last solve
  std::array<int, 2> lastSolvedFrame_{-2, -2};
};

} // namespace gaitscope::solver
