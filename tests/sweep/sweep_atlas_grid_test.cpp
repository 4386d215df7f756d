// The atlas grid in core: --sweep texts and their errors, exact values, cell numbering, a
// cell's parameters, configurations as key=value lines.
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope/sweep/atlas.h"
#include "sweep_atlas_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::sweep;

using namespace gaitscope;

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
    EXPECT_NE(message.find(std::string("sweep '") + text + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("integers"), std::string::npos) << message;
  }
}

TEST(AtlasSweep, BadTextsNameTheSweepAndSayWhatIsAllowed) {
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
    EXPECT_EQ(message.rfind(std::string("sweep '") + c.text + "': ", 0), 0u) << message;
    EXPECT_EQ(message.find("--"), std::string::npos) << "a flag in the library: " << message;
    EXPECT_NE(message.find(c.says), std::string::npos) << c.text << ": " << message;
  }
}

TEST(AtlasSweep, OneToSixDistinctKeysWithinTheCellLimit) {
  const std::vector<std::string> none;
  EXPECT_EQ(usageError([&] { parseSweeps(none); }).rfind("sweep: give 1 to 6 swept keys", 0), 0u);
  const std::vector<std::string> four = {"theta_max_deg=10:40:2", "step_length=0.5:0.6:2",
                                         "lean.c1=-40:0:2", "lean.c2=-600:-500:2"};
  std::vector<std::string> seven = four;
  seven.insert(seven.end(),
               {"dt=0.01:0.02:2", "upper_leg_length=0.4:0.5:2", "lower_leg_length=0.4:0.5:2"});
  const std::string tooMany = usageError([&] { parseSweeps(seven); });
  EXPECT_NE(tooMany.find("sweep 'lower_leg_length=0.4:0.5:2': 7 sweep options given"),
            std::string::npos)
      << tooMany;
  EXPECT_NE(tooMany.find("1 to 6"), std::string::npos) << tooMany;
  seven.pop_back();
  EXPECT_EQ(parseSweeps(seven).size(), 6u);
  const std::vector<std::string> twice = {"theta_max_deg=10:40:2", "theta_max_deg=20:30:3"};
  const std::string duplicate = usageError([&] { parseSweeps(twice); });
  EXPECT_NE(duplicate.find("sweep 'theta_max_deg=20:30:3'"), std::string::npos) << duplicate;
  EXPECT_NE(duplicate.find("already swept"), std::string::npos) << duplicate;
  // 10^6 · 10^6 · 10^6 · 10 > 2^63 − 1: past a 64-bit cell index; 9 instead of 10 fits.
  std::vector<std::string> huge = {"theta_max_deg=10:40:1000000", "step_length=0.5:0.6:1000000",
                                   "lean.c1=-40:0:1000000", "lean.c2=-600:-500:10"};
  const std::string past = usageError([&] { parseSweeps(huge); });
  EXPECT_NE(past.find("sweep 'lean.c2=-600:-500:10'"), std::string::npos) << past;
  EXPECT_NE(past.find("64-bit"), std::string::npos) << past;
  huge.back() = "lean.c2=-600:-500:9";
  EXPECT_EQ(AtlasGrid(GaitParameters{}, parseSweeps(huge)).cellCount(),
            std::int64_t(9'000'000'000'000'000'000));
  const std::vector<std::string> three = {four[0], four[1], four[2]};
  EXPECT_EQ(parseSweeps(three).size(), 3u);
}

// A front end names the input its own way, everywhere the sentence names it: what() is
// message("sweep"), the command line's text message("--sweep").
TEST(AtlasSweep, AFrontEndNamesTheInputEverywhereTheMessageDoes) {
  const auto error = [](auto&& f) -> AtlasUsageError {
    try {
      f();
    } catch (const AtlasUsageError& e) {
      return e;
    }
    ADD_FAILURE() << "no AtlasUsageError";
    return AtlasUsageError(AtlasUsageError::Input::Grid, "");
  };
  const AtlasUsageError form = error([] { parseSweep("step_length=0.4:0.8"); });
  EXPECT_EQ(form.message("--sweep"), "--sweep 'step_length=0.4:0.8': expected "
                                     "KEY=MIN:MAX:COUNT, e.g. --sweep theta_max_deg=10:40:31");
  EXPECT_EQ(std::string(form.what()), form.message("sweep"));
  const std::vector<std::string> twice = {"cycles=1:3:3", "cycles=1:2:2"};
  EXPECT_EQ(error([&] { parseSweeps(twice); }).message("--sweep"),
            "--sweep 'cycles=1:2:2': key \"cycles\" is already swept by an earlier --sweep; "
            "allowed: each key once");
  const std::vector<std::string> seven = {"a=1:2:2", "b=1:2:2", "c=1:2:2", "d=1:2:2",
                                          "e=1:2:2", "f=1:2:2", "g=1:2:2"};
  EXPECT_EQ(error([&] { parseSweeps(seven); }).message("-s"),
            "-s 'g=1:2:2': 7 -s options given; allowed: 1 to 6 swept keys");
  // A grid error names no input.
  const AtlasUsageError grid = error([] { AtlasGrid(GaitParameters{}, {}); });
  EXPECT_EQ(grid.message("--sweep"), std::string(grid.what()));
  EXPECT_EQ(grid.message("--sweep").find("--"), std::string::npos);
}

TEST(AtlasGrid, NumbersCellsWithTheFirstKeyFastest) {
  const std::vector<std::string> texts = {"theta_max_deg=10:40:4", "step_length=0.5:0.6:3",
                                          "lean.c1=-40:0:2"};
  GaitParameters base;
  base.lean.c2DegPerS2 = -600.0;
  const AtlasGrid grid(base, parseSweeps(texts));
  EXPECT_EQ(grid.cellCount(), 24);
  EXPECT_EQ(grid.dimensions(), (AtlasIndices{4, 3, 2, 1, 1, 1}));
  std::set<std::int64_t> seen;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) {
        const std::int64_t cell = grid.cellAt({i, j, k});
        EXPECT_EQ(cell, i + 4 * (j + 3 * k));
        EXPECT_EQ(grid.indicesOf(cell), (AtlasIndices{i, j, k, 0, 0, 0}));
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
