// The realism flags of check and fit, and check's realism section and JSON object, both
// read from core's metric table (its Realism entries, declared in realismScalars()).
#include "realism_options.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "flag_text.h"
#include "flag_values.h"
#include "gaitscope/analysis/metric_table.h"
#include "gaitscope/io/data_paths.h"
#include "help_texts.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

namespace gaitscope::app {
namespace {

std::string format(std::string_view pattern, double value) {
  if (!std::isfinite(value))
    return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, std::string(pattern).c_str(), value);
  return text;
}

} // namespace

void addReferenceOption(CLI::App& command, std::string& referenceClass) {
  static const std::string kDefault = "default: the one nearest to the walk's dimensionless speed";
  CLI::Option* option =
      command
          .add_option("--reference", referenceClass,
                      "Normative speed class to compare with (a class of the normative data, "
                      "data/normative/; " +
                          kDefault + ")")
          ->type_name("CLASS")
          ->each([](const std::string& value) {
            // Empty would mean "by speed" below: given on purpose, it is a mistake.
            if (!value.empty())
              return;
            std::string classes;
            try {
              classes = joined(loadDefaultNormativeReference().classNames(), ", ");
            } catch (const NormativeDataError&) {
              classes = "the classes of the normative data";
            }
            throw FlagError("--reference '': the class name is empty; allowed: " + classes +
                            " (or no --reference: the class nearest the walk's speed)");
          });
  // The classes are the data's: read only when help is printed.
  describeWhenHelpIsShown(option, [] {
    try {
      return "Normative speed class to compare with (" +
             joined(loadDefaultNormativeReference().classNames(), ", ") + "; " + kDefault + ")";
    } catch (const NormativeDataError&) {
      return std::string();
    }
  });
}

void addMaxGpsOption(CLI::App& command, std::optional<std::string>& text, const std::string& help) {
  command.add_option("--max-gps", text, help)->type_name("DEG");
}

std::optional<double> parseMaxGps(const std::optional<std::string>& text) {
  if (!text)
    return std::nullopt;
  const std::optional<double> degrees = parseNumber<double>(*text);
  if (!degrees || !(std::isfinite(*degrees) && *degrees >= 0.0))
    throw FlagError("--max-gps " + quoted(*text) +
                    ": allowed: a finite number ≥ 0, the largest sagittal GPS in degrees");
  return degrees;
}

NormativeReference loadReference(const std::string& referenceClass) {
  NormativeReference reference;
  try {
    reference = loadDefaultNormativeReference();
  } catch (const NormativeDataError& e) {
    throw RuntimeFailure(std::string("cannot read the normative data: ") + e.what());
  }
  if (!referenceClass.empty() && !reference.find(referenceClass))
    throw FlagError("--reference '" + referenceClass + "': " +
                    UnknownReferenceClassError(referenceClass, reference.classNames()).what());
  return reference;
}

std::optional<NormativeReference> referenceForCheck(const std::string& referenceClass,
                                                    bool gpsLimit) {
  if (!referenceClass.empty() || gpsLimit)
    return loadReference(referenceClass);
  try {
    return loadReference("");
  } catch (const RuntimeFailure& e) {
    std::cerr << "gaitscope: realism not reported: " << e.what() << "\n";
    return std::nullopt;
  }
}

RealismReport analyseRealism(const GaitModel& model, const std::string& referenceClass) {
  const NormativeReference reference = loadReference(referenceClass);
  CheckOptions options;
  options.reference = &reference;
  options.referenceClass = referenceClass;
  return std::move(*checkWalk(model, options).realism);
}

void printRealismSection(std::ostream& out, const CheckResult& result) {
  if (!result.realism)
    return;
  const RealismReport& realism = *result.realism;
  out << "\nRealism (sagittal scores against the \"" << realism.referenceClass
      << "\" class of the normative data, "
      << (realism.referenceClassByName ? "named by --reference" : "nearest to this speed")
      << (result.maxGpsDeg ? "" : "; reported, not judged") << ")\n";
  for (const Metric& metric : checkMetrics()) {
    if (metric.group != MetricGroup::Realism)
      continue;
    std::string text = format(metric.textFormat, metric.value(result));
    if (!metric.unit.empty() && text != "n/a")
      text.append(metric.unit == "%" ? " %" : " " + std::string(metric.unit));
    if (metric.name == "gps_sagittal_deg" && result.maxGpsDeg)
      text.append("   (limit ")
          .append(format("%g", *result.maxGpsDeg))
          .append(" deg: ")
          .append(result.meetsGpsLimit() ? "PASS)" : "FAIL)");
    char line[160];
    std::snprintf(line, sizeof line, "  %-36s %s", std::string(metric.label).c_str(), text.c_str());
    out << line << "\n";
  }
  if (!realism.complete())
    out << "  (no complete stride of each leg: a stride runs from a foot strike to the next "
           "one of that foot; walk at least 2 cycles)\n";
}

nlohmann::ordered_json realismJson(const CheckResult& result) {
  using Json = nlohmann::ordered_json;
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

} // namespace gaitscope::app
