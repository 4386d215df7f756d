#pragma once
/// @file model_variant.h
/// The seam between the walk and a walking model. A model variant says what its gait cycle
/// is (CyclePhases: phases, frames, feet on the ground), which parameters it can walk
/// (validate) and how the legs move in each phase (a PhaseStepper). Everything else, the IK
/// tracking, the body, the published frames, the stop and turn, the cycle count, is the
/// walk's own (WalkSimulator), the same for every variant. Each built-in variant lives in
/// core/solver/variants/<name>/; the configuration key `model` names one.

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/cycle_phases.h"

namespace gaitscope::solver {

class GaitModel;
/// The walking figure a stepper moves: hip, feet, leg angles and the IK that tracks foot
/// targets. Its definition is private to the solver library (core/solver/src/walk_body.h),
/// where the built-in variants are compiled.
class WalkBody;

/// A variant's kinematics for one walk. WalkSimulator owns one (a copy of the simulator
/// clones it) and calls step() once per frame inside the gait cycle.
class PhaseStepper {
public:
  virtual ~PhaseStepper() = default;
  virtual std::unique_ptr<PhaseStepper> clone() const = 0;
  /// Solves frame `frameInPhase` (1…frames) of phase `phase` (1…K of the variant's cycle):
  /// moves the legs it drives (tracking foot targets or prescribing angles), the hip, and
  /// records where a foot is planted. A leg it leaves alone keeps its pose. Throws
  /// ReachLostError when a leg cannot follow.
  virtual void step(WalkBody& body, int phase, int frameInPhase) = 0;
  /// Frame `frameInStart` of the variant's start (CycleEnds::start), from the standing pose
  /// at rest or after a turn. Called only for a cycle with a start.
  virtual void start(WalkBody& body, int frameInStart);
  /// Frame `frameInStop` of the variant's own stop (CycleEnds::stopFrames) after a phase
  /// whose stopSettles is `settling`: ends standing, both feet planted. Called only for a
  /// cycle with its own stop.
  virtual void stop(WalkBody& body, int settling, int frameInStop);
};

/// A walking model.
class ModelVariant {
public:
  virtual ~ModelVariant() = default;
  /// The word of the `model` key, e.g. "seed".
  virtual std::string_view name() const = 0;
  /// One line for the docs and `gaitscope keys`.
  virtual std::string_view meaning() const = 0;
  /// The configuration keys only this variant reads (none for the seed): every one is a row
  /// of the key table (gaitscope/params/keys.h).
  virtual std::span<const std::string_view> ownedKeys() const { return {}; }
  /// The phases of one cycle; called with the keys that count frames (cycles,
  /// steps_per_state, turn_frames, reverse_at_cycle) in range, the others maybe not.
  virtual CyclePhases cycle(const params::GaitParameters& parameters) const = 0;
  /// Every issue of `parameters` for this variant, empty when it can walk them: the ranges
  /// (params::rangeIssues), then the frame count of the whole walk (frame numbers are
  /// 32-bit) when the keys that count frames are in range, then, when nothing so far is
  /// wrong, feasibilityIssues().
  std::vector<params::ParameterIssue> validate(const params::GaitParameters& parameters) const;
  /// A stepper for a walk of `model` (validated for this variant). It must not keep
  /// references into `model`: simulators copy their model and stepper.
  virtual std::unique_ptr<PhaseStepper> stepper(const GaitModel& model) const = 0;

protected:
  /// What makes parameters in range unwalkable for this variant (targets out of reach, a
  /// foot through the ground...): called by validate() once ranges and frame count hold.
  virtual std::vector<params::ParameterIssue>
  feasibilityIssues(const params::GaitParameters& parameters) const = 0;
};

/// The variants users choose with the `model` key, in the order of its words
/// (params::kModelWords; the registry proves at compile time that both name the same).
std::span<const ModelVariant* const> builtInVariants();
/// The built-in variant named `name`, or nullptr.
const ModelVariant* findVariant(std::string_view name);

/// Frames a whole walk of `parameters` has (frame 0 included) with the cycle `phases`: the
/// rest, the start, the cycles, and the stop, turn and start again of a reverse. 64-bit, so
/// that validation can say by how much a walk is too long.
long long walkFrameCount(const params::GaitParameters& parameters, const CyclePhases& phases);

} // namespace gaitscope::solver
