// One atlas cell in core: what it computes (against check's own functions and validation),
// its CSV row, and the questions the views ask of a table (metrics, slices, positions).
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope/analysis/check.h"
#include "gaitscope/analysis/metric_table.h"
#include "gaitscope/analysis/normative.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/sweep/atlas.h"
#include "gaitscope/sweep/atlas_cell.h"
#include "gaitscope/sweep/atlas_table.h"
#include "sweep_atlas_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

using namespace gaitscope;

namespace {

std::vector<double> evaluate(const GaitParameters& parameters, AtlasCellText* text = nullptr) {
  std::vector<double> values(atlasValueColumns().size());
  const AtlasCellText result = evaluateAtlasCell(parameters, values);
  if (text)
    *text = result;
  return values;
}

std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else if (c != '\n') {
      fields.back() += c;
    }
  }
  return fields;
}

} // namespace

TEST(AtlasCell, AFeasibleCellHasCheckVerdictAndEveryMetricOfCheck) {
  GaitParameters parameters;
  parameters.thetaMaxDeg = 25.0;
  // With the shipped normative data (as check scores its walk) and without.
  const NormativeReference reference = loadDefaultNormativeReference();
  CheckOptions withRealism;
  withRealism.reference = &reference;
  for (const CheckOptions& options : {CheckOptions{}, withRealism}) {
    std::vector<double> values(atlasValueColumns().size());
    const AtlasCellText text = evaluateAtlasCell(parameters, values, options);
    const CheckResult check = checkWalk(GaitModel(parameters), options);
    EXPECT_EQ(values[kFeasibleColumn], 1.0);
    EXPECT_EQ(values[kCompletedColumn], check.completed() ? 1.0 : 0.0);
    EXPECT_EQ(values[kPassedColumn], check.passed() ? 1.0 : 0.0);
    EXPECT_TRUE(text.problemKey.empty());
    EXPECT_TRUE(text.problem.empty());
    const auto columns = atlasValueColumns();
    ASSERT_EQ(columns.size(), kFirstMetricColumn + checkMetrics().size());
    int realismNumbers = 0;
    for (const Metric& metric : checkMetrics()) {
      std::size_t c = kFirstMetricColumn;
      while (c < columns.size() && columns[c].name != metric.path)
        ++c;
      ASSERT_LT(c, columns.size()) << metric.path;
      EXPECT_EQ(columns[c].unit, metric.unit) << metric.path;
      const double expected = metric.value(check);
      if (std::isnan(expected))
        EXPECT_TRUE(std::isnan(values[c])) << metric.path;
      else
        EXPECT_EQ(values[c], expected) << metric.path; // bit for bit
      realismNumbers += metric.group == MetricGroup::Realism && !std::isnan(values[c]);
    }
    EXPECT_EQ(realismNumbers > 0, options.reference != nullptr);
  }
}

TEST(AtlasCell, AGpsLimitIsPartOfTheVerdictAsInCheck) {
  const NormativeReference reference = loadDefaultNormativeReference();
  CheckOptions strict;
  strict.reference = &reference;
  strict.maxGpsDeg = 1.0; // the default walk's sagittal GPS is about 10 degrees
  std::vector<double> values(atlasValueColumns().size());
  const AtlasCellText text = evaluateAtlasCell(GaitParameters{}, values, strict);
  EXPECT_EQ(values[kCompletedColumn], 1.0);
  EXPECT_EQ(values[kPassedColumn], 0.0);
  EXPECT_NE(text.problem.find("realism.gps_sagittal_deg"), std::string::npos) << text.problem;
  EXPECT_NE(text.problem.find("--max-gps 1"), std::string::npos) << text.problem;
}

TEST(AtlasCell, AnInfeasibleCellNamesTheFirstIssueAndHasNoMetrics) {
  GaitParameters parameters;
  parameters.stepLength = 5.0;
  parameters.singularThreshold = 0.9;
  AtlasCellText text;
  const std::vector<double> values = evaluate(parameters, &text);
  const auto issues = validateParameters(parameters);
  ASSERT_FALSE(issues.empty());
  EXPECT_EQ(text.problemKey, issues.front().field);
  EXPECT_EQ(text.problem, issues.front().message());
  EXPECT_EQ(values[kFeasibleColumn], 0.0);
  EXPECT_EQ(values[kCompletedColumn], 0.0);
  EXPECT_EQ(values[kPassedColumn], 0.0);
  for (std::size_t c = kFirstMetricColumn; c < values.size(); ++c)
    EXPECT_TRUE(std::isnan(values[c])) << atlasValueColumns()[c].name;
}

TEST(AtlasCell, RangeLimitsLandOnTheRightSide) {
  // singular_threshold is allowed in (0, 0.5]: 0.5 itself is inside, the next double out.
  GaitParameters parameters;
  parameters.singularThreshold = 0.5;
  EXPECT_EQ(evaluate(parameters)[kFeasibleColumn], 1.0);
  parameters.singularThreshold = std::nextafter(0.5, 1.0);
  AtlasCellText text;
  EXPECT_EQ(evaluate(parameters, &text)[kFeasibleColumn], 0.0);
  EXPECT_EQ(text.problemKey, "singular_threshold");
  // And through a sweep whose middle value is exactly the limit.
  const std::vector<std::string> texts = {"singular_threshold=0.25:0.75:3"};
  const AtlasGrid grid(GaitParameters{}, parseSweeps(texts));
  EXPECT_EQ(grid.parametersOf(1).singularThreshold, 0.5);
  EXPECT_EQ(evaluate(grid.parametersOf(1))[kFeasibleColumn], 1.0);
  EXPECT_EQ(evaluate(grid.parametersOf(2), &text)[kFeasibleColumn], 0.0);
  EXPECT_EQ(text.problemKey, "singular_threshold");
}

TEST(AtlasCell, TheReachBoundaryLiesBetweenNeighbouringCells) {
  // Longer steps stop being reachable at some length: every cell agrees with validation,
  // the feasible cells come first, and the first infeasible one names step_length.
  const std::vector<std::string> texts = {"step_length=0.6:0.8:81"};
  const AtlasGrid grid(GaitParameters{}, parseSweeps(texts));
  int firstInfeasible = -1;
  for (int i = 0; i < 81; ++i) {
    const GaitParameters p = grid.parametersOf(i);
    AtlasCellText text;
    const bool feasible = evaluate(p, &text)[kFeasibleColumn] == 1.0;
    EXPECT_EQ(feasible, validateParameters(p).empty()) << p.stepLength;
    if (!feasible && firstInfeasible < 0) {
      firstInfeasible = i;
      EXPECT_EQ(text.problemKey, "step_length") << text.problem;
    }
    if (firstInfeasible >= 0) {
      EXPECT_FALSE(feasible) << "feasible again at step_length " << p.stepLength;
    }
  }
  ASSERT_GT(firstInfeasible, 0) << "the range should start feasible and end infeasible";
}

TEST(AtlasCell, ThePaperSolverSlipsOrLosesTheWalk) {
  GaitParameters slipping;
  slipping.solver = SolverMode::Paper;
  AtlasCellText text;
  std::vector<double> values = evaluate(slipping, &text);
  EXPECT_EQ(values[kFeasibleColumn], 1.0);
  EXPECT_EQ(values[kCompletedColumn], 1.0);
  EXPECT_EQ(values[kPassedColumn], 0.0);
  EXPECT_NE(text.problem.find("max_stance_slip_m"), std::string::npos) << text.problem;
  EXPECT_NE(text.problem.find("above the limit"), std::string::npos) << text.problem;

  GaitParameters lost = slipping;
  lost.stepLength = 0.8;
  lost.lean.c2DegPerS2 = -1000.0;
  values = evaluate(lost, &text);
  const CheckResult check = checkWalk(GaitModel(lost));
  ASSERT_FALSE(check.completed());
  EXPECT_EQ(values[kFeasibleColumn], 1.0);
  EXPECT_EQ(values[kCompletedColumn], 0.0);
  EXPECT_EQ(values[kPassedColumn], 0.0);
  EXPECT_EQ(text.problem, *check.stopReason);
  EXPECT_TRUE(text.problemKey.empty());
  for (std::size_t c = kFirstMetricColumn; c < values.size(); ++c)
    EXPECT_TRUE(std::isnan(values[c]));
}

TEST(AtlasCsv, RowsHoldShortestNumbersEmptyFieldsAndQuotedTexts) {
  const std::vector<std::string> texts = {"theta_max_deg=10:40:4", "step_length=0.1:0.3:3"};
  const AtlasGrid grid(GaitParameters{}, parseSweeps(texts));
  const std::string header = atlasCsvHeader(grid);
  const auto names = csvFields(header);
  ASSERT_GE(names.size(), 7u);
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 7),
            (std::vector<std::string>{"theta_max_deg", "step_length", "feasible", "completed",
                                      "passed", "problem_key", "problem"}));
  EXPECT_EQ(names.size(), 7 + checkMetrics().size());
  for (std::size_t m = 0; m < checkMetrics().size(); ++m)
    EXPECT_EQ(names[7 + m], checkMetrics()[m].path);

  std::vector<double> values(atlasValueColumns().size(), std::numeric_limits<double>::quiet_NaN());
  values[kFeasibleColumn] = 1.0;
  values[kCompletedColumn] = 0.0;
  values[kPassedColumn] = 0.0;
  values[kFirstMetricColumn] = 0.1;
  values[kFirstMetricColumn + 1] = 1.0 / 3.0;
  values[kFirstMetricColumn + 2] = 325.0;
  const AtlasCellText text{"", "a problem, \"quoted\", with commas"};
  std::string row;
  appendAtlasCsvRow(row, grid, grid.cellAt({1, 2, 0}), values, text);
  ASSERT_EQ(row.back(), '\n');
  EXPECT_NE(row.find("\"a problem, \"\"quoted\"\", with commas\""), std::string::npos) << row;
  const auto fields = csvFields(row);
  ASSERT_EQ(fields.size(), names.size());
  EXPECT_EQ(fields[0], "20");
  EXPECT_EQ(fields[1], "0.3");
  EXPECT_EQ(fields[2], "1");
  EXPECT_EQ(fields[3], "0");
  EXPECT_EQ(fields[5], "");
  EXPECT_EQ(fields[6], text.problem);
  EXPECT_EQ(fields[7], "0.1");
  EXPECT_EQ(std::strtod(fields[8].c_str(), nullptr), 1.0 / 3.0); // round trip
  EXPECT_EQ(fields[9], "325");
  for (std::size_t f = 10; f < fields.size(); ++f)
    EXPECT_EQ(fields[f], "") << names[f]; // NaN: no number
}

TEST(AtlasAxisLabels, AreTheFewestDecimalsThatKeepEveryValueWithinATenthOfACell) {
  const auto labels = [](const std::string& sweep) {
    const SweepAxis axis = parseSweep(sweep);
    const int decimals = atlasAxisDecimals(axis);
    std::vector<std::string> out;
    for (int i = 0; i < axis.count; ++i) {
      out.push_back(atlasAxisLabel(axis, i, decimals));
      // The label reads back within a tenth of a cell of the value it names.
      EXPECT_LE(std::abs(std::strtod(out.back().c_str(), nullptr) - axis.value(i)),
                0.1 * axis.step() + 1e-12)
          << sweep << " " << out.back();
    }
    return out;
  };
  EXPECT_EQ(labels("theta_max_deg=10:40:4"), (std::vector<std::string>{"10", "20", "30", "40"}));
  EXPECT_EQ(labels("step_length=0.5:1.25:4"),
            (std::vector<std::string>{"0.5", "0.75", "1", "1.25"})); // exact: 0.75 stays
  const auto theta = labels("theta_max_deg=20:40:40");               // steps of 20/39
  EXPECT_EQ(theta[1], "20.5");
  EXPECT_EQ(theta[37], "39");
  EXPECT_EQ(theta.back(), "40");
  const auto lean = labels("lean.c2=-600:-400:3");
  EXPECT_EQ(lean, (std::vector<std::string>{"-600", "-500", "-400"}));
  // 0.3 + 1/59 = 0.31695: two decimals may miss by 0.005, over a tenth of the 0.017 cell
  EXPECT_EQ(labels("step_length=0.3:1.3:60")[1], "0.317");
  EXPECT_EQ(labels("step_length=0.5:0.5:1"), (std::vector<std::string>{"0.5"}));
}

TEST(AtlasCsv, ASweptKeyThatIsAlsoACheckNumberLeavesEveryColumnNameUnique) {
  // cycles and singular_threshold are configuration keys that check also reports.
  const std::vector<std::string> texts = {"cycles=1:3:3", "singular_threshold=0.05:0.1:2"};
  const AtlasGrid grid(GaitParameters{}, parseSweeps(texts));
  const auto names = csvFields(atlasCsvHeader(grid));
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  EXPECT_EQ(names[0], "cycles");
  EXPECT_EQ(names[1], "singular_threshold");
  const std::vector<std::string> valueNames = atlasValueColumnNames(grid);
  ASSERT_EQ(valueNames.size(), atlasValueColumns().size());
  std::size_t renamed = 0;
  for (std::size_t c = 0; c < valueNames.size(); ++c) {
    const std::string& own = atlasValueColumns()[c].name;
    if (own == "cycles" || own == "singular_threshold") {
      EXPECT_EQ(valueNames[c], "check." + own);
      ++renamed;
    } else {
      EXPECT_EQ(valueNames[c], own);
    }
  }
  EXPECT_EQ(renamed, 2u);
  // Without such a sweep the names are the columns' own (the metric table's paths).
  const std::vector<std::string> stepOnly = {"step_length=0.5:0.6:2"};
  const AtlasGrid other(GaitParameters{}, parseSweeps(stepOnly));
  for (std::size_t c = 0; c < valueNames.size(); ++c)
    EXPECT_EQ(atlasValueColumnNames(other)[c], atlasValueColumns()[c].name);
}

namespace {

/// A 3 × 2 atlas table with hand-set values: column 3 = right leg, 4 = left leg.
AtlasTable smallTable() {
  const std::vector<std::string> texts = {"theta_max_deg=10:30:3", "step_length=0.5:0.6:2"};
  AtlasTable table{AtlasGrid(GaitParameters{}, parseSweeps(texts)), {}, {}, {}};
  table.columns = {{"feasible", ""},
                   {"completed", ""},
                   {"passed", ""},
                   {"legs.right.singular_time_per_cycle_s", "s"},
                   {"legs.left.singular_time_per_cycle_s", "s"},
                   {"speed_m_per_s", "m/s"}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int cell = 0; cell < 6; ++cell) {
    const bool feasible = cell != 5;
    table.values.insert(table.values.end(), {feasible ? 1.0 : 0.0, feasible ? 1.0 : 0.0,
                                             feasible ? 1.0 : 0.0, feasible ? 0.1 * cell : nan,
                                             feasible ? 0.25 : nan, feasible ? 1.0 + cell : nan});
    table.texts.push_back({});
  }
  return table;
}

} // namespace

TEST(AtlasTable, MetricsAreColumnsOrTheLargerOfTwoLegs) {
  const AtlasTable table = smallTable();
  const AtlasMetric legs = findAtlasMetric(table, kDefaultAtlasMetric);
  EXPECT_EQ(legs.unit, "s");
  EXPECT_EQ(legs.value(table, 0), 0.25);
  EXPECT_EQ(legs.value(table, 4), 0.4);
  EXPECT_TRUE(std::isnan(legs.value(table, 5)));
  // Titles in words with the unit; the dotted name stays the name.
  EXPECT_EQ(legs.words, "singular-band time per cycle, max of both legs");
  EXPECT_EQ(atlasMetricTitle(legs), "singular-band time per cycle, max of both legs (s)");
  EXPECT_EQ(legs.name, kDefaultAtlasMetric);
  const AtlasMetric speed = findAtlasMetric(table, "speed_m_per_s");
  EXPECT_EQ(speed.unit, "m/s");
  EXPECT_EQ(atlasMetricTitle(speed), "speed (m/s)");
  EXPECT_EQ(findAtlasMetric(table, "feasible").words, "feasible (1 = yes)");
  EXPECT_EQ(speed.value(table, 3), 4.0);
  const auto names = atlasMetricNames(table);
  EXPECT_EQ(names.back(), kDefaultAtlasMetric);
  const std::string message = usageError([&] { findAtlasMetric(table, "speed"); });
  EXPECT_EQ(message.rfind("metric 'speed': ", 0), 0u) << message;
  for (const std::string& name : names)
    EXPECT_NE(message.find(name), std::string::npos) << name;
}

// Axis labels are values of the grid: every k-th from the first, as many as fit, the last
// one too when a step up to twice the smallest reaches it.
TEST(AtlasTable, LabelIndicesAreEveryKthValueAndFit) {
  EXPECT_EQ(atlasLabelIndices(1, 5), (std::vector<int>{0}));
  EXPECT_EQ(atlasLabelIndices(4, 5), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(atlasLabelIndices(6, 5), (std::vector<int>{0, 2, 4})); // 10..60: 10, 30, 50
  EXPECT_EQ(atlasLabelIndices(7, 5), (std::vector<int>{0, 2, 4, 6}));
  EXPECT_EQ(atlasLabelIndices(31, 7), (std::vector<int>{0, 5, 10, 15, 20, 25, 30}));
  EXPECT_EQ(atlasLabelIndices(8, 4), (std::vector<int>{0, 3, 6}));
  EXPECT_EQ(atlasLabelIndices(5, 1), (std::vector<int>{0}));
  for (int count = 1; count <= 60; ++count)
    for (int most = 1; most <= 12; ++most) {
      const std::vector<int> indices = atlasLabelIndices(count, most);
      ASSERT_FALSE(indices.empty());
      EXPECT_LE(static_cast<int>(indices.size()), std::max(1, most)) << count << " " << most;
      EXPECT_EQ(indices.front(), 0);
      EXPECT_LT(indices.back(), count);
      for (std::size_t i = 1; i < indices.size(); ++i)
        EXPECT_EQ(indices[i] - indices[i - 1], indices[1] - indices[0]) << "evenly spaced";
      if (count <= most) {
        EXPECT_EQ(static_cast<int>(indices.size()), count);
      }
    }
}

TEST(AtlasTable, SlicesPickTheNearestValueOfAKeyBeyondTheFirstTwo) {
  const std::string twoKeys =
      usageError([&] { parseAtlasSlice(smallTable().grid, "step_length=0.5"); });
  EXPECT_EQ(twoKeys.rfind("slice 'step_length=0.5': this atlas sweeps 2 keys", 0), 0u) << twoKeys;
  const std::vector<std::string> texts = {"theta_max_deg=10:30:3", "step_length=0.5:0.6:2",
                                          "lean.c1=-40:0:5"};
  const AtlasGrid grid(GaitParameters{}, parseSweeps(texts));
  EXPECT_EQ(parseAtlasSlice(grid, "lean.c1=-40").index, 0);
  EXPECT_EQ(parseAtlasSlice(grid, "lean.c1=-19").index, 2);
  EXPECT_EQ(parseAtlasSlice(grid, "lean.c1=4.9").index, 4);
  EXPECT_EQ(parseAtlasSlice(grid, "lean.c1=4.9").axis, 2);
  for (const char* bad :
       {"lean.c1=5.1", "lean.c1=-45.5", "lean.c1=x", "step_length=0.5", "lean.c1"}) {
    const std::string message = usageError([&] { parseAtlasSlice(grid, bad); });
    EXPECT_EQ(message.rfind(std::string("slice '") + bad + "'", 0), 0u) << message;
    EXPECT_NE(message.find("lean.c1=VALUE"), std::string::npos) << message;
  }
}

TEST(AtlasTable, EveryKeyBeyondTheFirstTwoTakesItsOwnSlice) {
  const std::vector<std::string> texts = {"theta_max_deg=10:30:3", "step_length=0.5:0.6:2",
                                          "lean.c1=-40:0:5", "lean.c2=-600:-500:3",
                                          "singular_threshold=0.1:0.3:3"};
  const AtlasGrid grid(GaitParameters{}, parseSweeps(texts));
  const std::vector<std::string> slices = {"singular_threshold=0.3", "lean.c2=-550"};
  EXPECT_EQ(applyAtlasSlices(grid, slices, {4, 0, 0, 0}), (AtlasSlice{4, 1, 2, 0}));
  // Keys not named keep the start's index; the default start holds the configuration.
  GaitParameters p;
  p.lean.c1DegPerS = -10.0;
  p.lean.c2DegPerS2 = -500.0;
  p.singularThreshold = 0.1;
  EXPECT_EQ(atlasSliceOf(grid, p), (AtlasSlice{3, 2, 0, 0}));
  const std::vector<std::string> twice = {"lean.c2=-550", "lean.c2=-600"};
  const std::string again = usageError([&] { applyAtlasSlices(grid, twice, {}); });
  EXPECT_EQ(again.rfind("slice 'lean.c2=-600': key \"lean.c2\" is already given by an earlier "
                        "slice",
                        0),
            0u)
      << again;
  const std::string first = usageError([&] { parseAtlasSlice(grid, "theta_max_deg=10"); });
  EXPECT_NE(first.find("a swept key beyond the first two"), std::string::npos) << first;
  EXPECT_NE(first.find("lean.c1=VALUE"), std::string::npos) << first;
  EXPECT_NE(first.find("singular_threshold=VALUE"), std::string::npos) << first;
  // A 3-key atlas keeps the wording of a 3-D atlas: its one key beyond the first two.
  const std::vector<std::string> threeTexts = {texts[0], texts[1], texts[2]};
  const AtlasGrid three(GaitParameters{}, parseSweeps(threeTexts));
  const std::string third = usageError([&] { parseAtlasSlice(three, "theta_max_deg=10"); });
  EXPECT_NE(third.find(": expected KEY=VALUE for the third swept key; allowed: lean.c1=VALUE"),
            std::string::npos)
      << third;
}

TEST(AtlasTable, AViewMarksTheCallersConfigurationElseTheAtlasBase) {
  GaitParameters base;
  base.stepLength = 0.55;
  const std::vector<std::string> texts = {"theta_max_deg=10:30:3"};
  const AtlasTable table{AtlasGrid(base, parseSweeps(texts)), {}, {}, {}};
  EXPECT_EQ(markedParameters(table, std::nullopt).stepLength, 0.55);
  GaitParameters given;
  given.stepLength = 0.7;
  EXPECT_EQ(markedParameters(table, given).stepLength, 0.7);
}

TEST(AtlasTable, ParametersLieAtFractionalGridPositions) {
  const AtlasGrid grid = smallTable().grid;
  GaitParameters p;
  p.thetaMaxDeg = 25.0;
  p.stepLength = 0.6;
  EXPECT_EQ(gridPositionOf(grid, p), (std::array<double, kMaxSweepAxes>{1.5, 1.0, 0.0}));
  p.thetaMaxDeg = 5.0;
  EXPECT_LT(gridPositionOf(grid, p)[0], 0.0);
}
