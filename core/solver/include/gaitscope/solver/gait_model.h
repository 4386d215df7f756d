#pragma once
/// @file gait_model.h
/// The validated, immutable model of a walk (the "model" in the Pinocchio sense): the
/// parameters, accepted only when every range holds and the walk is feasible.

#include <vector>

#include "gaitscope/params/parameters.h"

namespace gaitscope::solver {

/// All issues of a parameter set (empty when the walk is feasible): the ranges
/// (params::rangeIssues), then the reachability, ground clearance and joint limits of every
/// planned target, before any frame is solved.
std::vector<params::ParameterIssue> validateParameters(const params::GaitParameters& parameters);

/// Validated, immutable parameters.
class GaitModel {
public:
  /// Validates; throws params::ParameterError listing every issue.
  explicit GaitModel(const params::GaitParameters& parameters);
  const params::GaitParameters& parameters() const { return parameters_; }

  double upperLeg() const { return parameters_.upperLegLength; }
  double lowerLeg() const { return parameters_.lowerLegLength; }
  double legLength() const { return upperLeg() + lowerLeg(); }
  double thetaMaxRad() const;
  double singularThreshold() const { return parameters_.singularThreshold; }
  /// Frames per walking cycle (States 1–6).
  int framesPerCycle() const { return 6 * parameters_.stepsPerState; }

private:
  params::GaitParameters parameters_;
};

} // namespace gaitscope::solver
