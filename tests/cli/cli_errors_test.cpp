// Every class of configuration error: exit code 2, one message naming the key (JSON path),
// the value and what is allowed, and the output file neither created nor touched.
#include <nlohmann/json.hpp>

#include "cli_support.h"

namespace gaitscope::testing {
namespace {

struct ConfigErrorCase {
  const char* name;
  const char* configText;          ///< written to config.json and passed when not null
  std::vector<std::string> sets;   ///< --set arguments
  std::vector<std::string> expect; ///< substrings of the message
};

void PrintTo(const ConfigErrorCase& c, std::ostream* out) {
  *out << c.name;
}

class CliConfigError : public CliTest, public ::testing::WithParamInterface<ConfigErrorCase> {
protected:
  /// Runs `simulate` with the case's configuration, writing to out.csv.
  CommandResult runCase() {
    const ConfigErrorCase& c = GetParam();
    std::vector<std::string> args = {"simulate"};
    if (c.configText) {
      writeText(file("config.json"), c.configText);
      args.push_back("config.json");
    }
    for (const std::string& set : c.sets) {
      args.push_back("--set");
      args.push_back(set);
    }
    args.push_back("--csv");
    args.push_back("out.csv");
    return run(args);
  }

  void expectMessage(const CommandResult& result) {
    EXPECT_EQ(result.exitCode, 2) << result.err;
    EXPECT_EQ(result.out, "");
    EXPECT_EQ(result.err.rfind("gaitscope: ", 0), 0u) << result.err;
    EXPECT_EQ(result.err.find("json.exception"), std::string::npos) << result.err;
    for (const std::string& part : GetParam().expect)
      EXPECT_NE(result.err.find(part), std::string::npos)
          << "missing '" << part << "' in: " << result.err;
  }
};

TEST_P(CliConfigError, ExitsTwoNamingKeyAndValueAndLeavesTheOutputAlone) {
  // No output file before: none after, and no temporary file left behind either.
  expectMessage(runCase());
  EXPECT_FALSE(std::filesystem::exists(file("out.csv")));
  std::vector<std::string> expectedFiles;
  if (GetParam().configText)
    expectedFiles.push_back("config.json");
  EXPECT_EQ(listFiles(), expectedFiles);

  // An existing output file stays byte-identical.
  const std::string previous = "frame,earlier run\n0,1\n";
  writeText(file("out.csv"), previous);
  expectMessage(runCase());
  EXPECT_EQ(readText(file("out.csv")), previous);
}

INSTANTIATE_TEST_SUITE_P(
    Keys, CliConfigError,
    ::testing::Values(
        ConfigErrorCase{"UnknownNestedKey",
                        R"({"lean": {"c3": -500}})",
                        {},
                        {"config.json", "unknown key \"lean.c3\"", "-500", "c0_deg, c1, c2"}},
        ConfigErrorCase{"UnknownKeyWithSuggestion",
                        R"({"stp_length": 0.6})",
                        {},
                        {"\"stp_length\"", "0.6", "did you mean \"step_length\""}},
        ConfigErrorCase{"StringForNumber",
                        R"({"step_length": "long"})",
                        {},
                        {"\"step_length\"", "\"long\"", "a number (metres)"}},
        ConfigErrorCase{"FractionForInteger",
                        R"({"steps_per_state": 18.5})",
                        {},
                        {"\"steps_per_state\"", "18.5", "an integer"}},
        ConfigErrorCase{"WordNotAllowed",
                        R"({"direction": "up"})",
                        {},
                        {"\"direction\"", "\"up\"", "\"right\" or \"left\""}},
        ConfigErrorCase{"GroupNotAnObject",
                        R"({"body": 3})",
                        {},
                        {"\"body\"", "3", "an object with the keys hip_width"}},
        ConfigErrorCase{
            "TopLevelNotAnObject", "[0.46, 0.45]", {}, {"config.json", "[0.46,0.45]", "object"}},
        ConfigErrorCase{"OutOfRange", R"({"dt": -0.01})", {}, {"dt", "-0.01", "allowed"}},
        ConfigErrorCase{
            "UnreachableStep", R"({"step_length": 2.5})", {}, {"step_length", "2.5", "allowed"}},
        ConfigErrorCase{"MalformedJson",
                        "{\n  \"dt\": 0.01,\n}\n",
                        {},
                        {"config.json", "malformed JSON", "line 3, column 1"}},
        ConfigErrorCase{"EmptyFile", "", {}, {"config.json", "empty"}},
        ConfigErrorCase{"SetWithoutEquals",
                        nullptr,
                        {"step_length"},
                        {"--set", "\"step_length\"", "key=value"}},
        ConfigErrorCase{
            "SetUnknownKey", nullptr, {"lean.c9=1"}, {"unknown key \"lean.c9\"", "c0_deg, c1, c2"}},
        ConfigErrorCase{
            "SetWrongType", nullptr, {"cycles=many"}, {"\"cycles\"", "\"many\"", "an integer"}},
        ConfigErrorCase{
            "SetIntoALeaf", nullptr, {"dt.value=1"}, {"\"dt\"", "no sub-key \"value\""}},
        ConfigErrorCase{"SetOutOfRangeAfterValidFile",
                        R"({"cycles": 2})",
                        {"steps_per_state=1"},
                        {"steps_per_state", "1", "2"}},
        ConfigErrorCase{"SetTooLargeForAnInteger",
                        nullptr,
                        {"turn_frames=99999999999"},
                        {"\"turn_frames\"", "99999999999", "too large", "integer 1 … 100000"}}),
    [](const ::testing::TestParamInfo<ConfigErrorCase>& info) { return info.param.name; });

TEST_F(CliTest, UnreadableConfigExitsTwoNamingThePathAndReason) {
  for (const std::string path : {"missing.json", "."}) {
    const CommandResult result = run({"simulate", path, "--csv", "out.csv"});
    EXPECT_EQ(result.exitCode, 2) << result.err;
    EXPECT_NE(result.err.find("\"" + path + "\""), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("cannot read"), std::string::npos) << result.err;
    EXPECT_FALSE(std::filesystem::exists(file("out.csv")));
  }
  EXPECT_NE(run({"check", "missing.json"}).err.find("No such file"), std::string::npos);
}

TEST_F(CliTest, CoreValidationListsEveryIssueOnItsOwnLine) {
  const CommandResult result =
      run({"check", "--set", "dt=0", "--set", "upper_leg_length=-1", "--set", "cycles=0"});
  EXPECT_EQ(result.exitCode, 2) << result.err;
  const std::vector<std::string> lines = splitLines(result.err);
  ASSERT_EQ(lines.size(), 4u) << result.err; // the summary line, then one per issue
  for (const std::string key : {"dt = 0", "upper_leg_length = -1", "cycles = 0"}) {
    EXPECT_EQ(
        std::count_if(lines.begin(), lines.end(),
                      [&](const std::string& line) { return line.find(key) != std::string::npos; }),
        1)
        << key << " in:\n"
        << result.err;
  }
}

TEST_F(CliTest, AnUnusableOutputNameExitsTwoAnOsRefusalThreeAndNothingIsCreated) {
  // The name as given cannot work (README, "Output conventions"): a usage error, exit 2.
  const CommandResult missingDirectory = run({"simulate", "--csv", "no/such/dir/out.csv"});
  EXPECT_EQ(missingDirectory.exitCode, 2) << missingDirectory.err;
  EXPECT_NE(missingDirectory.err.find("the folder 'no/such/dir' does not exist"), std::string::npos)
      << missingDirectory.err;

  writeText(file("plain"), "a file, not a directory\n");
  const CommandResult underAFile = run({"simulate", "--csv", "plain/out.csv"});
  EXPECT_EQ(underAFile.exitCode, 2) << underAFile.err;
  EXPECT_NE(underAFile.err.find("'plain' is not a folder"), std::string::npos) << underAFile.err;

  const CommandResult isADirectory = run({"simulate", "--csv", "."});
  EXPECT_EQ(isADirectory.exitCode, 2) << isADirectory.err;
  EXPECT_NE(isADirectory.err.find("is a folder"), std::string::npos) << isADirectory.err;

  // The OS refuses to create it (procfs takes no new entries, even from root): exit 3.
  const CommandResult refused = run({"simulate", "--csv", "/proc/gaitscope-test.csv"});
  EXPECT_EQ(refused.exitCode, 3) << refused.err;
  EXPECT_NE(refused.err.find("cannot create a file in '/proc'"), std::string::npos) << refused.err;
  EXPECT_EQ(listFiles(), std::vector<std::string>{"plain"});
}

TEST_F(CliTest, CheckStreamsWalksOfOverAMillionFrames) {
  // check streams its frames (no frame-count limit): 10000 cycles of 6 x 18 frames, frame 0 too.
  const CommandResult result = run({"check", "--set", "cycles=10000", "--json"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const nlohmann::json report = nlohmann::json::parse(result.out);
  EXPECT_EQ(report.at("frames").get<long long>(), 1 + 10000LL * 6 * 18);
  EXPECT_EQ(report.at("cycles").get<int>(), 10000);
  EXPECT_TRUE(report.at("passed").get<bool>());
  EXPECT_EQ(result.err, "");
}

} // namespace
} // namespace gaitscope::testing
