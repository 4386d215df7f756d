#pragma once
/// @file metric_table.h
/// Every number `gaitscope check` reports, declared once, in report order. `check --json`
/// nests them by their dotted paths, the text report prints their labels and formats, the
/// docs list them, and a CSV writer makes one column per entry: all from this table.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gaitscope/analysis/check.h"
#include "gaitscope/solver/frame.h"

namespace gaitscope::analysis {

/// How a metric's value is written: any real number, or a count (always a whole number).
enum class MetricKind { Number, Integer };

/// Where a metric sits in the report.
enum class MetricGroup {
  Walk,   ///< one number for the whole walk (top level of the JSON)
  Limit,  ///< the pass limit of a per-leg metric (`limits.<name>`, the same for both legs)
  Leg,    ///< one number per leg (`legs.right.<name>`, `legs.left.<name>`)
  Realism ///< a number of the realism analysis (`realism.<name>`, from realismScalars())
};

/// One number of the check report. Plain data; value() reads it from a CheckResult.
struct Metric {
  std::string path;      ///< dotted JSON path: "speed_m_per_s", "legs.right.stances"
  std::string_view name; ///< the last component of path (its key in its JSON object)
  std::string_view unit; ///< "m", "s", "m/s", "deg", "steps/min"; empty for counts and ratios
  std::string meaning;   ///< one line, for docs and file headers
  MetricKind kind = MetricKind::Number;
  MetricGroup group = MetricGroup::Walk;
  std::optional<solver::Side> leg; ///< the leg of a per-leg metric
  std::string_view label;      ///< row label of the text report (no unit); empty: no row of its own
  std::string_view textFormat; ///< printf conversion of the value (a double) in the text report
  std::optional<double> limit; ///< per-leg metrics with a limit (and Limit entries): pass if ≤
  /// Reads the walk-level value (Walk entries).
  double (*readWalk)(const CheckResult&) = nullptr;
  /// Reads the value from one leg's metrics (Leg entries).
  double (*readLeg)(const LegMetrics&) = nullptr;
  /// Reads the value from the realism report (Realism entries; NaN when the result has none).
  double (*readRealism)(const RealismReport&) = nullptr;

  /// The value in `result`; counts are exact whole numbers.
  double value(const CheckResult& result) const;
};

/// Every metric of the check report, in the order `check --json` prints them: the walk, the
/// limits, each leg, then the realism numbers (declared in realismScalars()).
std::span<const Metric> checkMetrics();

/// The metric with this dotted path, or nullptr.
const Metric* findMetric(std::string_view path);

/// The metric at `path` in words, for titles: its report label (or its name, spaced, when it
/// has no row of its own), ", right leg" / ", left leg" for a per-leg metric, "limit of …"
/// for a limit ("singular-band time per cycle, right leg"). Empty for an unknown path.
std::string metricWords(std::string_view path);

/// One metric's value under its dotted name.
struct NamedValue {
  std::string_view path; ///< as Metric::path (points into the table: valid for the program)
  double value;
  MetricKind kind;
};

/// The flat list (dotted name, value) of every metric of `result`, in table order: one CSV
/// column per entry.
std::vector<NamedValue> flattenMetrics(const CheckResult& result);

} // namespace gaitscope::analysis
