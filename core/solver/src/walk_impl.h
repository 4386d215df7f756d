#pragma once
// The walk's per-run data: the body (walk_body.h), the variant's stepper, and the sequencing
// every variant shares (the rest, the phases of the cycle, the stop, the turn, the cycle
// count), with the facts it publishes per frame. Private to the solver library.

#include <cmath>
#include <memory>
#include <numbers>

#include "body.h"
#include "gaitscope/solver/model_variant.h"
#include "gaitscope/solver/walk.h"
#include "walk_body.h"

namespace gaitscope::solver {
namespace walk_detail {

inline int directionOf(double heading) {
  return std::cos(heading) >= 0.0 ? 1 : -1;
}

/// A PhaseStepper held by value: a copy clones it (the simulator copies member-wise).
class StepperHolder {
public:
  explicit StepperHolder(std::unique_ptr<PhaseStepper> stepper) : stepper_(std::move(stepper)) {}
  StepperHolder(const StepperHolder& other) : stepper_(other.stepper_->clone()) {}
  StepperHolder& operator=(const StepperHolder& other) {
    if (this != &other)
      stepper_ = other.stepper_->clone();
    return *this;
  }
  PhaseStepper& operator*() const { return *stepper_; }
  PhaseStepper* operator->() const { return stepper_.get(); }

private:
  std::unique_ptr<PhaseStepper> stepper_;
};

} // namespace walk_detail

struct WalkSimulator::Impl {
  /// Where the walk is, outside or inside the gait cycle.
  enum class Stage { Rest, Starting, Walking, Settling, Turning };
  static constexpr int R = WalkBody::R;
  static constexpr int L = WalkBody::L;

  explicit Impl(const solver::GaitModel& m);

  solver::GaitModel model;
  /// The model's cycle; shared by the copies of `model`, so a copied Impl may keep pointing
  /// into it.
  const CyclePhases* phases;
  const GaitPhase* phase = nullptr; ///< the current phase while walking
  WalkBody body;
  walk_detail::StepperHolder stepper;
  body::Placement placement;

  Stage stage = Stage::Rest;
  int cycle = 0; ///< cycle of the current walking frames (1-based)
  int cyclesDone = 0;
  int settlingLeg = R;
  double turnStartHeading = 0.0;
  bool reverseRequested = false;
  /// A variant's own stop follows the current phase (decided on its last frame, which then
  /// says that the settling foot lifts).
  bool stopAfterPhase = false;
  bool configuredReverseDone = false;
  bool endless = false;
  bool isFinished = false;
  FrameData frame;

  int n() const { return body.p.stepsPerState; }
  /// Frames of the current phase, stop or turn.
  int slotFrames() const;

  // ---- sequencing ----------------------------------------------------------------------

  /// Enters phase `number` (1…K) at its first frame, remembering the angles it starts from.
  void beginPhase(int number);
  /// Enters the start, the stop or the turn at its first frame (outside the cycle).
  void beginStopOrTurn();
  /// From rest or after a turn: the variant's start, or phase 1 of a new cycle.
  void beginWalking();
  /// Whether a stop follows this frame, the last of a phase where the walk may stop.
  bool stopFollows() const;
  /// Moves to the next frame's (stage, phase, frame in phase).
  void nextFrameSlot();

  /// Moves the walk's origin under the pelvis, so the turn rotates about the pelvis axis.
  void rebaseOnPelvis();
  /// After the turn: the new heading, feet planted under the hips, walking from rest.
  void startNewWalkFrame();

  // ---- the stop and the turn (every variant's) -----------------------------------------

  /// After a reverse request: put the swing foot down beside the stance foot.
  void settle();
  /// After settling: 180° about the vertical through the pelvis.
  void turn();

  // ---- output --------------------------------------------------------------------------

  /// Solves the current frame slot (the variant's stepper inside the cycle).
  void computeFrame();
  /// Which feet carry the body this frame, and which land.
  void assignContact();
  /// Which planted feet lift on the next frame, as the walk goes on from here.
  void assignFootOff();
  /// Writes the frame's public data (readouts, joints in the world).
  void publish();
  const FrameData& advance();
};

} // namespace gaitscope::solver
