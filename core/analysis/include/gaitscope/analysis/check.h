#pragma once
/// @file check.h
/// What `gaitscope check` runs for one parameter set: the whole walk, streamed through the
/// metrics (and, when asked, the realism analysis), and the verdict. Shared by every caller
/// that needs check's numbers.

#include <optional>
#include <string>

#include "gaitscope/analysis/metrics.h"
#include "gaitscope/analysis/normative.h"
#include "gaitscope/analysis/realism.h"
#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/gait_model.h"

namespace gaitscope::analysis {

/// What checkWalk measures besides the metrics.
struct CheckOptions {
  /// Scores the walk against this normative data (RealismAccumulator); nullptr: no realism.
  const NormativeReference* reference = nullptr;
  /// The same reference prepared once for many walks (atlas cells): when set, realism is
  /// scored against it without preparing the reference per walk. `reference` is then
  /// nullptr or &preparedReference->normative(); nullptr: prepared per walk from `reference`.
  const RealismReference* preparedReference = nullptr;
  /// The reference class; empty: the one nearest to the walk's dimensionless speed.
  std::string referenceClass;
  /// When set, the sagittal GPS must be at most this (degrees) for the walk to pass;
  /// otherwise realism is reported, not judged. Needs `reference`.
  std::optional<double> maxGpsDeg;
};

/// The outcome of checking one walk.
struct CheckResult {
  GaitMetrics metrics;                   ///< of the frames computed (all of them unless it stopped)
  double singularThreshold = 0.0;        ///< the model's |sin ζ| threshold of the singular band
  std::optional<std::string> stopReason; ///< why the walk stopped early (a leg lost reach)
  std::optional<RealismReport> realism;  ///< when CheckOptions::reference was given
  std::optional<double> maxGpsDeg;       ///< CheckOptions::maxGpsDeg

  /// True when the walk ran to its end.
  bool completed() const { return !stopReason; }
  /// True unless a GPS limit is set and the GPS is above it or not available (no complete
  /// stride of each leg, or no realism).
  bool meetsGpsLimit() const {
    return !maxGpsDeg || (realism && realism->scores.gpsDeg <= *maxGpsDeg);
  }
  /// `check`'s verdict: the walk completed, meets the limits and, when set, the GPS limit.
  bool passed() const { return completed() && metrics.meetsLimits() && meetsGpsLimit(); }
};

/// Runs the whole walk of `model`, each frame straight into a MetricsAccumulator (constant
/// memory whatever the number of cycles) and, with options.reference (or preparedReference), a
/// RealismAccumulator (the strides in progress in memory). A ReachLostError ends the run early: the
/// numbers then cover the frames computed before it and stopReason says why. Throws
/// UnknownReferenceClassError, before running, for a class the reference does not have, and
/// std::invalid_argument for maxGpsDeg without a reference or for a preparedReference that is
/// not prepared from `reference`.
CheckResult checkWalk(const solver::GaitModel& model, const CheckOptions& options = {});

/// The realism analysis of the whole walk of `model` against `reference` and its class
/// `referenceClass` (empty: the one nearest to the walk's speed), streamed as checkWalk
/// runs it (constant memory), e.g. for the normative chart. Throws as checkWalk.
RealismReport analyseWalkRealism(const solver::GaitModel& model,
                                 const NormativeReference& reference,
                                 const std::string& referenceClass);

} // namespace gaitscope::analysis
