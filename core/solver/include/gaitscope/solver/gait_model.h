#pragma once
/// @file gait_model.h
/// The validated, immutable model of a walk (the "model" in the Pinocchio sense): the
/// parameters and the walking model variant that walks them, accepted only when every
/// range holds and the walk is feasible.

#include <memory>
#include <vector>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/cycle_phases.h"
#include "gaitscope/solver/model_variant.h"

namespace gaitscope::solver {

/// All issues of a parameter set (empty when the walk is feasible) for the built-in variant
/// its `model` key names (ModelVariant::validate): the ranges, the frame count, then the
/// reachability, ground clearance and joint limits of every planned target, before any
/// frame is solved. An unknown model name is an issue of the `model` key.
std::vector<params::ParameterIssue> validateParameters(const params::GaitParameters& parameters);

/// Validated, immutable parameters and their variant.
class GaitModel {
public:
  /// The built-in variant named by `parameters.model`. Validates; throws
  /// params::ParameterError listing every issue.
  explicit GaitModel(const params::GaitParameters& parameters);
  /// An explicit variant, registered or not (a test's own); it must outlive the model and
  /// every model and simulator made from it. `parameters.model` must still be a valid word
  /// (it is not what walks). Validates with variant.validate(); throws params::ParameterError.
  GaitModel(const params::GaitParameters& parameters, const ModelVariant& variant);

  /// The same variant with other parameters (e.g. a slider of the viewer); validates.
  GaitModel withParameters(const params::GaitParameters& parameters) const {
    return GaitModel(parameters, *variant_);
  }

  const params::GaitParameters& parameters() const { return parameters_; }
  const ModelVariant& variant() const { return *variant_; }
  /// The phases of one cycle of this walk.
  const CyclePhases& cycle() const { return *cycle_; }

  double upperLeg() const { return parameters_.upperLegLength; }
  double lowerLeg() const { return parameters_.lowerLegLength; }
  double legLength() const { return upperLeg() + lowerLeg(); }
  double thetaMaxRad() const;
  double singularThreshold() const { return parameters_.singularThreshold; }
  /// Frames per walking cycle (all the phases of the cycle).
  int framesPerCycle() const { return cycle_->framesPerCycle(); }
  /// Total number of frames of the configured walk (simulateWalk's, frame 0 included).
  int expectedFrameCount() const;

private:
  params::GaitParameters parameters_;
  const ModelVariant* variant_;
  std::shared_ptr<const CyclePhases> cycle_; ///< shared by copies (models are copied often)
};

} // namespace gaitscope::solver
