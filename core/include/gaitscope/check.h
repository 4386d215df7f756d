#pragma once
/// @file check.h
/// What `gaitscope check` runs for one parameter set: the whole walk, streamed through the
/// metrics, and the verdict. Shared by every caller that needs check's numbers.

#include <optional>
#include <string>

#include "gaitscope/metrics.h"
#include "gaitscope/parameters.h"

namespace gaitscope {

/// The outcome of checking one walk.
struct CheckResult {
  GaitMetrics metrics;                   ///< of the frames computed (all of them unless it stopped)
  double singularThreshold = 0.0;        ///< the model's |sin ζ| threshold of the singular band
  std::optional<std::string> stopReason; ///< why the walk stopped early (a leg lost reach)

  /// True when the walk ran to its end.
  bool completed() const { return !stopReason; }
  /// `check`'s verdict: the walk completed and meets the limits.
  bool passed() const { return completed() && metrics.meetsLimits(); }
};

/// Runs the whole walk of `model`, each frame straight into a MetricsAccumulator (constant
/// memory whatever the number of cycles). A ReachLostError ends the run early: the metrics
/// then cover the frames computed before it and stopReason says why.
CheckResult checkWalk(const GaitModel& model);

} // namespace gaitscope
