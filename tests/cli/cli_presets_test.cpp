// The shipped presets (data/presets/*.json): all valid, and each shows what docs/configuration.md
// says it shows. Expected numbers are derived from the preset's own parameters: the feet land
// exactly step_length apart (stride = 2 s) and a step takes three states of N frames
// (cadence = 60 / (3 N dt) steps per minute).
#include <set>

#include <nlohmann/json.hpp>

#include "cli_support.h"

namespace gaitscope::testing {
namespace {

using nlohmann::json;

std::filesystem::path preset(const std::string& name) {
  return sourcePath("data/presets/" + name + ".json");
}

TEST_F(CliTest, EveryPresetIsAValidConfiguration) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(sourcePath("data/presets"))) {
    ASSERT_EQ(entry.path().extension(), ".json") << entry.path();
    names.insert(entry.path().stem().string());
    const CommandResult result = run({"check", entry.path().string(), "--json"});
    EXPECT_TRUE(result.exitCode == 0 || result.exitCode == 1)
        << entry.path() << " exit " << result.exitCode << ": " << result.err;
    EXPECT_TRUE(json::accept(result.out)) << entry.path() << ": " << result.out;
  }
  for (const char* required : {"brisk", "stroll", "paper-reproduction", "paper-cannot-walk"})
    EXPECT_EQ(names.count(required), 1u) << required;
}

TEST_F(CliTest, BriskAndStrollAreLongerFasterAndShorterSlowerThanTheDefault) {
  const auto measure = [&](const std::vector<std::string>& args) {
    const CommandResult result = run(args);
    EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
    return json::parse(result.out);
  };
  const json standard = measure({"check", "--json"});
  const json brisk = measure({"check", preset("brisk").string(), "--json"});
  const json stroll = measure({"check", preset("stroll").string(), "--json"});

  for (const auto& [name, report] : {std::pair{"brisk", brisk}, {"stroll", stroll}}) {
    const json parameters = json::parse(readText(preset(name)));
    const double step = parameters.at("step_length").get<double>();
    const int n = parameters.value("steps_per_state", 18);
    const double dt = parameters.value("dt", 0.01);
    EXPECT_NEAR(report.at("stride_length_m").get<double>(), 2.0 * step, 1e-9) << name;
    EXPECT_NEAR(report.at("cadence_steps_per_min").get<double>(), 60.0 / (3 * n * dt), 1e-9)
        << name;
  }
  EXPECT_GT(brisk.at("stride_length_m").get<double>(),
            standard.at("stride_length_m").get<double>());
  EXPECT_GT(brisk.at("cadence_steps_per_min").get<double>(),
            standard.at("cadence_steps_per_min").get<double>());
  EXPECT_LT(stroll.at("stride_length_m").get<double>(),
            standard.at("stride_length_m").get<double>());
  EXPECT_LT(stroll.at("cadence_steps_per_min").get<double>(),
            standard.at("cadence_steps_per_min").get<double>());
}

TEST_F(CliTest, PaperReproductionShowsTheLandingShiftThatCorrectedRemoves) {
  const CommandResult paper = run({"check", preset("paper-reproduction").string(), "--json"});
  EXPECT_EQ(paper.exitCode, 1) << paper.out << paper.err;
  const json report = json::parse(paper.out);
  EXPECT_EQ(report.at("solver"), "paper");
  EXPECT_TRUE(report.at("completed").get<bool>());
  EXPECT_FALSE(report.at("passed").get<bool>());
  // The shift is visible, far above the 1e-6 m limit: at least a millimetre on one foot.
  const double slip = std::max(report.at("legs").at("right").at("max_stance_slip_m").get<double>(),
                               report.at("legs").at("left").at("max_stance_slip_m").get<double>());
  EXPECT_GT(slip, 1e-3);

  const CommandResult corrected =
      run({"check", preset("paper-reproduction").string(), "--set", "solver=corrected"});
  EXPECT_EQ(corrected.exitCode, 0) << corrected.out << corrected.err;
}

TEST_F(CliTest, PaperCannotWalkIsWalkedByTheCorrectedSolverOnly) {
  const std::string config = preset("paper-cannot-walk").string();
  const CommandResult corrected = run({"check", config, "--set", "solver=corrected"});
  EXPECT_EQ(corrected.exitCode, 0) << corrected.out << corrected.err;

  const CommandResult paper = run({"check", config, "--json"});
  EXPECT_EQ(paper.exitCode, 1) << paper.out << paper.err;
  const json report = json::parse(paper.out);
  EXPECT_FALSE(report.at("completed").get<bool>());
  EXPECT_FALSE(report.at("passed").get<bool>());
  EXPECT_TRUE(report.at("error").is_string());

  // simulate stops with a clear error (exit 3) and leaves no CSV.
  const CommandResult simulate = run({"simulate", config, "--csv", "walk.csv"});
  EXPECT_EQ(simulate.exitCode, 3) << simulate.err;
  EXPECT_NE(simulate.err.find("the walk stopped"), std::string::npos) << simulate.err;
  EXPECT_NE(simulate.err.find("frame"), std::string::npos) << simulate.err;
  EXPECT_EQ(listFiles(), std::vector<std::string>{});
  const std::string previous = "an earlier run\n";
  writeText(file("walk.csv"), previous);
  EXPECT_EQ(run({"simulate", config, "--csv", "walk.csv"}).exitCode, 3);
  EXPECT_EQ(readText(file("walk.csv")), previous);
  EXPECT_EQ(listFiles(), std::vector<std::string>{"walk.csv"});
  // Standard output is streamed: the rows before the failure are out, and the message says so.
  const CommandResult toStdout = run({"simulate", config, "--csv", "-"});
  EXPECT_EQ(toStdout.exitCode, 3) << toStdout.err;
  EXPECT_NE(toStdout.err.find("the CSV written so far is incomplete"), std::string::npos)
      << toStdout.err;
}

} // namespace
} // namespace gaitscope::testing
