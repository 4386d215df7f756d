// check's table and JSON called in process (io/check_report.h), read back independently: the
// JSON parsed and compared with the metric table's values, the text table's rows with the
// metric labels and their numbers, and the verdicts with the result's own.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "gaitscope/analysis/check.h"
#include "gaitscope/analysis/metric_table.h"
#include "gaitscope/io/check_report.h"
#include "gaitscope/io/config.h"
#include "gaitscope/io/reference_choice.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;
using gaitscope::testing::sourcePath;
using gaitscope::testing::splitLines;

namespace {

struct Checked {
  GaitModel model;
  CheckResult result;
};

Checked check(const std::string& preset, const std::string& referenceClass,
              std::optional<double> maxGps, const NormativeReference* reference) {
  ConfigOptions config;
  if (!preset.empty())
    config.configPath = sourcePath("data/presets/" + preset + ".json").string();
  GaitModel model = loadModel(config);
  CheckOptions options;
  options.reference = reference;
  options.referenceClass = referenceClass;
  options.maxGpsDeg = maxGps;
  CheckResult result = checkWalk(model, options);
  return {std::move(model), std::move(result)};
}

const NormativeReference& shipped() {
  static const NormativeReference reference = loadShippedReference("");
  return reference;
}

/// The JSON value at a dotted path, or null.
const nlohmann::json* at(const nlohmann::json& document, const std::string& path) {
  const nlohmann::json* node = &document;
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    const std::string name = path.substr(start, dot - start);
    if (!node->is_object() || !node->contains(name))
      return nullptr;
    node = &(*node)[name];
    if (dot == std::string::npos)
      return node;
    start = dot + 1;
  }
}

void expectJsonAgreesWithTheMetricTable(const Checked& c) {
  const nlohmann::json document = nlohmann::json::parse(checkJson(c.model, c.result).dump(2));
  EXPECT_EQ(document["passed"], c.result.passed());
  EXPECT_EQ(document["completed"], c.result.completed());
  if (c.result.stopReason)
    EXPECT_EQ(document["error"], *c.result.stopReason);
  else
    EXPECT_TRUE(document["error"].is_null());
  EXPECT_EQ(document["solver"], toString(c.model.parameters().solver));
  EXPECT_EQ(document["direction"], toString(c.model.parameters().direction));
  int numbers = 0;
  for (const Metric& metric : checkMetrics()) {
    if (metric.group == MetricGroup::Realism && !c.result.realism)
      continue; // "realism": null, checked below
    const double value = metric.value(c.result);
    const nlohmann::json* node = at(document, metric.path);
    ASSERT_NE(node, nullptr) << metric.path;
    if (metric.group == MetricGroup::Realism && !std::isfinite(value)) {
      EXPECT_TRUE(node->is_null()) << metric.path;
      continue;
    }
    ASSERT_TRUE(node->is_number()) << metric.path << " = " << node->dump();
    EXPECT_EQ(node->is_number_integer(), metric.kind == MetricKind::Integer) << metric.path;
    EXPECT_EQ(node->get<double>(), value) << metric.path; // shortest round trip: exact
    ++numbers;
  }
  EXPECT_GT(numbers, 30);
  if (c.result.realism) {
    EXPECT_EQ(document["realism"]["reference_class"], c.result.realism->referenceClass);
    EXPECT_EQ(document["realism"]["reference_class_chosen_by"],
              c.result.realism->referenceClassByName ? "name" : "speed");
    EXPECT_EQ(document["realism"].contains("max_gps_deg"), c.result.maxGpsDeg.has_value());
  } else {
    EXPECT_TRUE(document["realism"].is_null());
  }
}

/// The first number in `text` (or NaN for "n/a").
double firstNumber(const std::string& text) {
  const auto start = text.find_first_of("-0123456789");
  if (text.find("n/a") != std::string::npos &&
      (start == std::string::npos || text.find("n/a") < start))
    return std::nan("");
  return start == std::string::npos ? std::nan("") : std::strtod(text.c_str() + start, nullptr);
}

/// The text table's line of a row label ("  <label>  …"), after `from`; its index.
std::size_t rowOf(const std::vector<std::string>& lines, const std::string& label,
                  std::size_t from) {
  for (std::size_t i = from; i < lines.size(); ++i)
    if (lines[i].rfind("  " + label + "  ", 0) == 0 || lines[i] == "  " + label)
      return i;
  return lines.size();
}

/// A printed number against the value: the formats keep at least 3 significant digits or 3
/// decimals.
void expectPrinted(double printed, double value, const std::string& what) {
  if (!std::isfinite(value)) {
    EXPECT_TRUE(std::isnan(printed)) << what;
    return;
  }
  EXPECT_NEAR(printed, value, 1e-3 * std::abs(value) + 5e-4) << what;
}

void expectTableAgreesWithTheMetricTable(const Checked& c, const std::string& namedBy) {
  std::ostringstream out;
  writeCheckTable(out, c.model, c.result, {.classNamedBy = namedBy});
  const std::vector<std::string> lines = splitLines(out.str());
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "gaitscope check: solver " +
                          std::string(toString(c.model.parameters().solver)) + ", walking " +
                          toString(c.model.parameters().direction));
  std::size_t row = 0;
  int rows = 0;
  for (const Metric& metric : checkMetrics()) {
    if (metric.label.empty() || metric.group == MetricGroup::Limit ||
        (metric.group == MetricGroup::Leg && metric.leg != Side::Right) ||
        (metric.group == MetricGroup::Realism && !c.result.realism))
      continue;
    std::string label(metric.label);
    if (metric.group == MetricGroup::Leg && !metric.unit.empty())
      label += " (" + std::string(metric.unit) + ")";
    const std::size_t found = rowOf(lines, label, row);
    ASSERT_LT(found, lines.size()) << "no row '" << label << "' after line " << row << ":\n"
                                   << out.str();
    row = found + 1;
    ++rows;
    const std::string values = lines[found].substr(2 + label.size());
    if (metric.group != MetricGroup::Leg) {
      expectPrinted(firstNumber(values), metric.value(c.result), metric.path);
      continue;
    }
    // right, left, then the limit and PASS/FAIL when limited
    std::istringstream fields(values);
    std::string right, left, limit, mark;
    fields >> right >> left >> limit >> mark;
    const Metric& leftMetric = *findMetric("legs.left." + std::string(metric.name));
    const double rightValue = metric.value(c.result), leftValue = leftMetric.value(c.result);
    expectPrinted(std::strtod(right.c_str(), nullptr), rightValue, metric.path);
    expectPrinted(std::strtod(left.c_str(), nullptr), leftValue, leftMetric.path);
    if (metric.limit) {
      EXPECT_EQ(std::strtod(limit.c_str(), nullptr), *metric.limit) << metric.path;
      EXPECT_EQ(mark, rightValue <= *metric.limit && leftValue <= *metric.limit ? "PASS" : "FAIL")
          << metric.path;
    } else {
      EXPECT_TRUE(limit.empty()) << metric.path << ": " << lines[found];
    }
  }
  EXPECT_GE(rows, c.result.realism ? 30 : 17); // 7 walk rows, 10 leg rows, 14 realism rows
  const std::string text = out.str();
  if (c.result.realism) {
    const bool named = c.result.realism->referenceClassByName;
    EXPECT_NE(text.find("against the \"" + c.result.realism->referenceClass + "\" class"),
              std::string::npos);
    EXPECT_EQ(text.find(namedBy) != std::string::npos, named) << text;
    EXPECT_EQ(text.find("nearest to this speed") != std::string::npos, !named) << text;
  } else {
    EXPECT_EQ(text.find("\nRealism"), std::string::npos) << text;
  }
  EXPECT_EQ(text.find("\nRun: FAIL, the walk stopped early: ") != std::string::npos,
            !c.result.completed());
  EXPECT_EQ(lines.back().rfind(c.result.passed() ? "Result: PASS" : "Result: FAIL", 0), 0u)
      << lines.back();
}

TEST(CheckReport, TheDefaultWalkWithRealismByItsSpeed) {
  const Checked c = check("", "", std::nullopt, &shipped());
  ASSERT_TRUE(c.result.realism);
  EXPECT_TRUE(c.result.passed());
  expectJsonAgreesWithTheMetricTable(c);
  expectTableAgreesWithTheMetricTable(c, "named by the test");
}

TEST(CheckReport, ANamedClassAndAGpsLimitThatFails) {
  const Checked c = check("brisk", "slow", 3.0, &shipped());
  ASSERT_TRUE(c.result.realism);
  EXPECT_TRUE(c.result.realism->referenceClassByName);
  EXPECT_FALSE(c.result.meetsGpsLimit());
  EXPECT_FALSE(c.result.passed());
  expectJsonAgreesWithTheMetricTable(c);
  expectTableAgreesWithTheMetricTable(c, "named by the test");
  std::ostringstream out;
  writeRealismSection(out, c.result, {.classNamedBy = "chosen in the test"});
  EXPECT_NE(out.str().find("(limit 3 deg: FAIL)"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("chosen in the test"), std::string::npos) << out.str();
}

TEST(CheckReport, AWalkThatStopsEarlyAndOneWithoutRealism) {
  const Checked stopped = check("paper-cannot-walk", "", std::nullopt, &shipped());
  ASSERT_FALSE(stopped.result.completed());
  expectJsonAgreesWithTheMetricTable(stopped);
  expectTableAgreesWithTheMetricTable(stopped, "named in the test");
  const Checked plain = check("stroll", "", std::nullopt, nullptr);
  ASSERT_FALSE(plain.result.realism);
  expectJsonAgreesWithTheMetricTable(plain);
  expectTableAgreesWithTheMetricTable(plain, "named in the test");
}

TEST(ReferenceChoice, AnUnknownClassIsRefusedListingTheClasses) {
  try {
    loadShippedReference("brisk_walk");
    FAIL() << "no error";
  } catch (const UnknownReferenceClassError& e) {
    EXPECT_EQ(e.name(), "brisk_walk");
    EXPECT_EQ(e.known(), shipped().classNames());
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
  }
  const CheckReference chosen = chooseCheckReference("", false);
  ASSERT_TRUE(chosen.reference);
  EXPECT_EQ(chosen.reference->classNames(), shipped().classNames());
  EXPECT_TRUE(chosen.whyNone.empty());
  EXPECT_THROW(chooseCheckReference("brisk_walk", false), UnknownReferenceClassError);
}

} // namespace
