// The declaration of check's metrics. Per-leg metrics are declared once and expanded for
// both legs; a per-leg metric with a pass limit also yields its `limits.<name>` entry.
#include "gaitscope/analysis/metric_table.h"

#include <array>
#include <utility>

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace gaitscope::analysis {
namespace {

using Kind = MetricKind;

struct WalkDeclaration {
  std::string_view name, unit, meaning;
  Kind kind;
  std::string_view label, textFormat;
  double (*read)(const CheckResult&);
};

struct LegDeclaration {
  std::string_view name, unit, meaning;
  Kind kind;
  std::string_view label, textFormat;
  std::optional<double> limit;
  double (*read)(const LegMetrics&);
};

// Top level, in report order; singular_threshold has no row (the verdict line names it).
const std::array<WalkDeclaration, 8> kWalkMetrics = {{
    {"frames", "", "frames measured, frame 0 (the rest pose) included", Kind::Integer, "frames",
     "%.0f", [](const CheckResult& r) { return static_cast<double>(r.metrics.frames); }},
    {"cycles", "", "walking cycles completed (all phases of the cycle)", Kind::Integer, "cycles",
     "%.0f", [](const CheckResult& r) { return static_cast<double>(r.metrics.cycles); }},
    {"cycle_duration_s", "s", "duration of one walking cycle, frames per cycle x dt", Kind::Number,
     "cycle duration", "%.3f", [](const CheckResult& r) { return r.metrics.cycleDuration; }},
    {"stride_length_m", "m", "distance walked per cycle (two steps), speed x cycle duration",
     Kind::Number, "stride length", "%.4f",
     [](const CheckResult& r) { return r.metrics.strideLength; }},
    {"cadence_steps_per_min", "steps/min", "steps per minute, two per cycle", Kind::Number,
     "cadence", "%.1f", [](const CheckResult& r) { return r.metrics.cadence; }},
    {"speed_m_per_s", "m/s", "horizontal pelvis path over the walking frames / their time",
     Kind::Number, "speed", "%.3f", [](const CheckResult& r) { return r.metrics.speed; }},
    {"max_ik_residual_m", "m",
     "largest distance of a foot from its target after the solve, any frame", Kind::Number,
     "max IK residual", "%.3e", [](const CheckResult& r) { return r.metrics.maxIkResidual; }},
    {"singular_threshold", "",
     "the knee is singular when abs(sin zeta) is below this (configuration)", Kind::Number, "",
     "%g", [](const CheckResult& r) { return r.singularThreshold; }},
}};

// Per leg, in report order.
const std::array<LegDeclaration, 10> kLegMetrics = {{
    {"max_stance_slip_m", "m", "largest horizontal path of the foot during one stance",
     Kind::Number, "max stance slip", "%.3e", kMaxStanceSlip,
     [](const LegMetrics& l) { return l.maxStanceSlip; }},
    {"max_penetration_m", "m", "deepest the foot goes below the ground (y = 0), any frame",
     Kind::Number, "max ground penetration", "%.3e", kMaxGroundPenetration,
     [](const LegMetrics& l) { return l.maxPenetration; }},
    {"max_landing_float_m", "m", "largest height abs(y) of the foot at a landing frame",
     Kind::Number, "max landing float", "%.3e", kMaxLandingFloat,
     [](const LegMetrics& l) { return l.maxLandingFloat; }},
    {"max_landing_error_m", "m",
     "largest abs(distance ahead of the stance foot - step_length) at a landing", Kind::Number,
     "max landing error", "%.3e", std::nullopt,
     [](const LegMetrics& l) { return l.maxLandingError; }},
    {"max_dzeta_per_frame_in_band_deg", "deg",
     "largest knee change abs(dzeta) in one frame inside the singular band", Kind::Number,
     "max |dzeta|/frame in band", "%.4f", std::nullopt,
     [](const LegMetrics& l) { return l.maxKneeStepInBandDeg; }},
    {"max_dzeta_per_frame_out_of_band_deg", "deg",
     "largest knee change abs(dzeta) in one frame outside the singular band", Kind::Number,
     "max |dzeta|/frame out of band", "%.4f", std::nullopt,
     [](const LegMetrics& l) { return l.maxKneeStepOutBandDeg; }},
    {"singular_entries_per_cycle", "", "entries into the singular band per walking cycle",
     Kind::Number, "singular-band entries per cycle", "%.4f", std::nullopt,
     [](const LegMetrics& l) { return l.singularEntriesPerCycle; }},
    {"singular_time_per_cycle_s", "s", "time inside the singular band per walking cycle",
     Kind::Number, "singular-band time per cycle", "%.4f", std::nullopt,
     [](const LegMetrics& l) { return l.singularTimePerCycle; }},
    {"stances", "", "stances that ended (lift-off) during the walk", Kind::Integer,
     "stances measured", "%.0f", std::nullopt,
     [](const LegMetrics& l) { return static_cast<double>(l.stances); }},
    {"landings", "", "landings (end of States 2/5) during the walk", Kind::Integer,
     "landings measured", "%.0f", std::nullopt,
     [](const LegMetrics& l) { return static_cast<double>(l.landings); }},
}};

constexpr std::array<std::pair<Side, std::string_view>, 2> kLegs = {
    {{Side::Right, "right"}, {Side::Left, "left"}}};

Metric walkMetric(const WalkDeclaration& d) {
  Metric metric;
  metric.path = std::string(d.name);
  metric.name = d.name;
  metric.unit = d.unit;
  metric.meaning = std::string(d.meaning);
  metric.kind = d.kind;
  metric.group = MetricGroup::Walk;
  metric.label = d.label;
  metric.textFormat = d.textFormat;
  metric.readWalk = d.read;
  return metric;
}

Metric limitMetric(const LegDeclaration& d) {
  Metric metric;
  metric.path = "limits." + std::string(d.name);
  metric.name = d.name;
  metric.unit = d.unit;
  metric.meaning = "check passes only if each leg's " + std::string(d.name) + " is at most this";
  metric.kind = d.kind;
  metric.group = MetricGroup::Limit;
  metric.textFormat = "%.1e";
  metric.limit = d.limit;
  return metric;
}

Metric legMetric(const LegDeclaration& d, Side side, std::string_view sideName) {
  Metric metric;
  metric.path = "legs." + std::string(sideName) + "." + std::string(d.name);
  metric.name = d.name;
  metric.unit = d.unit;
  metric.meaning = std::string(d.meaning);
  metric.kind = d.kind;
  metric.group = MetricGroup::Leg;
  metric.leg = side;
  metric.label = d.label;
  metric.textFormat = d.textFormat;
  metric.limit = d.limit;
  metric.readLeg = d.read;
  return metric;
}

Metric realismMetric(const RealismScalar& scalar) {
  Metric metric;
  metric.path = "realism." + std::string(scalar.key);
  metric.name = scalar.key;
  metric.unit = scalar.unit;
  metric.meaning = std::string(scalar.description);
  metric.kind = scalar.count ? Kind::Integer : Kind::Number;
  metric.group = MetricGroup::Realism;
  metric.label = scalar.label;
  metric.textFormat = scalar.textFormat;
  metric.readRealism = scalar.value;
  return metric;
}

// Report order: the walk, the limits, each leg's block, then the realism numbers.
std::vector<Metric> buildTable() {
  std::vector<Metric> table;
  for (const WalkDeclaration& d : kWalkMetrics) {
    table.push_back(walkMetric(d));
  }
  for (const LegDeclaration& d : kLegMetrics) {
    if (d.limit) {
      table.push_back(limitMetric(d));
    }
  }
  for (const auto& [side, sideName] : kLegs) {
    for (const LegDeclaration& d : kLegMetrics) {
      table.push_back(legMetric(d, side, sideName));
    }
  }
  for (const RealismScalar& scalar : realismScalars()) {
    table.push_back(realismMetric(scalar));
  }
  return table;
}

const std::vector<Metric>& table() {
  static const std::vector<Metric> metrics = buildTable();
  return metrics;
}

} // namespace

double Metric::value(const CheckResult& result) const {
  switch (group) {
  case MetricGroup::Walk:
    return readWalk(result);
  case MetricGroup::Limit:
    return *limit;
  case MetricGroup::Leg:
    return readLeg(result.metrics.legs[static_cast<int>(*leg)]);
  case MetricGroup::Realism:
    return result.realism ? readRealism(*result.realism) : kNotAvailable;
  }
  return 0.0; // unreachable: every group is handled above
}

std::span<const Metric> checkMetrics() {
  return table();
}

const Metric* findMetric(std::string_view path) {
  for (const Metric& metric : table()) {
    if (metric.path == path) {
      return &metric;
    }
  }
  return nullptr;
}

std::string metricWords(std::string_view path) {
  const Metric* metric = findMetric(path);
  if (!metric)
    return {};
  // A limit reads as the leg metric it limits (it has no row of its own).
  const Metric* labelled = metric->group == MetricGroup::Limit
                               ? findMetric("legs.right." + std::string(metric->name))
                               : metric;
  std::string words(labelled->label);
  if (words.empty()) // no row of its own (singular_threshold): the name, spaced
    for (char c : metric->name)
      words += c == '_' ? ' ' : c;
  if (metric->group == MetricGroup::Limit)
    return "limit of " + words;
  if (metric->group == MetricGroup::Leg)
    return words + (metric->leg == Side::Right ? ", right leg" : ", left leg");
  return words;
}

std::vector<NamedValue> flattenMetrics(const CheckResult& result) {
  std::vector<NamedValue> values;
  values.reserve(table().size());
  for (const Metric& metric : table()) {
    values.push_back({metric.path, metric.value(result), metric.kind});
  }
  return values;
}

} // namespace gaitscope::analysis
