// The gaitscope executable: help/version, `simulate` output against the core library run
// in-process, data/default.json against the built-in defaults, and `check` (table, JSON,
// exit codes).
#include <cmath>

#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "gaitscope/analysis/check.h"
#include "gaitscope/analysis/metric_table.h"
#include "gaitscope/analysis/metrics.h"
#include "gaitscope/io/csv.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/params/version.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

namespace gaitscope::testing {
namespace {

using nlohmann::json;

/// Every number (not booleans, strings or null) of a JSON document, by its dotted path, in
/// document order: what a CSV column per number of `check --json` sees.
void flattenNumbers(const nlohmann::ordered_json& node, const std::string& prefix,
                    std::vector<std::pair<std::string, double>>& out) {
  if (node.is_object()) {
    for (const auto& [key, value] : node.items())
      flattenNumbers(value, prefix.empty() ? key : prefix + "." + key, out);
  } else if (node.is_number()) {
    out.emplace_back(prefix, node.get<double>());
  }
}

/// The CSV core produces for these parameters: header + one row per frame.
std::string csvFromCore(const GaitParameters& parameters) {
  const GaitModel model(parameters);
  std::string text = csvHeader() + "\n";
  for (const FrameData& frame : simulateWalk(model))
    text += csvRow(frame) + "\n";
  return text;
}

TEST_F(CliTest, HelpAndVersionExitZero) {
  const CommandResult help = run({"--help"});
  EXPECT_EQ(help.exitCode, 0) << help.err;
  EXPECT_NE(help.out.find("simulate"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("check"), std::string::npos) << help.out;

  const CommandResult version = run({"--version"});
  EXPECT_EQ(version.exitCode, 0) << version.err;
  EXPECT_EQ(version.out, std::string("gaitscope ") + kVersion + "\n");

  for (const char* command : {"simulate", "check"}) {
    const CommandResult commandHelp = run({command, "--help"});
    EXPECT_EQ(commandHelp.exitCode, 0) << command << ": " << commandHelp.err;
    EXPECT_NE(commandHelp.out.find("--set"), std::string::npos) << commandHelp.out;
  }
  EXPECT_NE(run({"simulate", "--help"}).out.find("--csv"), std::string::npos);
  EXPECT_NE(run({"check", "--help"}).out.find("--json"), std::string::npos);
}

TEST_F(CliTest, UnknownCommandFlagOrMissingCsvExitTwo) {
  const std::vector<std::vector<std::string>> misuses = {
      {},                                             // no command
      {"frobnicate"},                                 // unknown command
      {"simulate", "--csv", "a.csv", "--frobnicate"}, // unknown flag
      {"simulate"},                                   // --csv is required
      {"check", "--set"},                             // --set without its value
      {"check", "a.json", "b.json"},                  // two configuration files
  };
  for (const auto& args : misuses) {
    const CommandResult result = run(args);
    std::string shown;
    for (const auto& arg : args)
      shown += arg + " ";
    EXPECT_EQ(result.exitCode, 2) << shown << "\n" << result.err;
    EXPECT_NE(result.err.find("gaitscope: "), std::string::npos) << shown;
  }
  EXPECT_NE(run({"simulate"}).err.find("--csv"), std::string::npos);
  EXPECT_EQ(listFiles(), std::vector<std::string>{});
}

TEST_F(CliTest, SimulateWritesTheCoreCsvWithTheExpectedFrameCount) {
  const CommandResult result = run({"simulate", "--csv", "walk.csv"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::vector<std::string> lines = splitLines(readText(file("walk.csv")));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front(), csvHeader());
  const GaitModel model{GaitParameters{}};
  const int frames = expectedFrameCount(model);
  EXPECT_EQ(static_cast<int>(lines.size()) - 1, frames);
  EXPECT_EQ(readText(file("walk.csv")), csvFromCore(GaitParameters{}));
  // One line on stderr naming the frame count and the file; no temporary file left behind.
  EXPECT_EQ(splitLines(result.err).size(), 1u) << result.err;
  EXPECT_NE(result.err.find(std::to_string(frames) + " frames"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("walk.csv"), std::string::npos) << result.err;
  EXPECT_EQ(listFiles(), std::vector<std::string>{"walk.csv"});
}

TEST_F(CliTest, SimulateToStdoutIsTheSameCsvAndQuiet) {
  const CommandResult toStdout = run({"simulate", "--set", "cycles=1", "--csv", "-"});
  ASSERT_EQ(toStdout.exitCode, 0) << toStdout.err;
  EXPECT_EQ(toStdout.err, "");
  GaitParameters oneCycle;
  oneCycle.cycles = 1;
  EXPECT_EQ(toStdout.out, csvFromCore(oneCycle));
  EXPECT_EQ(listFiles(), std::vector<std::string>{});
}

TEST_F(CliTest, SimulateReplacesAnExistingFileOnSuccess) {
  writeText(file("walk.csv"), "old contents\n");
  ASSERT_EQ(run({"simulate", "--set", "cycles=1", "--csv", "walk.csv"}).exitCode, 0);
  GaitParameters oneCycle;
  oneCycle.cycles = 1;
  EXPECT_EQ(readText(file("walk.csv")), csvFromCore(oneCycle));
}

// Every key set to a non-default value, in a file and by --set, must land in its own field:
// the CLI's CSV equals the CSV of core run in-process with the same parameters.
TEST_F(CliTest, EveryKeyReachesItsParameter) {
  writeText(file("walk.json"), R"({
    "upper_leg_length": 0.48, "lower_leg_length": 0.47, "theta_max_deg": 28.0,
    "step_length": 0.6, "lean": {"c0_deg": 90, "c1": -35.0, "c2": -480.0},
    "dt": 0.012, "steps_per_state": 16, "singular_threshold": 0.12,
    "swing_dtheta_deg": 1.1, "swing_dzeta_deg": 2.7, "cycles": 3, "direction": "left",
    "reverse_at_cycle": 1, "turn_frames": 12, "solver": "corrected",
    "body": {"hip_width": 0.2, "torso_length": 0.5, "torso_width": 0.3, "torso_depth": 0.22,
             "shoulder_width": 0.4, "arm_length": 0.6, "neck_length": 0.09,
             "head_radius": 0.12, "arm_swing": 0.7}})");
  GaitParameters expected;
  expected.upperLegLength = 0.48;
  expected.lowerLegLength = 0.47;
  expected.thetaMaxDeg = 28.0;
  expected.stepLength = 0.6;
  expected.lean = {90.0, -35.0, -480.0};
  expected.timeStep = 0.012;
  expected.stepsPerState = 16;
  expected.singularThreshold = 0.12;
  expected.swingDthetaDeg = 1.1;
  expected.swingDzetaDeg = 2.7;
  expected.cycles = 3;
  expected.direction = WalkDirection::Left;
  expected.reverseAtCycle = 1;
  expected.turnFrames = 12;
  expected.body = {0.2, 0.5, 0.3, 0.22, 0.4, 0.6, 0.09, 0.12, 0.7};
  const CommandResult fromFile = run({"simulate", "walk.json", "--csv", "-"});
  ASSERT_EQ(fromFile.exitCode, 0) << fromFile.err;
  EXPECT_EQ(fromFile.out, csvFromCore(expected));

  // --set applies after the file, in order; JSON scalars, null and bare words.
  const CommandResult overridden =
      run({"simulate", "walk.json", "--set", "direction=right", "--set", "lean.c2=-500", "--set",
           "reverse_at_cycle=2", "--set", "reverse_at_cycle=null", "--set", "body.arm_swing=0.5",
           "--set", "steps_per_state=17", "--csv", "-"});
  ASSERT_EQ(overridden.exitCode, 0) << overridden.err;
  expected.direction = WalkDirection::Right;
  expected.lean.c2DegPerS2 = -500.0;
  expected.reverseAtCycle.reset();
  expected.body.armSwingGain = 0.5;
  expected.stepsPerState = 17;
  EXPECT_EQ(overridden.out, csvFromCore(expected));
}

TEST_F(CliTest, DefaultJsonIsExactlyTheBuiltInDefaults) {
  const CommandResult builtIn = run({"simulate", "--csv", "builtin.csv"});
  const CommandResult fromFile =
      run({"simulate", sourcePath("data/default.json").string(), "--csv", "default.csv"});
  ASSERT_EQ(builtIn.exitCode, 0) << builtIn.err;
  ASSERT_EQ(fromFile.exitCode, 0) << fromFile.err;
  EXPECT_EQ(readText(file("default.csv")), readText(file("builtin.csv")));

  // The values themselves, against the struct defaults.
  const json document = json::parse(readText(sourcePath("data/default.json")));
  const GaitParameters defaults;
  EXPECT_EQ(document.at("upper_leg_length").get<double>(), defaults.upperLegLength);
  EXPECT_EQ(document.at("lower_leg_length").get<double>(), defaults.lowerLegLength);
  EXPECT_EQ(document.at("theta_max_deg").get<double>(), defaults.thetaMaxDeg);
  EXPECT_EQ(document.at("step_length").get<double>(), defaults.stepLength);
  EXPECT_EQ(document.at("lean").at("c0_deg").get<double>(), defaults.lean.c0Deg);
  EXPECT_EQ(document.at("lean").at("c1").get<double>(), defaults.lean.c1DegPerS);
  EXPECT_EQ(document.at("lean").at("c2").get<double>(), defaults.lean.c2DegPerS2);
  EXPECT_EQ(document.at("dt").get<double>(), defaults.timeStep);
  EXPECT_EQ(document.at("steps_per_state").get<int>(), defaults.stepsPerState);
  EXPECT_EQ(document.at("singular_threshold").get<double>(), defaults.singularThreshold);
  EXPECT_EQ(document.at("swing_dtheta_deg").get<double>(), defaults.swingDthetaDeg);
  EXPECT_EQ(document.at("swing_dzeta_deg").get<double>(), defaults.swingDzetaDeg);
  EXPECT_EQ(document.at("cycles").get<int>(), defaults.cycles);
  EXPECT_EQ(document.at("direction"), "right");
  EXPECT_TRUE(document.at("reverse_at_cycle").is_null());
  EXPECT_EQ(document.at("turn_frames").get<int>(), defaults.turnFrames);
  EXPECT_EQ(document.at("solver"), "corrected");
  const json& body = document.at("body");
  EXPECT_EQ(body.at("hip_width").get<double>(), defaults.body.hipWidth);
  EXPECT_EQ(body.at("torso_length").get<double>(), defaults.body.torsoLength);
  EXPECT_EQ(body.at("torso_width").get<double>(), defaults.body.torsoWidth);
  EXPECT_EQ(body.at("torso_depth").get<double>(), defaults.body.torsoDepth);
  EXPECT_EQ(body.at("shoulder_width").get<double>(), defaults.body.shoulderWidth);
  EXPECT_EQ(body.at("arm_length").get<double>(), defaults.body.armLength);
  EXPECT_EQ(body.at("neck_length").get<double>(), defaults.body.neckLength);
  EXPECT_EQ(body.at("head_radius").get<double>(), defaults.body.headRadius);
  EXPECT_EQ(body.at("arm_swing").get<double>(), defaults.body.armSwingGain);
}

// default.json lists every key: its keys at each level equal the allowed keys the CLI names
// in its unknown-key message.
TEST_F(CliTest, DefaultJsonListsEveryAllowedKey) {
  const json document = json::parse(readText(sourcePath("data/default.json")));
  for (const std::string group : {"", "lean", "body"}) {
    const std::string probe = (group.empty() ? "" : group + ".") + "no_such_key=1";
    const CommandResult result = run({"check", "--set", probe});
    ASSERT_EQ(result.exitCode, 2) << result.err;
    const std::string marker =
        group.empty() ? "allowed top-level keys: " : "allowed keys in \"" + group + "\": ";
    const auto start = result.err.find(marker);
    ASSERT_NE(start, std::string::npos) << result.err;
    std::string list = result.err.substr(start + marker.size());
    list = list.substr(0, list.find_first_of(";\n"));
    std::string expected;
    for (const auto& [key, value] : (group.empty() ? document : document.at(group)).items())
      expected += (expected.empty() ? "" : ", ") + key;
    // nlohmann::json sorts keys; compare as sorted sets.
    auto sortedKeys = [](const std::string& text) {
      std::vector<std::string> keys;
      std::istringstream in(text);
      for (std::string key; std::getline(in, key, ',');)
        keys.push_back(key.substr(key.find_first_not_of(' ')));
      std::sort(keys.begin(), keys.end());
      return keys;
    };
    EXPECT_EQ(sortedKeys(list), sortedKeys(expected)) << "group '" << group << "'";
  }
}

TEST_F(CliTest, CheckPassesForTheDefaultWalk) {
  const CommandResult result = run({"check"});
  EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
  EXPECT_NE(result.out.find("Result: PASS"), std::string::npos) << result.out;
  EXPECT_EQ(result.out.find("FAIL"), std::string::npos) << result.out;
  for (const char* row :
       {"max stance slip", "max ground penetration", "max landing float", "max landing error",
        "in band", "out of band", "entries per cycle", "time per cycle", "max IK residual",
        "stride length", "cadence", "speed", "cycle duration", "frames", "cycles"})
    EXPECT_NE(result.out.find(row), std::string::npos) << row << "\n" << result.out;
}

TEST_F(CliTest, CheckJsonHasTheCoreMetrics) {
  const CommandResult result = run({"check", "--set", "cycles=2", "--json"});
  ASSERT_EQ(result.exitCode, 0) << result.out << result.err;
  const json report = json::parse(result.out);

  GaitParameters parameters;
  parameters.cycles = 2;
  const GaitModel model(parameters);
  const std::vector<FrameData> frames = simulateWalk(model);
  const GaitMetrics metrics = computeMetrics(model, frames);
  EXPECT_EQ(report.at("passed").get<bool>(), metrics.meetsLimits());
  EXPECT_TRUE(report.at("completed").get<bool>());
  EXPECT_EQ(report.at("frames").get<int>(), metrics.frames);
  EXPECT_EQ(report.at("cycles").get<int>(), metrics.cycles);
  EXPECT_EQ(report.at("cycle_duration_s").get<double>(), metrics.cycleDuration);
  EXPECT_EQ(report.at("stride_length_m").get<double>(), metrics.strideLength);
  EXPECT_EQ(report.at("cadence_steps_per_min").get<double>(), metrics.cadence);
  EXPECT_EQ(report.at("speed_m_per_s").get<double>(), metrics.speed);
  EXPECT_EQ(report.at("max_ik_residual_m").get<double>(), metrics.maxIkResidual);
  EXPECT_EQ(report.at("limits").at("max_stance_slip_m").get<double>(), kMaxStanceSlip);
  for (const auto& [name, side] : {std::pair{"right", Side::Right}, {"left", Side::Left}}) {
    const json& leg = report.at("legs").at(name);
    const LegMetrics& expected = metrics.legs[static_cast<int>(side)];
    EXPECT_EQ(leg.at("max_stance_slip_m").get<double>(), expected.maxStanceSlip) << name;
    EXPECT_EQ(leg.at("max_penetration_m").get<double>(), expected.maxPenetration) << name;
    EXPECT_EQ(leg.at("max_landing_float_m").get<double>(), expected.maxLandingFloat) << name;
    EXPECT_EQ(leg.at("max_landing_error_m").get<double>(), expected.maxLandingError) << name;
    EXPECT_EQ(leg.at("max_dzeta_per_frame_in_band_deg").get<double>(),
              expected.maxKneeStepInBandDeg);
    EXPECT_EQ(leg.at("max_dzeta_per_frame_out_of_band_deg").get<double>(),
              expected.maxKneeStepOutBandDeg);
    EXPECT_EQ(leg.at("singular_entries_per_cycle").get<double>(), expected.singularEntriesPerCycle);
    EXPECT_EQ(leg.at("singular_time_per_cycle_s").get<double>(), expected.singularTimePerCycle);
    EXPECT_EQ(leg.at("stances").get<int>(), expected.stances);
    EXPECT_EQ(leg.at("landings").get<int>(), expected.landings);
  }
}

// check --json prints every metric of core's table, by its dotted path, in table order, with
// the values of the in-process streaming run; and nothing else that is a number.
TEST_F(CliTest, CheckJsonNumbersAreTheMetricTableInOrder) {
  GaitParameters paperReversing;
  paperReversing.cycles = 3;
  paperReversing.reverseAtCycle = 1;
  paperReversing.direction = WalkDirection::Left;
  paperReversing.solver = SolverMode::Paper;
  const std::vector<std::pair<std::vector<std::string>, GaitParameters>> cases = {
      {{}, GaitParameters{}},
      {{"--set", "cycles=3", "--set", "reverse_at_cycle=1", "--set", "direction=left", "--set",
        "solver=paper"},
       paperReversing}};
  for (const auto& [sets, parameters] : cases) {
    std::vector<std::string> args = {"check", "--json"};
    args.insert(args.end(), sets.begin(), sets.end());
    const CommandResult result = run(args);
    ASSERT_TRUE(result.exitCode == 0 || result.exitCode == 1) << result.err;
    std::vector<std::pair<std::string, double>> printed;
    flattenNumbers(nlohmann::ordered_json::parse(result.out), "", printed);
    const NormativeReference reference = loadDefaultNormativeReference();
    CheckOptions options;
    options.reference = &reference;
    const CheckResult expected = checkWalk(GaitModel(parameters), options);
    // A number that is not available (NaN) is null in the JSON: not a number there.
    std::vector<NamedValue> table;
    for (const NamedValue& value : flattenMetrics(expected))
      if (std::isfinite(value.value))
        table.push_back(value);
    ASSERT_EQ(printed.size(), table.size());
    for (std::size_t i = 0; i < table.size(); ++i) {
      EXPECT_EQ(printed[i].first, table[i].path);
      EXPECT_EQ(printed[i].second, table[i].value) << table[i].path;
    }
    EXPECT_EQ(result.exitCode == 0, expected.passed());
  }
}

// The text table has a row for every labelled metric, with its unit.
TEST_F(CliTest, CheckTableHasARowPerLabelledMetric) {
  const CommandResult result = run({"check"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::vector<std::string> lines = splitLines(result.out);
  int rows = 0;
  for (const Metric& metric : checkMetrics()) {
    if (metric.label.empty() || metric.leg == Side::Left)
      continue;
    ++rows;
    std::string label = "  " + std::string(metric.label);
    if (metric.group == MetricGroup::Leg && !metric.unit.empty())
      label += " (" + std::string(metric.unit) + ")";
    const auto line = std::find_if(lines.begin(), lines.end(), [&](const std::string& text) {
      return text.rfind(label + " ", 0) == 0;
    });
    ASSERT_NE(line, lines.end()) << label << "\n" << result.out;
    if (metric.group == MetricGroup::Walk && !metric.unit.empty()) {
      const std::string unit =
          std::string(" ").append(metric.unit); // not " " + …: GCC 12 -Wrestrict
      EXPECT_EQ(line->substr(line->size() - unit.size()), unit) << *line;
    }
    if (metric.limit) {
      EXPECT_NE(line->find("PASS"), std::string::npos) << *line;
    }
  }
  EXPECT_EQ(rows, 31); // 7 for the walk, 10 per leg, 14 of the realism section
}

} // namespace
} // namespace gaitscope::testing
