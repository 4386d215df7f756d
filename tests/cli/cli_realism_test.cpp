// Realism at the command line: check's realism section and JSON object, --reference and
// --max-gps, the class choice at a class boundary, and `gaitscope fit` (improves the GPS,
// writes a complete configuration that passes check, deterministic, bad --keys rejected).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "gaitscope/analysis/check.h"
#include "gaitscope/analysis/normative.h"
#include "gaitscope/fit/fit_keys.h"
#include "gaitscope/io/data_paths.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

namespace gaitscope::testing {
namespace {

using Json = nlohmann::ordered_json;

const NormativeReference& reference() {
  static const NormativeReference data = loadDefaultNormativeReference();
  return data;
}

/// check with realism in-process, for the parameters the CLI is given.
CheckResult checkInProcess(const GaitParameters& parameters,
                           const std::string& referenceClass = {}) {
  CheckOptions options;
  options.reference = &reference();
  options.referenceClass = referenceClass;
  return checkWalk(GaitModel(parameters), options);
}

/// Every leaf key path of a configuration document ("lean.c2", ...).
void leafPaths(const Json& node, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& [key, value] : node.items()) {
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object())
      leafPaths(value, path, out);
    else
      out.insert(path);
  }
}

/// The value at a dotted key path.
const Json& valueAt(const Json& document, std::string path) {
  std::replace(path.begin(), path.end(), '.', '/');
  return document.at(Json::json_pointer("/" + path));
}

std::string exact(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

TEST_F(CliTest, CheckJsonHasTheRealismObjectOfTheIssue) {
  const CommandResult result = run({"check", "--json"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const Json realism = Json::parse(result.out).at("realism");
  for (const char* key :
       {"reference_class", "dimensionless_speed", "gvs_thigh_right_deg", "gvs_knee_right_deg",
        "gvs_thigh_left_deg", "gvs_knee_left_deg", "gps_sagittal_deg", "foot_off_percent_right",
        "foot_off_percent_left", "double_support_percent", "knee_peak_swing_deg",
        "knee_peak_swing_percent"})
    EXPECT_TRUE(realism.contains(key)) << key;
  const CheckResult expected = checkInProcess(GaitParameters{});
  EXPECT_EQ(realism.at("reference_class"), "free");
  EXPECT_EQ(realism.at("reference_class_chosen_by"), "speed");
  EXPECT_EQ(realism.at("gps_sagittal_deg").get<double>(), expected.realism->scores.gpsDeg);
  EXPECT_EQ(realism.at("gvs_knee_left_deg").get<double>(), expected.realism->scores.gvsKneeDeg[1]);
  EXPECT_NEAR(realism.at("gps_sagittal_deg").get<double>(), 10.11, 0.005);
  EXPECT_EQ(realism.at("foot_off_percent_right").get<double>(), 50.0);
  EXPECT_EQ(realism.at("double_support_percent").get<double>(), 0.0);
  EXPECT_FALSE(realism.contains("max_gps_deg")) << "a limit only when given";

  const CommandResult text = run({"check"});
  EXPECT_NE(text.out.find("Realism (sagittal scores against the \"free\" class"), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("reported, not judged"), std::string::npos);
  EXPECT_NE(text.out.find("  sagittal GPS                         10.11 deg"), std::string::npos)
      << text.out;
}

TEST_F(CliTest, CheckReferenceNamesTheClassAndAnUnknownOneListsThem) {
  const CommandResult slow = run({"check", "--json", "--reference", "slow"});
  ASSERT_EQ(slow.exitCode, 0) << slow.err;
  const Json realism = Json::parse(slow.out).at("realism");
  EXPECT_EQ(realism.at("reference_class"), "slow");
  EXPECT_EQ(realism.at("reference_class_chosen_by"), "name");
  EXPECT_EQ(realism.at("gps_sagittal_deg").get<double>(),
            checkInProcess(GaitParameters{}, "slow").realism->scores.gpsDeg);

  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"check", "--reference", "brisk"},
        std::vector<std::string>{"fit", "--reference", "brisk", "--out", "fitted.json"}}) {
    const std::string& command = args.front();
    const CommandResult bad = run(args);
    EXPECT_EQ(bad.exitCode, 2) << command;
    EXPECT_EQ(bad.out, "") << command;
    EXPECT_NE(bad.err.find("--reference 'brisk': unknown reference class 'brisk' (allowed: "
                           "very_slow, slow, free, fast, very_fast)"),
              std::string::npos)
        << bad.err;
    EXPECT_EQ(listFiles(), std::vector<std::string>{}) << command;
  }
}

// --reference's help lists the classes of the normative data, read when the help is printed:
// another data folder (GAITSCOPE_DATA_DIR) lists its classes; unreadable data, a description
// without the list (the help still works).
TEST_F(CliTest, ReferenceHelpListsTheClassesOfTheNormativeData) {
  std::string shipped;
  for (const std::string& name : reference().classNames())
    shipped += (shipped.empty() ? "" : ", ") + name;
  std::vector<std::string> commands = {"check", "fit"};
#if GAITSCOPE_WITH_VTK // the commands of a build with VTK
  commands.insert(commands.end(), {"atlas", "export", "render"});
#endif
  for (const std::string& command : commands) {
    const CommandResult help = run({command, "--help"});
    EXPECT_EQ(help.exitCode, 0) << command << ": " << help.err;
    EXPECT_NE(help.out.find("Normative speed class to compare with (" + shipped + "; default:"),
              std::string::npos)
        << command << ":\n"
        << help.out;
  }

  // Two classes of the shipped data under other names, in another data folder.
  const std::string csv = readText(sourcePath("data/normative") / kNormativeDataFileName);
  const std::vector<std::string> lines = splitLines(csv);
  ASSERT_GT(lines.size(), 2 * kNormativeSamples);
  std::string renamed = lines[0] + "\n";
  for (std::size_t row = 1; row <= 2 * kNormativeSamples; ++row) {
    const std::string& line = lines[row];
    renamed += (row <= kNormativeSamples ? "alpha" : "beta") + line.substr(line.find(',')) + "\n";
  }
  std::filesystem::create_directories(file("data/normative"));
  writeText(file("data/normative") / kNormativeDataFileName, renamed);
  const CommandResult other = runScript("GAITSCOPE_DATA_DIR=data \"$GAITSCOPE\" check --help");
  EXPECT_EQ(other.exitCode, 0) << other.err;
  EXPECT_NE(other.out.find("Normative speed class to compare with (alpha, beta; default:"),
            std::string::npos)
      << other.out;
  EXPECT_EQ(other.out.find("very_slow"), std::string::npos) << other.out;

  writeText(file("data/normative") / kNormativeDataFileName, "speed_class\nnot data\n");
  const CommandResult broken = runScript("GAITSCOPE_DATA_DIR=data \"$GAITSCOPE\" check --help");
  EXPECT_EQ(broken.exitCode, 0) << broken.err;
  EXPECT_NE(broken.out.find("Normative speed class to compare with (a class of the normative "
                            "data, data/normative/; default:"),
            std::string::npos)
      << broken.out;
}

// The class is the nearest by speed; at the boundary between two classes (the midpoint of
// their means) it changes. Two step lengths a hair apart on either side of the slow/free
// boundary, found in-process, give the two classes through the CLI.
TEST_F(CliTest, CheckChoosesTheClassAcrossASpeedBoundary) {
  const auto& classes = reference().classes;
  const double boundary =
      (classes[1].dimensionlessSpeedMean + classes[2].dimensionlessSpeedMean) / 2.0;
  ASSERT_EQ(classes[1].name, "slow");
  const auto speedAt = [](double step) {
    GaitParameters parameters;
    parameters.stepLength = step;
    return checkInProcess(parameters).realism->dimensionlessSpeed;
  };
  double below = 0.5, above = 0.65; // speed grows with the step
  ASSERT_LT(speedAt(below), boundary);
  ASSERT_GE(speedAt(above), boundary);
  for (int i = 0; i < 60 && std::nextafter(below, 1.0) < above; ++i) {
    const double middle = 0.5 * (below + above);
    (speedAt(middle) < boundary ? below : above) = middle;
  }
  EXPECT_LT(above - below, 1e-9);
  for (const auto& [step, name] : {std::pair{below, "slow"}, std::pair{above, "free"}}) {
    const CommandResult result = run({"check", "--json", "--set", "step_length=" + exact(step)});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const Json realism = Json::parse(result.out).at("realism");
    EXPECT_EQ(realism.at("reference_class"), name) << exact(step);
    EXPECT_EQ(
        nearestReferenceClass(reference(), realism.at("dimensionless_speed").get<double>()).name,
        name);
  }
}

TEST_F(CliTest, MaxGpsMakesTheGpsPartOfTheVerdict) {
  const CommandResult strict = run({"check", "--json", "--max-gps", "7"});
  EXPECT_EQ(strict.exitCode, 1) << strict.err;
  const Json json = Json::parse(strict.out);
  EXPECT_FALSE(json.at("passed").get<bool>());
  EXPECT_EQ(json.at("realism").at("max_gps_deg").get<double>(), 7.0);
  const CommandResult text = run({"check", "--max-gps", "7"});
  EXPECT_EQ(text.exitCode, 1);
  EXPECT_NE(text.out.find("(limit 7 deg: FAIL)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("Result: FAIL"), std::string::npos);
  EXPECT_EQ(run({"check", "--max-gps", "10.2"}).exitCode, 0);

  // The message names the value as given (CLI11 would have read 1e400 as inf).
  for (const char* bad : {"-1", "nan", "inf", "1e400", "", "7 deg"}) {
    const CommandResult result = run({"check", "--max-gps", bad});
    EXPECT_EQ(result.exitCode, 2) << bad;
    EXPECT_NE(result.err.find("--max-gps '" + std::string(bad) + "': allowed: a finite number"),
              std::string::npos)
        << result.err;
  }
}

// An empty --reference or --max-gps is a mistake, not "no value": without the check, the GPS
// limit would vanish and the class would silently fall back to the speed.
TEST_F(CliTest, AnEmptyReferenceOrGpsLimitIsRefusedByEveryCommand) {
  std::vector<std::vector<std::string>> cases = {
      {"check", "--reference", ""},
      {"check", "--max-gps", ""},
      {"fit", "--reference", "", "--out", "f.json"},
  };
#if GAITSCOPE_WITH_VTK // the commands of a build with VTK
  cases.push_back({"export", "--reference", "", "--out", "walk"});
  cases.push_back({"atlas", "--sweep", "theta_max_deg=10:20:3", "--reference", "", "--out", "a"});
  cases.push_back({"atlas", "--sweep", "theta_max_deg=10:20:3", "--max-gps", "", "--out", "a"});
#endif
  for (const auto& args : cases) {
    const CommandResult result = run(args);
    const bool reference = std::find(args.begin(), args.end(), "--reference") != args.end();
    EXPECT_EQ(result.exitCode, 2) << args[0] << " " << args[1];
    EXPECT_EQ(result.out, "");
    const std::string expected = reference ? "--reference '': the class name is empty; allowed: "
                                             "very_slow, slow, free, fast, very_fast"
                                           : "--max-gps '':";
    EXPECT_NE(result.err.find(expected), std::string::npos) << result.err;
    EXPECT_EQ(listFiles(), std::vector<std::string>{}) << args[0];
  }
}

TEST_F(CliTest, OneCycleHasNoScoresNullInJsonAndFailsAGpsLimit) {
  const CommandResult result = run({"check", "--json", "--set", "cycles=1"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const Json realism = Json::parse(result.out).at("realism");
  EXPECT_TRUE(realism.at("gps_sagittal_deg").is_null());
  EXPECT_TRUE(realism.at("gvs_thigh_right_deg").is_null());
  EXPECT_EQ(realism.at("strides_right").get<int>(), 0);
  EXPECT_EQ(run({"check", "--set", "cycles=1", "--max-gps", "90"}).exitCode, 1);
}

// The default fit: at least 30 % lower (≤ 7°), a complete configuration every command reads,
// that passes check with the GPS fit printed, only the searched keys changed.
TEST_F(CliTest, FitFromTheDefaultLowersTheGpsAndItsOutputPassesCheck) {
  const CommandResult fit = run({"fit", "--out", "fitted.json"});
  ASSERT_EQ(fit.exitCode, 0) << fit.err;
  EXPECT_EQ(listFiles(), std::vector<std::string>{"fitted.json"});
  const Json fitted = Json::parse(readText(file("fitted.json")));
  const Json defaults = Json::parse(readText(sourcePath("data/default.json")));
  std::set<std::string> fittedKeys, defaultKeys;
  leafPaths(fitted, "", fittedKeys);
  leafPaths(defaults, "", defaultKeys);
  EXPECT_EQ(fittedKeys, defaultKeys) << "a complete configuration";
  const std::set<std::string> searched = {"theta_max_deg", "step_length",      "lean.c1",
                                          "lean.c2",       "swing_dtheta_deg", "swing_dzeta_deg"};
  for (const std::string& path : defaultKeys) {
    if (!searched.count(path)) {
      EXPECT_EQ(valueAt(fitted, path), valueAt(defaults, path)) << path;
    }
  }

  const CommandResult check = run({"check", "fitted.json", "--json"});
  ASSERT_EQ(check.exitCode, 0) << check.err << check.out;
  const double before = checkInProcess(GaitParameters{}).realism->scores.gpsDeg;
  const double after = Json::parse(check.out).at("realism").at("gps_sagittal_deg").get<double>();
  EXPECT_LE(after, 0.7 * before) << "at least 30 % lower";
  EXPECT_LE(after, 7.0);
  char printed[64];
  std::snprintf(printed, sizeof printed, "Sagittal GPS %.3f -> %.3f deg", before, after);
  EXPECT_NE(fit.out.find(printed), std::string::npos) << fit.out;
  for (const std::string& key : searched)
    EXPECT_NE(fit.out.find("  " + key + " "), std::string::npos) << "a row for " << key;
  EXPECT_NE(fit.out.find("stopped: "), std::string::npos) << fit.out;
  // The other commands read it too.
  EXPECT_EQ(run({"simulate", "fitted.json", "--csv", "walk.csv"}).exitCode, 0);
}

TEST_F(CliTest, FitIsDeterministic) {
  const std::vector<std::string> args = {"--keys", "theta_max_deg,swing_dzeta_deg",
                                         "--max-evaluations", "300"};
  std::vector<std::string> first = {"fit", "--out", "a.json"}, second = {"fit", "--out", "b.json"};
  first.insert(first.end(), args.begin(), args.end());
  second.insert(second.end(), args.begin(), args.end());
  ASSERT_EQ(run(first).exitCode, 0);
  ASSERT_EQ(run(second).exitCode, 0);
  EXPECT_EQ(readText(file("a.json")), readText(file("b.json")));
  EXPECT_NE(readText(file("a.json")), "");
}

TEST_F(CliTest, FitWithANamedClassFitsAgainstIt) {
  const CommandResult fit = run({"fit", "--out", "free.json", "--reference", "free", "--keys",
                                 "theta_max_deg,swing_dzeta_deg", "--max-evaluations", "400"});
  ASSERT_EQ(fit.exitCode, 0) << fit.err;
  EXPECT_NE(fit.out.find("against \"free\": "), std::string::npos) << fit.out;
  const CommandResult check = run({"check", "free.json", "--json", "--reference", "free"});
  ASSERT_EQ(check.exitCode, 0);
  const double after = Json::parse(check.out).at("realism").at("gps_sagittal_deg").get<double>();
  EXPECT_LT(after, checkInProcess(GaitParameters{}, "free").realism->scores.gpsDeg);
}

// fit's help names the default keys of the fit library's own list.
TEST_F(CliTest, FitHelpNamesTheDefaultKeys) {
  const auto listed = [](const std::vector<std::string>& paths) {
    std::string keys;
    for (const std::string& key : paths)
      keys += (keys.empty() ? "" : ", ") + key;
    return keys;
  };
  const CommandResult help = run({"fit", "--help"});
  EXPECT_EQ(help.exitCode, 0) << help.err;
  // CLI11 wraps long help lines: compare with the whitespace folded.
  std::string folded;
  for (const char c : help.out)
    if (!(std::isspace(static_cast<unsigned char>(c)) && !folded.empty() && folded.back() == ' '))
      folded += std::isspace(static_cast<unsigned char>(c)) ? ' ' : c;
  EXPECT_NE(folded.find("(default for the seed: " + listed(fit::defaultFitKeyPaths()) +
                        "; for the extended model: " + listed(fit::defaultFitKeyPaths("extended")) +
                        ")"),
            std::string::npos)
      << help.out;
}

// Bad --keys exit 2 naming the entry, before any search, and write nothing.
TEST_F(CliTest, FitRejectsBadKeysNamingThem) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"thta_max_deg", "--keys: \"thta_max_deg\" is not a configuration key"},
      {"c2", "did you mean \"lean.c2\"?"},
      {"direction", "--keys: \"direction\" is not a real-valued key"},
      {"cycles", "--keys: \"cycles\" is not a real-valued key"},
      {"", "--keys \"\": entry 1 is empty"},
      {"theta_max_deg,,lean.c2", "entry 2 is empty"},
      {"lean.c0_deg", "--keys: \"lean.c0_deg\" is fixed"},
      {"lean.c2,lean.c2", "--keys: \"lean.c2\" is listed twice"},
  };
  for (const auto& [keys, message] : cases) {
    const CommandResult result = run({"fit", "--out", "fitted.json", "--keys", keys});
    EXPECT_EQ(result.exitCode, 2) << keys;
    EXPECT_NE(result.err.find(message), std::string::npos) << keys << ": " << result.err;
    EXPECT_EQ(result.out, "");
    EXPECT_EQ(listFiles(), std::vector<std::string>{}) << keys;
  }
}

TEST_F(CliTest, FitRejectsAStartItCannotScoreAndBadOutputs) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"fit", "--out", "f.json", "--set", "cycles=1"}, "set cycles to 2 or more"},
      {{"fit", sourcePath("data/presets/paper-reproduction.json").string(), "--out", "f.json"},
       "fit starts from a walk that passes check"},
      {{"fit"}, "--out FITTED.json is required"},
      {{"fit", "--out", "f.txt"},
       "expected a file name ending in .json (or - for standard output)"},
      {{"fit", "--out", "f/"}, "--out 'f/'"},
      {{"fit", "--out", "missing/f.json"}, "the folder 'missing' does not exist"},
  };
  for (const auto& [args, message] : cases) {
    const CommandResult result = run(args);
    EXPECT_EQ(result.exitCode, 2) << message;
    EXPECT_NE(result.err.find(message), std::string::npos) << result.err;
    EXPECT_EQ(listFiles(), std::vector<std::string>{}) << message;
  }
}

// One wording for every bad --max-evaluations, whether CLI11 or fit would have refused it.
TEST_F(CliTest, FitMaxEvaluationsHasOneMessageForEveryBadValue) {
  for (const char* bad : {"0", "-5", "99999999999", "1e3", "", "ten"}) {
    const CommandResult result = run({"fit", "--out", "f.json", "--max-evaluations", bad});
    EXPECT_EQ(result.exitCode, 2) << bad;
    EXPECT_EQ(result.err, "gaitscope: --max-evaluations '" + std::string(bad) +
                              "': allowed: an integer from 1 to 2147483647 (walks run by the "
                              "search)\nRun 'gaitscope fit --help' for usage.\n");
    EXPECT_EQ(listFiles(), std::vector<std::string>{}) << bad;
  }
}

// fit --out follows the output rules: '-' and /dev/stdout carry the configuration alone on
// standard output (the table goes to standard error), a device is written directly and a
// full one is a write failure (exit 3).
TEST_F(CliTest, FitOutFollowsTheOutputRules) {
  const std::vector<std::string> quick = {"--keys", "theta_max_deg", "--max-evaluations", "20"};
  const auto fit = [&](const std::string& out) {
    std::vector<std::string> args = {"fit", "--out", out};
    args.insert(args.end(), quick.begin(), quick.end());
    return run(args);
  };
  const CommandResult toFile = fit("fitted.json");
  ASSERT_EQ(toFile.exitCode, 0) << toFile.err;
  const std::string expected = readText(file("fitted.json"));
  std::filesystem::remove(file("fitted.json"));
  for (const char* out : {"-", "/dev/stdout"}) {
    const CommandResult result = fit(out);
    ASSERT_EQ(result.exitCode, 0) << out << ": " << result.err;
    EXPECT_EQ(result.out, expected) << out << ": the configuration alone";
    EXPECT_NE(result.err.find("Sagittal GPS "), std::string::npos) << "the table on stderr";
    EXPECT_EQ(listFiles(), std::vector<std::string>{}) << out;
  }
  const CommandResult null = fit("/dev/null");
  EXPECT_EQ(null.exitCode, 0) << null.err;
  EXPECT_NE(null.out.find("Sagittal GPS "), std::string::npos) << "the table on stdout";
  const CommandResult full = fit("/dev/full");
  EXPECT_EQ(full.exitCode, 3) << full.err;
  EXPECT_NE(full.err.find("--out '/dev/full': cannot write: No space left on device"),
            std::string::npos)
      << full.err;
}

} // namespace
} // namespace gaitscope::testing
