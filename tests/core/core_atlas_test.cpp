// The atlas's plain core: --sweep texts, grid numbering, what one cell computes (against
// check's own functions and validation), the CSV row, and the questions the views ask.
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope/atlas.h"
#include "gaitscope/atlas_cell.h"
#include "gaitscope/atlas_table.h"
#include "gaitscope/check.h"
#include "gaitscope/metric_table.h"

using namespace gaitscope;

namespace {

/// The message of the AtlasUsageError `f` throws (fails the test when it does not throw).
template <typename F> std::string usageError(F&& f) {
  try {
    f();
  } catch (const AtlasUsageError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no AtlasUsageError";
  return {};
}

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

TEST(AtlasSweep, ParsesKeyRangeAndCount) {
  const SweepAxis axis = parseSweep("theta_max_deg=10:40:31");
  EXPECT_EQ(axis.key, "theta_max_deg");
  EXPECT_EQ(axis.minimum, 10.0);
  EXPECT_EQ(axis.maximum, 40.0);
  EXPECT_EQ(axis.count, 31);
  EXPECT_FALSE(axis.integer);
  EXPECT_EQ(axis.step(), 1.0);
  EXPECT_EQ(axis.value(0), 10.0);
  EXPECT_EQ(axis.value(17), 27.0);
  EXPECT_EQ(axis.value(30), 40.0);
  const SweepAxis negative = parseSweep("lean.c2=-800:-200:7");
  EXPECT_EQ(negative.value(1), -700.0);
  EXPECT_EQ(parseSweep("step_length=0.65:0.65:1").value(0), 0.65);
}

TEST(AtlasSweep, DecimalRangesGiveTheirDecimalValuesAndEndsAreExact) {
  const SweepAxis tenths = parseSweep("step_length=0:1:11");
  for (int i = 0; i < 10; ++i) // the doubles nearest to 0.0, 0.1, ..., 0.9
    EXPECT_EQ(tenths.value(i), std::strtod(("0." + std::to_string(i)).c_str(), nullptr)) << i;
  EXPECT_EQ(tenths.value(10), 1.0);
  EXPECT_EQ(parseSweep("step_length=0.3:0.9:5").value(1), 0.45);
  const SweepAxis quarters = parseSweep("step_length=0.5:0.8:4");
  EXPECT_EQ(quarters.value(1), 0.6);
  EXPECT_EQ(quarters.value(2), 0.7);
  const SweepAxis thirds = parseSweep("lean.c1=0:1:4"); // no decimal: correctly rounded
  EXPECT_EQ(thirds.value(1), 1.0 / 3.0);
  EXPECT_EQ(thirds.value(2), 2.0 / 3.0);
  const SweepAxis wide = parseSweep("lean.c1=-1e-300:1e300:3"); // magnitudes far apart
  EXPECT_EQ(wide.value(1), 0.5e300);
  const SweepAxis fine = parseSweep("lean.c1=-0.1:0.3:1000");
  EXPECT_EQ(fine.value(0), -0.1);
  EXPECT_EQ(fine.value(999), 0.3);
  for (int i = 1; i < 1000; ++i)
    EXPECT_LT(fine.value(i - 1), fine.value(i)) << i;
}

TEST(AtlasSweep, IntegerKeysNeedIntegerValues) {
  const SweepAxis steps = parseSweep("steps_per_state=10:20:6");
  EXPECT_TRUE(steps.integer);
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(steps.value(i), 10.0 + 2.0 * i);
  for (const char* text :
       {"steps_per_state=10.5:20:3", "steps_per_state=10:20:4", "cycles=1:2.5:2"}) {
    const std::string message = usageError([&] { parseSweep(text); });
    EXPECT_NE(message.find(std::string("--sweep '") + text + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("integers"), std::string::npos) << message;
  }
}

TEST(AtlasSweep, BadTextsNameTheFlagAndSayWhatIsAllowed) {
  const struct {
    const char* text;
    const char* says;
  } cases[] = {
      {"theta_max_deg", "KEY=MIN:MAX:COUNT"},
      {"=1:2:3", "KEY=MIN:MAX:COUNT"},
      {"theta_max_deg=10:40", "KEY=MIN:MAX:COUNT"},
      {"theta_max_deg=10:40:5:1", "KEY=MIN:MAX:COUNT"},
      {"theta_max=10:40:5", "unknown"},
      {"direction=0:1:2", "takes word values"},
      {"solver=0:1:2", "takes word values"},
      {"reverse_at_cycle=1:2:2", "not a range of numbers"},
      {"theta_max_deg=ten:40:5", "MIN 'ten' is not a finite number"},
      {"theta_max_deg=10:inf:5", "MAX 'inf' is not a finite number"},
      {"theta_max_deg=10:nan:5", "MAX 'nan'"},
      {"theta_max_deg=10:40:0", "COUNT '0' is not allowed"},
      {"theta_max_deg=10:40:-3", "COUNT '-3'"},
      {"theta_max_deg=10:40:2.5", "COUNT '2.5'"},
      {"theta_max_deg=10:40:", "COUNT ''"},
      {"theta_max_deg=40:10:5", "greater than MAX"},
      {"theta_max_deg=10:10:5", "MIN = MAX"},
      {"theta_max_deg=10:40:1", "COUNT 1"},
  };
  for (const auto& c : cases) {
    const std::string message = usageError([&] { parseSweep(c.text); });
    EXPECT_EQ(message.rfind(std::string("--sweep '") + c.text + "': ", 0), 0u) << message;
    EXPECT_NE(message.find(c.says), std::string::npos) << c.text << ": " << message;
  }
}

TEST(AtlasSweep, OneToThreeDistinctKeysWithinTheCellLimit) {
  const std::vector<std::string> none;
  EXPECT_NE(usageError([&] { parseSweeps(none); }).find("--sweep"), std::string::npos);
  const std::vector<std::string> four = {"theta_max_deg=10:40:2", "step_length=0.5:0.6:2",
                                         "lean.c1=-40:0:2", "lean.c2=-600:-500:2"};
  const std::string tooMany = usageError([&] { parseSweeps(four); });
  EXPECT_NE(tooMany.find("--sweep 'lean.c2=-600:-500:2'"), std::string::npos) << tooMany;
  EXPECT_NE(tooMany.find("1 to 3"), std::string::npos) << tooMany;
  const std::vector<std::string> twice = {"theta_max_deg=10:40:2", "theta_max_deg=20:30:3"};
  const std::string duplicate = usageError([&] { parseSweeps(twice); });
  EXPECT_NE(duplicate.find("--sweep 'theta_max_deg=20:30:3'"), std::string::npos) << duplicate;
  EXPECT_NE(duplicate.find("already swept"), std::string::npos) << duplicate;
  const std::vector<std::string> huge = {"theta_max_deg=10:40:1000", "step_length=0.5:0.6:1000",
                                         "lean.c1=-40:0:2"};
  EXPECT_NE(usageError([&] { parseSweeps(huge); }).find("more than"), std::string::npos);
  const std::vector<std::string> three = {four[0], four[1], four[2]};
  EXPECT_EQ(parseSweeps(three).size(), 3u);
}

TEST(AtlasGrid, NumbersCellsWithTheFirstKeyFastest) {
  const std::vector<std::string> texts = {"theta_max_deg=10:40:4", "step_length=0.5:0.6:3",
                                          "lean.c1=-40:0:2"};
  GaitParameters base;
  base.lean.c2DegPerS2 = -600.0;
  const AtlasGrid grid(base, parseSweeps(texts));
  EXPECT_EQ(grid.cellCount(), 24);
  EXPECT_EQ(grid.dimensions(), (std::array<int, 3>{4, 3, 2}));
  std::set<std::int64_t> seen;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) {
        const std::int64_t cell = grid.cellAt({i, j, k});
        EXPECT_EQ(cell, i + 4 * (j + 3 * k));
        EXPECT_EQ(grid.indicesOf(cell), (std::array<int, 3>{i, j, k}));
        seen.insert(cell);
      }
  EXPECT_EQ(seen.size(), 24u);
  const GaitParameters p = grid.parametersOf(grid.cellAt({2, 1, 1}));
  EXPECT_EQ(p.thetaMaxDeg, 30.0);
  EXPECT_EQ(p.stepLength, 0.55);
  EXPECT_EQ(p.lean.c1DegPerS, 0.0);
  EXPECT_EQ(p.lean.c2DegPerS2, -600.0); // from the base
  EXPECT_EQ(p.upperLegLength, GaitParameters{}.upperLegLength);
}

TEST(AtlasCell, AFeasibleCellHasCheckVerdictAndEveryMetricOfCheck) {
  GaitParameters parameters;
  parameters.thetaMaxDeg = 25.0;
  AtlasCellText text;
  const std::vector<double> values = evaluate(parameters, &text);
  const CheckResult check = checkWalk(GaitModel(parameters));
  EXPECT_EQ(values[kFeasibleColumn], 1.0);
  EXPECT_EQ(values[kCompletedColumn], check.completed() ? 1.0 : 0.0);
  EXPECT_EQ(values[kPassedColumn], check.passed() ? 1.0 : 0.0);
  EXPECT_TRUE(text.problemKey.empty());
  EXPECT_TRUE(text.problem.empty());
  const auto columns = atlasValueColumns();
  ASSERT_EQ(columns.size(), kFirstMetricColumn + checkMetrics().size());
  for (const Metric& metric : checkMetrics()) {
    std::size_t c = kFirstMetricColumn;
    while (c < columns.size() && columns[c].name != metric.path)
      ++c;
    ASSERT_LT(c, columns.size()) << metric.path;
    EXPECT_EQ(columns[c].unit, metric.unit) << metric.path;
    EXPECT_EQ(values[c], metric.value(check)) << metric.path; // bit for bit
  }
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
  const AtlasMetric speed = findAtlasMetric(table, "speed_m_per_s");
  EXPECT_EQ(speed.unit, "m/s");
  EXPECT_EQ(speed.value(table, 3), 4.0);
  const auto names = atlasMetricNames(table);
  EXPECT_EQ(names.back(), kDefaultAtlasMetric);
  const std::string message = usageError([&] { findAtlasMetric(table, "speed"); });
  EXPECT_EQ(message.rfind("--metric 'speed': ", 0), 0u) << message;
  for (const std::string& name : names)
    EXPECT_NE(message.find(name), std::string::npos) << name;
}

TEST(AtlasTable, SlicesPickTheNearestValueOfTheThirdKey) {
  EXPECT_NE(usageError([&] {
              parseAtlasSlice(smallTable().grid, "step_length=0.5");
            }).find("--slice 'step_length=0.5'"),
            std::string::npos);
  const std::vector<std::string> texts = {"theta_max_deg=10:30:3", "step_length=0.5:0.6:2",
                                          "lean.c1=-40:0:5"};
  const AtlasGrid grid(GaitParameters{}, parseSweeps(texts));
  EXPECT_EQ(parseAtlasSlice(grid, "lean.c1=-40"), 0);
  EXPECT_EQ(parseAtlasSlice(grid, "lean.c1=-19"), 2);
  EXPECT_EQ(parseAtlasSlice(grid, "lean.c1=4.9"), 4);
  for (const char* bad :
       {"lean.c1=5.1", "lean.c1=-45.5", "lean.c1=x", "step_length=0.5", "lean.c1"}) {
    const std::string message = usageError([&] { parseAtlasSlice(grid, bad); });
    EXPECT_EQ(message.rfind(std::string("--slice '") + bad + "'", 0), 0u) << message;
    EXPECT_NE(message.find("lean.c1=VALUE"), std::string::npos) << message;
  }
}

TEST(AtlasTable, ParametersLieAtFractionalGridPositions) {
  const AtlasGrid grid = smallTable().grid;
  GaitParameters p;
  p.thetaMaxDeg = 25.0;
  p.stepLength = 0.6;
  EXPECT_EQ(gridPositionOf(grid, p), (std::array<double, 3>{1.5, 1.0, 0.0}));
  p.thetaMaxDeg = 5.0;
  EXPECT_LT(gridPositionOf(grid, p)[0], 0.0);
}

TEST(AtlasConfiguration, LinesRebuildTheParametersExactly) {
  GaitParameters p;
  p.thetaMaxDeg = 27.123456789012345;
  p.lean.c2DegPerS2 = -612.5;
  p.stepsPerState = 21;
  p.solver = SolverMode::Paper;
  p.direction = WalkDirection::Left;
  p.reverseAtCycle = 2;
  p.cycles = 4;
  const auto lines = configurationLines(p);
  const GaitParameters back = parametersFromLines(lines);
  EXPECT_EQ(configurationLines(back), lines);
  EXPECT_EQ(back.thetaMaxDeg, p.thetaMaxDeg);
  EXPECT_EQ(back.solver, SolverMode::Paper);
  EXPECT_EQ(back.direction, WalkDirection::Left);
  EXPECT_EQ(back.reverseAtCycle, std::optional<int>(2));
  EXPECT_EQ(back.stepsPerState, 21);
  const std::vector<std::string> bad = {"theta_max_deg"};
  EXPECT_NE(usageError([&] { parametersFromLines(bad); }).find("theta_max_deg"), std::string::npos);
}
