// check's text table and JSON (check_report.h), both read from the metric table.
#include "gaitscope/io/check_report.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "gaitscope/analysis/metric_table.h"
#include "gaitscope/io/dotted_json.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::io {
namespace {

using Json = nlohmann::ordered_json;

std::string format(std::string_view pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, std::string(pattern).c_str(), value);
  return buffer;
}

/// As format, "n/a" for a value that is not a number (realism without a complete stride).
std::string formatOrNa(std::string_view pattern, double value) {
  return std::isfinite(value) ? format(pattern, value) : "n/a";
}

// One table row: label, right, left, limit, mark.
void writeRow(std::ostream& out, const std::string& label, const std::string& right,
              const std::string& left, const std::string& limit = "",
              const std::string& mark = "") {
  char line[160];
  std::snprintf(line, sizeof line, "  %-36s %12s %12s %10s  %s", label.c_str(), right.c_str(),
                left.c_str(), limit.c_str(), mark.c_str());
  std::string text = line;
  text.erase(text.find_last_not_of(' ') + 1);
  out << text << "\n";
}

void writeValue(std::ostream& out, const std::string& label, const std::string& value) {
  char line[160];
  std::snprintf(line, sizeof line, "  %-36s %s", label.c_str(), value.c_str());
  out << line << "\n";
}

/// The walk-level rows: "value unit".
void writeWalkRows(std::ostream& out, const CheckResult& result) {
  for (const Metric& metric : checkMetrics()) {
    if (metric.group != MetricGroup::Walk || metric.label.empty())
      continue;
    std::string text = format(metric.textFormat, metric.value(result));
    if (!metric.unit.empty())
      text.append(" ").append(metric.unit);
    writeValue(out, std::string(metric.label), text);
  }
}

/// The per-leg rows: "label (unit)", right, left, and for limited metrics the limit and
/// PASS when both legs are within it.
void writeLegRows(std::ostream& out, const CheckResult& result) {
  writeRow(out, "", "right", "left", "limit");
  for (const Metric& right : checkMetrics()) {
    if (right.group != MetricGroup::Leg || right.leg != Side::Right)
      continue;
    const Metric& left = *findMetric("legs.left." + std::string(right.name));
    std::string label(right.label);
    if (!right.unit.empty())
      label.append(" (").append(right.unit).append(")");
    const double rightValue = right.value(result), leftValue = left.value(result);
    std::string limit, mark;
    if (right.limit) {
      limit = format("%.1e", *right.limit);
      mark = rightValue <= *right.limit && leftValue <= *right.limit ? "PASS" : "FAIL";
    }
    writeRow(out, label, format(right.textFormat, rightValue), format(left.textFormat, leftValue),
             limit, mark);
  }
}

Json metricJson(const Metric& metric, double value) {
  if (metric.kind == MetricKind::Integer)
    return static_cast<std::int64_t>(value);
  return value;
}

} // namespace

void writeCheckTable(std::ostream& out, const GaitModel& model, const CheckResult& result,
                     const CheckTableWording& wording) {
  out << "gaitscope check: solver " << toString(model.parameters().solver) << ", walking "
      << toString(model.parameters().direction) << "\n\nWalk";
  if (!result.completed())
    out << " (stopped early: the numbers cover only the " << result.metrics.frames
        << " frames computed before it stopped)";
  out << "\n";
  writeWalkRows(out, result);
  out << "\nPer leg\n";
  writeLegRows(out, result);
  writeRealismSection(out, result, wording);
  out << "\n";
  if (!result.completed())
    out << "Run: FAIL, the walk stopped early: " << *result.stopReason << "\n";
  out << "Result: " << (result.passed() ? "PASS" : "FAIL")
      << " (limits: stance slip, ground penetration and landing float each <= "
      << format("%.0e", kMaxStanceSlip) << " m";
  if (result.maxGpsDeg)
    out << ", sagittal GPS <= " << *result.maxGpsDeg << " deg";
  out << "; the singular band is |sin zeta| < " << result.singularThreshold << ")\n";
}

void writeRealismSection(std::ostream& out, const CheckResult& result,
                         const CheckTableWording& wording) {
  if (!result.realism)
    return;
  const RealismReport& realism = *result.realism;
  out << "\nRealism (sagittal scores against the \"" << realism.referenceClass
      << "\" class of the normative data, "
      << (realism.referenceClassByName ? wording.classNamedBy : "nearest to this speed")
      << (result.maxGpsDeg ? "" : "; reported, not judged") << ")\n";
  for (const Metric& metric : checkMetrics()) {
    if (metric.group != MetricGroup::Realism)
      continue;
    std::string text = formatOrNa(metric.textFormat, metric.value(result));
    if (!metric.unit.empty() && text != "n/a")
      text.append(metric.unit == "%" ? " %" : " " + std::string(metric.unit));
    if (metric.name == "gps_sagittal_deg" && result.maxGpsDeg)
      text.append("   (limit ")
          .append(formatOrNa("%g", *result.maxGpsDeg))
          .append(" deg: ")
          .append(result.meetsGpsLimit() ? "PASS)" : "FAIL)");
    writeValue(out, std::string(metric.label), text);
  }
  if (!realism.complete())
    out << "  (no complete stride of each leg: a stride runs from a foot strike to the next "
           "one of that foot; walk at least 2 cycles)\n";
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
    if (!std::isfinite(value))
      out[std::string(metric.name)] = nullptr;
    else if (metric.kind == MetricKind::Integer)
      out[std::string(metric.name)] = static_cast<std::int64_t>(value);
    else
      out[std::string(metric.name)] = value;
  }
  if (result.maxGpsDeg) // a limit only when one was given, like the metric table's limits
    out["max_gps_deg"] = *result.maxGpsDeg;
  return out;
}

} // namespace gaitscope::io
