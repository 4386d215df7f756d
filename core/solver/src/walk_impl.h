#pragma once
// The walk's per-run data and its steps, shared by walk.cpp (sequencing, output) and
// walk_states.cpp (what each state does, for both solvers). Private to core.

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "body.h"
#include "gaitscope/solver/kinematics.h"
#include "gaitscope/solver/walk.h"
#include "leg_trig.h"
#include "seed_plan.h"

namespace gaitscope::solver {
namespace walk_detail {

inline constexpr int R = static_cast<int>(Side::Right);
inline constexpr int L = static_cast<int>(Side::Left);
/// A corrected solve that misses its target by more than this has lost reach.
inline constexpr double kReachTolerance = 1e-9;
/// The paper's update is open loop; a joint step larger than this per frame is divergence.
inline constexpr double kPaperMaxJointStep = std::numbers::pi / 6.0;

enum class Phase { Rest, Walking, Settling, Turning };

inline const char* sideName(int side) {
  return side == R ? "right" : "left";
}
inline int directionOf(double heading) {
  return std::cos(heading) >= 0.0 ? 1 : -1;
}

} // namespace walk_detail

struct WalkSimulator::Impl {
  using Phase = walk_detail::Phase;
  static constexpr int R = walk_detail::R;
  static constexpr int L = walk_detail::L;

  explicit Impl(const solver::GaitModel& m);

  solver::GaitModel model;
  params::GaitParameters
      p; ///< model.parameters(), held by value so that an Impl copies member-wise
  LegGeometry leg;
  body::Placement placement;

  // Sagittal state of the current walk (forward, up), metres / radians.
  glm::dvec2 hip{0.0};
  std::array<glm::dvec2, 2> feet{}; ///< last planted position of each foot
  std::array<LegAngles, 2> angles{};
  std::array<detail::LegTrig, 2> trig{};      ///< sines and cosines of `angles`, kept in step
  std::array<LegAngles, 2> stateStart{};      ///< angles when the current state began
  std::array<LegAngles, 2> lastSolvedStart{}; ///< angles before each leg's last solve
  std::array<int, 2> lastSolvedFrame{-2, -2};
  std::array<LegFrame, 2> legFrames{};
  // Per-model tables of States 2/5, indexed by the frame in the state (0…N).
  std::vector<glm::dvec2> stepHipOverStance;
  std::vector<glm::dvec2> stepFootOverStance;
  std::vector<LegAngles> stepStanceAngles;
  std::vector<detail::LegTrig> stepStanceTrig;
  glm::dvec2 liftedFoot{0.0}; ///< foot over hip in the lifted pose

  Phase phase = Phase::Rest;
  int state = 0;
  int frameInState = 0;
  int frameIndex = 0;
  int cycle = 0; ///< cycle of the current walking frames (1-based)
  int cyclesDone = 0;
  int settlingLeg = R;
  double turnStartHeading = 0.0;
  bool reverseRequested = false;
  bool configuredReverseDone = false;
  bool endless = false;
  bool isFinished = false;
  FrameData frame;

  int n() const { return p.stepsPerState; }
  double tau() const { return static_cast<double>(frameInState) / n(); }

  // ---- sequencing ----------------------------------------------------------------------

  /// Enters `newState` at its first frame, remembering the angles it starts from.
  void beginState(int newState);
  /// Moves to the next frame's (phase, state, frame in state).
  void nextFrameSlot();

  /// Moves the walk's origin under the pelvis, so the turn rotates about the pelvis axis.
  void rebaseOnPelvis();
  /// After the turn: the new heading, feet planted under the hips, walking from rest.
  void startNewWalkFrame();

  // ---- solving -------------------------------------------------------------------------

  /// Corrected solver: track a foot target (relative to the hip) exactly.
  void trackFoot(int side, glm::dvec2 footOverHip);

  /// trackFoot toward the straight standing pose, whose angles are known exactly. At full
  /// reach the foot position is second order in ζ, so Newton leaves ζ ≈ √residual (~3e-6 rad)
  /// whichever way it came; once the target is met, take the exact straight leg instead, so
  /// every straightening ends in the same configuration.
  void trackFootToStanding(int side, glm::dvec2 footOverHip);

  /// Paper solver: one open-loop inverse-Jacobian update, no correction.
  void paperStep(int side, glm::dvec2 tipDelta, glm::dvec2 commandedFootOverHip);

  /// A leg whose angles are prescribed (straight stance, pulled swing, standing).
  void setAngles(int side, LegAngles q) { setAngles(side, q, detail::LegTrig(q)); }
  void setAngles(int side, LegAngles q, const detail::LegTrig& qTrig);

  bool paper() const { return p.solver == params::SolverMode::Paper; }

  // ---- states --------------------------------------------------------------------------

  /// States 1/4: lift `swing` to θmax with the shank vertical; the hip stays.
  void lift(int swing);

  /// States 2/5: the stance leg leans by α(t), the swing foot steps to s ahead.
  void step(int swing);

  /// States 3/6: pivot over the landed foot while it straightens; pull the other leg.
  void pivot(int stance);

  /// State 0 after a reverse request: put the swing foot down beside the stance foot.
  void settle();

  /// State 0 after settling: 180° about the vertical through the pelvis.
  void turn();

  // ---- output --------------------------------------------------------------------------

  /// Solves the current frame slot (dispatches to the state).
  void computeFrame();
  /// Which feet carry the body this frame.
  void assignStance();
  /// Writes the frame's public data (readouts, joints in the world).
  void publish();
  const FrameData& advance();
};

} // namespace gaitscope::solver
