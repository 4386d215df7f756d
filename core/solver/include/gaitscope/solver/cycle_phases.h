#pragma once
/// @file cycle_phases.h
/// The phases of one gait cycle of a walking model (solver::ModelVariant::cycle): their
/// names, lengths in frames and which feet carry the body in each. The solver derives every
/// per-frame fact it publishes from this table (the phase, stance, foot strike, foot off,
/// cycle end, cycle percent), and the views their phase bands and labels.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gaitscope/solver/frame.h"

namespace gaitscope::solver {

/// How one foot touches the ground during a phase.
enum class Contact {
  Planted, ///< planted on every frame of the phase (it carries the body)
  Swing,   ///< off the ground on every frame
  Landing, ///< off the ground, planted on the phase's last frame (a foot strike there)
};

/// One phase of the gait cycle, as a model variant declares it.
struct PhaseSpec {
  std::string name;         ///< what happens, e.g. "lift right"
  std::string label;        ///< the chart's and header's label, e.g. "State 1"
  std::string abbreviation; ///< the label where it does not fit, e.g. "S1"
  int frames = 1;           ///< frames of the phase in one cycle (≥ 1)
  std::array<Contact, 2> contact{Contact::Planted, Contact::Planted}; ///< by Side
  /// Set when the walk may stop after this phase (a reverse request takes effect at the end
  /// of the next such phase): the swing leg, which the stop then puts down beside the
  /// other. The cycle's last phase must be one.
  std::optional<Side> stopSettles;
};

/// What a variant does outside its cycle besides the walk's rest and turn. By default the
/// walk starts from the standing pose straight into phase 1, and stops with its own settle
/// (the swing foot put down beside the other over steps_per_state frames, the hip still).
struct CycleEnds {
  /// A phase walked outside the cycle (FrameData::state 0) from rest and after each turn,
  /// before phase 1; its contacts as a phase's (a foot that lands in it lands on its last
  /// frame). PhaseStepper::start() moves the legs.
  std::optional<PhaseSpec> start;
  /// Frames of the variant's own stop (PhaseStepper::stop()); 0 for the walk's settle. With
  /// its own stop, the settling leg may still be planted at the end of the phase before it
  /// (it lifts into the stop, a foot off there); the stop puts it down on its last frame.
  int stopFrames = 0;
};

/// A phase in its place in the cycle.
struct GaitPhase : PhaseSpec {
  int number = 1;             ///< FrameData::state of its frames, 1…K
  int firstFrame = 0;         ///< frames of the cycle before it
  double startFraction = 0.0; ///< where it starts, as a fraction of the cycle (0 for the first)
  double endFraction = 1.0;   ///< where it ends (1 for the last)
  /// Cycle percent at its start, 100 × firstFrame / frames per cycle (the same number as
  /// FrameData::cyclePercent would give there).
  double startPercent = 0.0;
  double endPercent = 100.0; ///< cycle percent at its end (100 for the last phase)

  /// Whether `side`'s foot is planted on frame `frameInPhase` (1…frames) of the phase.
  bool planted(Side side, int frameInPhase) const {
    const Contact c = contact[static_cast<int>(side)];
    return c == Contact::Planted || (c == Contact::Landing && frameInPhase == frames);
  }
};

/// The phases of one gait cycle, in order.
class CyclePhases {
public:
  /// Throws std::logic_error when the table is not a walk the solver can run: no phase, a
  /// phase without frames or name, the last phase not a place to stop, or a stop whose
  /// settling leg is not the swing leg at the phase's end while the other one carries the
  /// body into the next phase.
  explicit CyclePhases(std::vector<PhaseSpec> phases, CycleEnds ends = {});

  std::span<const GaitPhase> phases() const { return phases_; }
  /// K, the number of phases.
  int count() const { return static_cast<int>(phases_.size()); }
  int framesPerCycle() const { return framesPerCycle_; }
  /// The phase numbered `number` (1…K, as FrameData::state); throws std::out_of_range.
  const GaitPhase& phase(int number) const;
  /// The phase of a frame, nullptr outside the cycle (FrameData::walking() false).
  const GaitPhase* phaseOf(const FrameData& frame) const;
  /// The phase boundaries as cycle percents, K + 1 of them from 0 to 100.
  std::vector<double> boundaryPercents() const;
  /// The variant's start before phase 1 (CycleEnds::start), or nullptr.
  const PhaseSpec* start() const { return start_ ? &*start_ : nullptr; }
  /// Frames of the start (0 without one).
  int startFrames() const { return start_ ? start_->frames : 0; }
  /// Whether the variant stops by itself (PhaseStepper::stop()) rather than by the settle.
  bool ownStop() const { return stopFrames_ > 0; }
  /// Frames of the stop: the variant's own, or `stepsPerState` for the walk's settle.
  int stopFrames(int stepsPerState) const { return ownStop() ? stopFrames_ : stepsPerState; }

private:
  std::vector<GaitPhase> phases_;
  int framesPerCycle_ = 0;
  std::optional<PhaseSpec> start_;
  int stopFrames_ = 0;
};

} // namespace gaitscope::solver
