// check --json from the metric table: one writer for `check` and `report`.
#include "gaitscope/io/check_report.h"

#include <cmath>
#include <cstdint>
#include <string>

#include "gaitscope/analysis/metric_table.h"
#include "gaitscope/io/dotted_json.h"

using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::io {
namespace {

using Json = nlohmann::ordered_json;

Json metricJson(const Metric& metric, double value) {
  if (metric.kind == MetricKind::Integer)
    return static_cast<std::int64_t>(value);
  return value;
}

} // namespace

Json realismJson(const CheckResult& result) {
  if (!result.realism)
    return nullptr;
  Json out;
  out["reference_class"] = result.realism->referenceClass;
  out["reference_class_chosen_by"] = result.realism->referenceClassByName ? "name" : "speed";
  for (const Metric& metric : checkMetrics()) {
    if (metric.group != MetricGroup::Realism)
      continue;
    const double value = metric.value(result);
    out[std::string(metric.name)] = std::isfinite(value) ? metricJson(metric, value) : Json();
  }
  if (result.maxGpsDeg) // a limit only when one was given, like the metric table's limits
    out["max_gps_deg"] = *result.maxGpsDeg;
  return out;
}

Json checkJson(const GaitModel& model, const CheckResult& result) {
  Json out;
  out["passed"] = result.passed();
  out["completed"] = result.completed();
  out["error"] = result.stopReason ? Json(*result.stopReason) : Json(nullptr);
  out["solver"] = toString(model.parameters().solver);
  out["direction"] = toString(model.parameters().direction);
  for (const Metric& metric : checkMetrics())
    if (metric.group != MetricGroup::Realism)
      setAtDottedPath(out, metric.path, metricJson(metric, metric.value(result)));
  out["realism"] = realismJson(result);
  return out;
}

} // namespace gaitscope::io
