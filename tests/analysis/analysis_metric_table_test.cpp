// The one table of check's metrics (gaitscope/metric_table.h): the JSON names check has
// always printed, each entry reading its own field, limits agreeing with the verdict, the
// flat list for CSV columns, and the docs listing exactly the table.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope/analysis/check.h"
#include "gaitscope/analysis/metric_table.h"
#include "gaitscope/io/data_paths.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

using namespace gaitscope;

namespace {

std::vector<std::string> tablePaths() {
  std::vector<std::string> paths;
  for (const Metric& metric : checkMetrics())
    paths.push_back(metric.path);
  return paths;
}

/// A result whose every field holds a different value, so each entry must read its own.
CheckResult distinctResult() {
  CheckResult result;
  GaitMetrics& m = result.metrics;
  m.frames = 1001;
  m.cycles = 7;
  m.cycleDuration = 1.5;
  m.strideLength = 2.5;
  m.cadence = 3.5;
  m.speed = 4.5;
  m.maxIkResidual = 5.5;
  result.singularThreshold = 0.125;
  for (int side = 0; side < 2; ++side) {
    LegMetrics& leg = m.legs[side];
    const double base = side == 0 ? 10.0 : 20.0;
    leg.maxStanceSlip = base + 0.1;
    leg.maxPenetration = base + 0.2;
    leg.maxLandingFloat = base + 0.3;
    leg.maxLandingError = base + 0.4;
    leg.maxKneeStepInBandDeg = base + 0.5;
    leg.maxKneeStepOutBandDeg = base + 0.6;
    leg.singularEntriesPerCycle = base + 0.7;
    leg.singularTimePerCycle = base + 0.8;
    leg.stances = static_cast<int>(base) + 1;
    leg.landings = static_cast<int>(base) + 2;
  }
  RealismReport realism;
  realism.dimensionlessSpeed = 30.5;
  realism.scores.gvsThighDeg = {31.5, 33.5};
  realism.scores.gvsKneeDeg = {32.5, 34.5};
  realism.scores.gpsDeg = 35.5;
  realism.events.legs[0] = {36, 37.5, 62.5, 0.0, 1.0};
  realism.events.legs[1] = {38, 39.5, 60.5, 0.0, 1.0};
  realism.kneePeakSwingDeg = 40.5;
  realism.kneePeakSwingPercent = 41.0;
  realism.referenceFootOffPercent = 42.5;
  result.realism = realism;
  return result;
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace

// The names are a contract (scripts, the atlas CSV columns): the JSON paths check printed
// before the table existed, in the same order.
TEST(MetricTable, PathsAreCheckJsonNamesInReportOrder) {
  std::vector<std::string> expected = {"frames",
                                       "cycles",
                                       "cycle_duration_s",
                                       "stride_length_m",
                                       "cadence_steps_per_min",
                                       "speed_m_per_s",
                                       "max_ik_residual_m",
                                       "singular_threshold",
                                       "limits.max_stance_slip_m",
                                       "limits.max_penetration_m",
                                       "limits.max_landing_float_m"};
  for (const char* leg : {"right", "left"})
    for (const char* name :
         {"max_stance_slip_m", "max_penetration_m", "max_landing_float_m", "max_landing_error_m",
          "max_dzeta_per_frame_in_band_deg", "max_dzeta_per_frame_out_of_band_deg",
          "singular_entries_per_cycle", "singular_time_per_cycle_s", "stances", "landings"})
      expected.push_back(std::string("legs.") + leg + "." + name);
  // The realism numbers, as check --json has named them since the realism object exists.
  for (const char* name :
       {"dimensionless_speed", "gvs_thigh_right_deg", "gvs_knee_right_deg", "gvs_thigh_left_deg",
        "gvs_knee_left_deg", "gps_sagittal_deg", "foot_off_percent_right", "foot_off_percent_left",
        "double_support_percent", "knee_peak_swing_deg", "knee_peak_swing_percent",
        "reference_foot_off_percent", "strides_right", "strides_left"})
    expected.push_back(std::string("realism.") + name);
  EXPECT_EQ(tablePaths(), expected);
}

TEST(MetricTable, EachEntryReadsItsOwnField) {
  const CheckResult result = distinctResult();
  const std::map<std::string, double> expected = {
      {"frames", 1001},
      {"cycles", 7},
      {"cycle_duration_s", 1.5},
      {"stride_length_m", 2.5},
      {"cadence_steps_per_min", 3.5},
      {"speed_m_per_s", 4.5},
      {"max_ik_residual_m", 5.5},
      {"singular_threshold", 0.125},
      {"limits.max_stance_slip_m", kMaxStanceSlip},
      {"limits.max_penetration_m", kMaxGroundPenetration},
      {"limits.max_landing_float_m", kMaxLandingFloat},
      {"legs.right.max_stance_slip_m", 10.1},
      {"legs.right.max_penetration_m", 10.2},
      {"legs.right.max_landing_float_m", 10.3},
      {"legs.right.max_landing_error_m", 10.4},
      {"legs.right.max_dzeta_per_frame_in_band_deg", 10.5},
      {"legs.right.max_dzeta_per_frame_out_of_band_deg", 10.6},
      {"legs.right.singular_entries_per_cycle", 10.7},
      {"legs.right.singular_time_per_cycle_s", 10.8},
      {"legs.right.stances", 11},
      {"legs.right.landings", 12},
      {"legs.left.max_stance_slip_m", 20.1},
      {"legs.left.max_penetration_m", 20.2},
      {"legs.left.max_landing_float_m", 20.3},
      {"legs.left.max_landing_error_m", 20.4},
      {"legs.left.max_dzeta_per_frame_in_band_deg", 20.5},
      {"legs.left.max_dzeta_per_frame_out_of_band_deg", 20.6},
      {"legs.left.singular_entries_per_cycle", 20.7},
      {"legs.left.singular_time_per_cycle_s", 20.8},
      {"legs.left.stances", 21},
      {"legs.left.landings", 22},
      {"realism.dimensionless_speed", 30.5},
      {"realism.gvs_thigh_right_deg", 31.5},
      {"realism.gvs_knee_right_deg", 32.5},
      {"realism.gvs_thigh_left_deg", 33.5},
      {"realism.gvs_knee_left_deg", 34.5},
      {"realism.gps_sagittal_deg", 35.5},
      {"realism.foot_off_percent_right", 37.5},
      {"realism.foot_off_percent_left", 39.5},
      {"realism.double_support_percent", 0.0},
      {"realism.knee_peak_swing_deg", 40.5},
      {"realism.knee_peak_swing_percent", 41.0},
      {"realism.reference_foot_off_percent", 42.5},
      {"realism.strides_right", 36},
      {"realism.strides_left", 38},
  };
  ASSERT_EQ(checkMetrics().size(), expected.size());
  for (const Metric& metric : checkMetrics()) {
    ASSERT_EQ(expected.count(metric.path), 1u) << metric.path;
    EXPECT_EQ(metric.value(result), expected.at(metric.path)) << metric.path;
  }
}

TEST(MetricTable, EntriesAreCompleteAndConsistent) {
  std::set<std::string> seen;
  for (const Metric& metric : checkMetrics()) {
    SCOPED_TRACE(metric.path);
    EXPECT_TRUE(seen.insert(metric.path).second) << "duplicate path";
    // The name is the last path component; the path says where the entry sits.
    EXPECT_EQ(metric.path.substr(metric.path.rfind('.') + 1), metric.name);
    switch (metric.group) {
    case MetricGroup::Walk:
      EXPECT_EQ(metric.path, metric.name);
      EXPECT_FALSE(metric.leg);
      break;
    case MetricGroup::Limit:
      EXPECT_EQ(metric.path, "limits." + std::string(metric.name));
      ASSERT_TRUE(metric.limit);
      break;
    case MetricGroup::Leg: {
      ASSERT_TRUE(metric.leg);
      EXPECT_EQ(metric.path, std::string("legs.") +
                                 (*metric.leg == Side::Right ? "right" : "left") + "." +
                                 std::string(metric.name));
      EXPECT_FALSE(metric.label.empty()) << "every per-leg metric is a row of the text table";
      // The other leg has the same metric, with the same description.
      const Metric* other =
          findMetric(std::string("legs.") + (*metric.leg == Side::Right ? "left" : "right") + "." +
                     std::string(metric.name));
      ASSERT_NE(other, nullptr);
      EXPECT_EQ(other->unit, metric.unit);
      EXPECT_EQ(other->meaning, metric.meaning);
      EXPECT_EQ(other->limit, metric.limit);
      // A limited metric has its limits.<name> entry with the same value.
      if (metric.limit) {
        const Metric* limit = findMetric("limits." + std::string(metric.name));
        ASSERT_NE(limit, nullptr);
        EXPECT_EQ(limit->limit, metric.limit);
        EXPECT_EQ(limit->unit, metric.unit);
      }
      break;
    }
    case MetricGroup::Realism:
      EXPECT_EQ(metric.path, "realism." + std::string(metric.name));
      EXPECT_FALSE(metric.leg);
      EXPECT_FALSE(metric.limit) << "realism is judged only by check --max-gps";
      EXPECT_FALSE(metric.label.empty()) << "every realism number is a row of the text report";
      EXPECT_NE(metric.readRealism, nullptr);
      break;
    }
    EXPECT_FALSE(metric.meaning.empty());
    // Markdown-safe: the docs table prints the meanings as they are.
    EXPECT_EQ(metric.meaning.find('|'), std::string::npos);
    EXPECT_FALSE(metric.textFormat.empty());
  }
  EXPECT_EQ(findMetric("no_such_metric"), nullptr);
  EXPECT_EQ(findMetric("legs.right"), nullptr);
}

// The table's limits are the ones the verdict uses: a leg at a limit passes, just above fails.
TEST(MetricTable, LimitsAgreeWithTheVerdict) {
  int limited = 0;
  for (const Metric& metric : checkMetrics()) {
    if (metric.group != MetricGroup::Leg || !metric.limit)
      continue;
    ++limited;
    SCOPED_TRACE(metric.path);
    const std::map<std::string_view, double LegMetrics::*> fields = {
        {"max_stance_slip_m", &LegMetrics::maxStanceSlip},
        {"max_penetration_m", &LegMetrics::maxPenetration},
        {"max_landing_float_m", &LegMetrics::maxLandingFloat}};
    ASSERT_EQ(fields.count(metric.name), 1u);
    CheckResult result;
    LegMetrics& leg = result.metrics.legs[static_cast<int>(*metric.leg)];
    leg.*fields.at(metric.name) = *metric.limit;
    EXPECT_EQ(metric.value(result), *metric.limit);
    EXPECT_TRUE(result.passed());
    leg.*fields.at(metric.name) = std::nextafter(*metric.limit, 1.0);
    EXPECT_FALSE(result.passed());
  }
  EXPECT_EQ(limited, 6); // three limits, two legs
}

TEST(MetricTable, FlattenListsEveryMetricInTableOrder) {
  GaitParameters parameters;
  parameters.cycles = 2;
  const NormativeReference reference = loadDefaultNormativeReference();
  CheckOptions options;
  options.reference = &reference;
  const CheckResult result = checkWalk(GaitModel(parameters), options);
  const std::vector<NamedValue> values = flattenMetrics(result);
  ASSERT_EQ(values.size(), checkMetrics().size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const Metric& metric = checkMetrics()[i];
    EXPECT_EQ(values[i].path, metric.path);
    EXPECT_EQ(values[i].kind, metric.kind);
    EXPECT_EQ(values[i].value, metric.value(result));
    if (metric.kind == MetricKind::Integer) {
      EXPECT_EQ(values[i].value, std::floor(values[i].value)) << metric.path;
    }
  }
  EXPECT_EQ(findMetric("frames")->value(result), 1 + 2 * 6 * parameters.stepsPerState);
  EXPECT_EQ(findMetric("legs.left.landings")->value(result), 2);
  EXPECT_EQ(findMetric("realism.strides_right")->value(result), 1);
  EXPECT_EQ(findMetric("realism.gps_sagittal_deg")->value(result), result.realism->scores.gpsDeg);
}

// Without a reference the result has no realism: its numbers read as NaN (null in JSON).
TEST(MetricTable, RealismNumbersAreNotAvailableWithoutAReference) {
  GaitParameters parameters;
  parameters.cycles = 2;
  const CheckResult result = checkWalk(GaitModel(parameters));
  EXPECT_FALSE(result.realism);
  for (const Metric& metric : checkMetrics())
    if (metric.group == MetricGroup::Realism) {
      EXPECT_TRUE(std::isnan(metric.value(result))) << metric.path;
    }
}

// docs/configuration.md lists the table: one row per walk/limit metric and one per per-leg
// metric (as legs.<leg>.NAME), with the unit, the kind and the meaning, in table order.
TEST(MetricTable, DocsListExactlyTheTable) {
  const std::string docs =
      readText(std::filesystem::path(GAITSCOPE_SOURCE_DIR) / "docs/configuration.md");
  ASSERT_FALSE(docs.empty());
  std::vector<std::string> expected;
  for (const Metric& metric : checkMetrics()) {
    if (metric.leg == Side::Left)
      continue;
    const std::string path =
        metric.group == MetricGroup::Leg ? "legs.<leg>." + std::string(metric.name) : metric.path;
    expected.push_back("| `" + path + "` | " +
                       (metric.unit.empty() ? std::string("-") : std::string(metric.unit)) + " | " +
                       (metric.kind == MetricKind::Integer ? "integer" : "number") + " | " +
                       metric.meaning + " |");
  }
  const std::string header = "| JSON path | unit | kind | meaning |\n|---|---|---|---|\n";
  const auto start = docs.find(header);
  ASSERT_NE(start, std::string::npos) << "the metric table's header is missing";
  std::istringstream rows(docs.substr(start + header.size()));
  std::vector<std::string> documented;
  for (std::string line; std::getline(rows, line) && line.rfind("|", 0) == 0;)
    documented.push_back(line);
  EXPECT_EQ(documented, expected);
}

// Titles show a metric in words: every entry has words, different ones (so two metrics
// never read alike), each leg's naming its leg, a limit naming what it limits.
TEST(MetricTable, EveryMetricHasItsOwnWords) {
  std::set<std::string> seen;
  for (const Metric& metric : checkMetrics()) {
    const std::string words = metricWords(metric.path);
    EXPECT_FALSE(words.empty()) << metric.path;
    EXPECT_EQ(words.find('_'), std::string::npos) << metric.path << ": " << words;
    EXPECT_TRUE(seen.insert(words).second) << metric.path << " reads like another: " << words;
    if (metric.group == MetricGroup::Leg) {
      EXPECT_TRUE(words.ends_with(*metric.leg == Side::Right ? ", right leg" : ", left leg"))
          << words;
    }
    if (!metric.label.empty() && metric.group != MetricGroup::Limit) {
      EXPECT_EQ(words.rfind(std::string(metric.label), 0), 0u) << words;
    }
  }
  EXPECT_EQ(metricWords("legs.right.singular_time_per_cycle_s"),
            "singular-band time per cycle, right leg");
  EXPECT_EQ(metricWords("limits.max_stance_slip_m"), "limit of max stance slip");
  EXPECT_EQ(metricWords("singular_threshold"), "singular threshold");
  EXPECT_EQ(metricWords("no_such_metric"), "");
}
