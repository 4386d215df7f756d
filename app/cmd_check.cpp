// `gaitscope check [CONFIG] [--set key=value]... [--json] [--reference CLASS] [--max-gps DEG]`:
// validates, runs the walk and prints its metrics against the limits and its realism against
// normative data. Exit 0 when the limits are met, 1 when not.
// The walk streams through the metrics (constant memory for any number of cycles); every
// number printed comes from core's metric table (gaitscope/metric_table.h).
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "gaitscope/analysis/check.h"
#include "gaitscope/analysis/metric_table.h"
#include "gaitscope/io/dotted_json.h"
#include "realism_options.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

namespace gaitscope::app {
namespace {

using Json = nlohmann::ordered_json;

std::string format(std::string_view pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, std::string(pattern).c_str(), value);
  return buffer;
}

// One table row: label, right, left, limit, mark.
void printRow(std::ostream& out, const std::string& label, const std::string& right,
              const std::string& left, const std::string& limit = "",
              const std::string& mark = "") {
  char line[160];
  std::snprintf(line, sizeof line, "  %-36s %12s %12s %10s  %s", label.c_str(), right.c_str(),
                left.c_str(), limit.c_str(), mark.c_str());
  std::string text = line;
  text.erase(text.find_last_not_of(' ') + 1);
  out << text << "\n";
}

void printValue(std::ostream& out, const std::string& label, const std::string& value) {
  char line[160];
  std::snprintf(line, sizeof line, "  %-36s %s", label.c_str(), value.c_str());
  out << line << "\n";
}

/// The walk-level rows: "value unit".
void printWalkRows(std::ostream& out, const CheckResult& result) {
  for (const Metric& metric : checkMetrics()) {
    if (metric.group != MetricGroup::Walk || metric.label.empty())
      continue;
    std::string text = format(metric.textFormat, metric.value(result));
    if (!metric.unit.empty())
      text.append(" ").append(metric.unit);
    printValue(out, std::string(metric.label), text);
  }
}

/// The per-leg rows: "label (unit)", right, left, and for limited metrics the limit and
/// PASS when both legs are within it.
void printLegRows(std::ostream& out, const CheckResult& result) {
  printRow(out, "", "right", "left", "limit");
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
    printRow(out, label, format(right.textFormat, rightValue), format(left.textFormat, leftValue),
             limit, mark);
  }
}

void printTable(std::ostream& out, const GaitModel& model, const CheckResult& result) {
  out << "gaitscope check: solver " << toString(model.parameters().solver) << ", walking "
      << toString(model.parameters().direction) << "\n\nWalk";
  if (!result.completed())
    out << " (stopped early: the numbers cover only the " << result.metrics.frames
        << " frames computed before it stopped)";
  out << "\n";
  printWalkRows(out, result);
  out << "\nPer leg\n";
  printLegRows(out, result);
  printRealismSection(out, result);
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

Json metricJson(const Metric& metric, double value) {
  if (metric.kind == MetricKind::Integer)
    return static_cast<std::int64_t>(value);
  return value;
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

} // namespace

void registerCheckCommand(CLI::App& app) {
  struct Options {
    ConfigOptions config;
    bool json = false;
    std::string reference;
    std::optional<std::string> maxGps; ///< --max-gps DEG as given (parseMaxGps)
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "check", "Validate the configuration, run the walk and print its metrics against the "
               "limits (exit 0 when met, 1 when not)");
  addConfigOptions(*command, options->config);
  command->add_flag("--json", options->json, "Print the metrics as one JSON object");
  addReferenceOption(*command, options->reference);
  addMaxGpsOption(*command, options->maxGps,
                  "Make the sagittal GPS part of the verdict: fail above DEG degrees "
                  "(otherwise realism is reported, not judged)");
  command->callback([options] {
    const std::optional<double> maxGps = parseMaxGps(options->maxGps);
    const GaitModel model = loadModel(options->config);
    // Realism needs the shipped normative data; without it check still judges the limits,
    // unless realism was asked for by name.
    const std::optional<NormativeReference> reference =
        referenceForCheck(options->reference, maxGps.has_value());
    CheckOptions checkOptions;
    checkOptions.reference = reference ? &*reference : nullptr;
    checkOptions.referenceClass = options->reference;
    checkOptions.maxGpsDeg = maxGps;
    const CheckResult result = checkWalk(model, checkOptions);
    if (options->json)
      std::cout << checkJson(model, result).dump(2) << "\n";
    else
      printTable(std::cout, model, result);
    std::cout.flush();
    if (!result.passed())
      throw CheckFailed{};
  });
}

} // namespace gaitscope::app
