// Messages are gaitscope's own: duplicate JSON keys, number overflow, exact integers, the
// key a feasibility problem is blamed on, CLI11's errors reworded, the usage hint of the
// command at hand, and one convention for the streams (reports on stderr, results on
// stdout).
#include <algorithm>
#include <cstdlib>

#include "cli_support.h"

namespace gaitscope::testing {
namespace {

class CliMessages : public CliTest {
protected:
  /// Runs `args`; expects exit code 2, nothing on stdout, "gaitscope: " first and every part
  /// of `expect` in the message. Returns the message.
  std::string expectUsageError(const std::vector<std::string>& args,
                               const std::vector<std::string>& expect) {
    const CommandResult result = run(args);
    std::string shown;
    for (const std::string& arg : args)
      shown += arg + " ";
    EXPECT_EQ(result.exitCode, 2) << shown << "\n" << result.err;
    EXPECT_EQ(result.out, "") << shown;
    EXPECT_EQ(result.err.rfind("gaitscope: ", 0), 0u) << shown << "\n" << result.err;
    for (const std::string& part : expect)
      EXPECT_NE(result.err.find(part), std::string::npos)
          << shown << ": missing '" << part << "' in:\n"
          << result.err;
    return result.err;
  }
};

TEST_F(CliMessages, DuplicateKeysAreRejectedNamingTheKeyAndBothLines) {
  writeText(file("walk.json"), "{\n  \"step_length\": \"x\",\n  \"dt\": 0.01,\n"
                               "  \"step_length\": 0.7\n}\n");
  expectUsageError({"check", "walk.json"},
                   {"config file \"walk.json\"", "duplicate key \"step_length\"",
                    "at line 4, column 3", "first at line 2, column 3"});
  // In a group, by its full path; on one line, by column.
  writeText(file("lean.json"), R"({"lean": {"c1": -30, "c2": -500, "c1": -40}})");
  expectUsageError({"check", "lean.json"},
                   {"duplicate key \"lean.c1\"", "column 34", "first at column 11"});
  // The same key twice in different objects is fine; so is a --set after the file.
  writeText(file("ok.json"), R"({"lean": {"c1": -40}, "body": {"arm_swing": 0.8}})");
  EXPECT_EQ(run({"check", "ok.json", "--set", "lean.c1=-40"}).exitCode, 0);
  expectUsageError({"check", "--set", R"(lean={"c1": -30, "c1": -40})"},
                   {"--set", "duplicate key \"lean.c1\""});
}

TEST_F(CliMessages, ANumberTooLargeForADoubleNamesItsKeyNotTheParser) {
  writeText(file("walk.json"), "{\n  \"step_length\": 1e999\n}\n");
  const std::string message =
      expectUsageError({"check", "walk.json"}, {"key \"step_length\" = 1e999", "line 2, column 18",
                                                "too large", "allowed: 0 < value ≤ 6 metres"});
  EXPECT_EQ(message.find("json.exception"), std::string::npos) << message;
  expectUsageError({"check", "--set", "lean.c2=-1e400"}, {"key \"lean.c2\" = -1e400", "too large"});
  // An integer literal beyond 64 bits is too large for an integer key, not "not an integer".
  expectUsageError({"check", "--set", "cycles=100000000000000000000"},
                   {"\"cycles\" = 100000000000000000000 is too large", "integer 1 … 1000000"});
}

TEST_F(CliMessages, IntegersArePrintedExactlyAndTooSmallIsCalledSo) {
  expectUsageError({"check", "--set", "cycles=1000001"},
                   {"cycles = 1000001: out of range (allowed: integer 1 … 1000000)"});
  expectUsageError({"check", "--set", "cycles=-2147483649"},
                   {"\"cycles\" = -2147483649 is too small", "integer 1 … 1000000"});
  expectUsageError({"check", "--set", "turn_frames=2147483648"},
                   {"\"turn_frames\" = 2147483648 is too large", "integer 1 … 100000"});
  const std::string message =
      expectUsageError({"check", "--set", "steps_per_state=123456789"}, {"= 123456789:"});
  EXPECT_EQ(message.find("e+"), std::string::npos) << message;
}

TEST_F(CliMessages, AFeasibilityProblemNamesTheChangedKeyFirst) {
  const std::string lean = expectUsageError({"check", "--set", "lean.c1=-100000"},
                                            {"lean.c1 = -100000 (with lean.c2 = -520)"});
  EXPECT_LT(lean.find("lean.c1"), lean.find("lean.c2")) << lean;
  // Two frames per state: the lean has no time to carry the hip forward.
  expectUsageError({"check", "--set", "steps_per_state=2"},
                   {"steps_per_state = 2 (with step_length = 0.65)", "after 0.02 s"});
  // A feasible file, then a --set that makes the step unreachable: the --set key first,
  // although resetting step_length alone would also help.
  writeText(file("long.json"), R"({"step_length": 0.8, "lean": {"c2": -1000}})");
  ASSERT_EQ(run({"check", "long.json"}).exitCode, 0);
  expectUsageError({"check", "long.json", "--set", "lean.c2=-600"},
                   {"lean.c2 = -600 (with step_length = 0.8): the stepping foot cannot reach"});
}

TEST_F(CliMessages, CliErrorsAreWordedByGaitscopeWithTheCommandsHelp) {
  // Each misuse: the words gaitscope uses, and none of CLI11's own.
  struct Misuse {
    std::vector<std::string> args;
    std::vector<std::string> expect;
    std::string command = {}; ///< whose --help the hint names, when not args[0]
  };
  std::vector<Misuse> misuses = {
      {{"simulate", "--csv", "a.csv", "--csv", "b.csv"},
       {"simulate: --csv was given 2 times ('a.csv', 'b.csv'); give it once"}},
      {{"simulate"}, {"simulate needs --csv FILE"}},
      {{"simulate", "--csv"}, {"simulate: --csv needs a value: FILE"}},
      {{"simulate", "--cvs", "a.csv"}, {"unknown option '--cvs'", "did you mean '--csv'?"}},
      {{"check", "a.json", "b.json"}, {"unexpected argument 'b.json'", "one CONFIG"}},
      {{"check", "--json=maybe"}, {"--json is a flag and takes no value (given 'maybe')"}},
      {{"keys", "--json", "--markdown"}, {"--json and --markdown cannot be combined"}},
      {{"keys", "extra"}, {"keys takes no arguments"}},
      {{"--frobnicate"}, {"unknown option '--frobnicate'"}},
      {{"--set", "cycles=1", "check"},
       {"'--set' is an option of 'check' and goes after it: gaitscope check --set"},
       "check"},
      {{"--bogus", "check"}, {"'--bogus' before the command: unknown option"}, "check"},
  };
  // The commands of this build: one without VTK has no render, export, view, atlas or report.
#if GAITSCOPE_WITH_VTK
  misuses.push_back(
      {{"view", "--exit-after", "abc"}, {"--exit-after 'abc'", "seconds from 0 to 3600"}});
  misuses.push_back(
      {{},
       {"a command is required (allowed: simulate, check, render, export, view, atlas, keys, "
        "fit, report)"}});
#else
  misuses.push_back({{}, {"a command is required (allowed: simulate, check, keys, fit)"}});
#endif
  for (const Misuse& misuse : misuses) {
    const std::string message = expectUsageError(misuse.args, misuse.expect);
    for (const std::string cli11 :
         {"At Most", "Could not convert", "not expected", "A subcommand", "excludes", "TEXT"})
      EXPECT_EQ(message.find(cli11), std::string::npos) << message;
    // The hint names the command's own help.
    std::string command = misuse.command;
    if (command.empty() && !misuse.args.empty() && !misuse.args[0].starts_with("-"))
      command = misuse.args[0];
    if (message.find("Run '") != std::string::npos) {
      EXPECT_NE(message.find(!command.empty() ? "Run 'gaitscope " + command + " --help'"
                                              : "Run 'gaitscope --help'"),
                std::string::npos)
          << message;
    }
  }
}

// A bad flag value found by a command (not by CLI11) is worded the same way: one line naming
// the flag, the value and what is allowed, then the command's own help hint; a configuration
// error (CONFIG, --set) has no hint: the help would not tell what the key allows.
TEST_F(CliMessages, FlagErrorsOfEveryCommandEndWithItsUsageHint) {
  std::vector<std::vector<std::string>> flagErrors = {
      {"simulate", "--csv", ""},
      {"check", "--max-gps", "-1"},
      {"check", "--reference", ""},
      {"fit", "--out", "fitted.txt"},
      {"fit", "--out", "f.json", "--max-evaluations", "0"},
      {"fit", "--out", "f.json", "--keys", "cycles"},
      {"fit", "--out", "f.json", "--reference", "brisk"},
  };
#if GAITSCOPE_WITH_VTK
  for (std::vector<std::string> args : std::vector<std::vector<std::string>>{
           {"export", "--every", "0", "--out", "x"},
           {"export", "--reference", "", "--out", "x"},
           {"render", "--view", "nothing", "--out", "x.png"},
           {"render", "--size", "1x1", "--out", "x.png"},
           {"view", "--cycles", "0"},
           {"atlas", "--sweep", "theta_max_deg=1:2", "--out", "a"},
           {"atlas", "--sweep", "theta_max_deg=10:20:3", "--threads", "many", "--out", "a"},
           {"atlas", "--out", "a"},
           {"report", "--out", "page.txt"},
           {"report", "--out", "page.html", "--reference", "brisk"}})
    flagErrors.push_back(std::move(args));
#endif
  for (const auto& args : flagErrors) {
    const std::string message = expectUsageError(args, {});
    const std::string hint = "Run 'gaitscope " + args[0] + " --help' for usage.\n";
    ASSERT_GE(message.size(), hint.size()) << message;
    EXPECT_EQ(message.substr(message.size() - hint.size()), hint) << message;
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 2) << message;
    EXPECT_EQ(listFiles(), std::vector<std::string>{}) << args[0];
  }
  std::vector<std::vector<std::string>> configErrors = {
      {"check", "--set", "step_length=9"}, {"fit", "--out", "f.json", "--set", "lean.c9=1"}};
#if GAITSCOPE_WITH_VTK
  configErrors.push_back(
      {"atlas", "--sweep", "theta_max_deg=10:20:3", "--set", "cycles=x", "--out", "a"});
#endif
  for (const auto& args : configErrors) {
    const std::string message = expectUsageError(args, {});
    EXPECT_EQ(message.find("--help"), std::string::npos) << message;
  }
}

// Results go to stdout, reports (what was written where, progress, warnings) to stderr.
TEST_F(CliMessages, ReportsGoToStderrAndResultsToStdout) {
  const CommandResult simulate = run({"simulate", "--set", "cycles=1", "--csv", "walk.csv"});
  ASSERT_EQ(simulate.exitCode, 0) << simulate.err;
  EXPECT_EQ(simulate.out, "");
  EXPECT_NE(simulate.err.find("(1 cycle, solver"), std::string::npos) << simulate.err;

  const CommandResult keys = run({"keys", "--json"});
  ASSERT_EQ(keys.exitCode, 0) << keys.err;
  EXPECT_EQ(keys.err, "");
  EXPECT_EQ(keys.out.rfind("[", 0), 0u);
  // export's report: cli_vtk_messages_test.cpp.
}

#if !GAITSCOPE_WITH_VTK
// A build without VTK: the commands that need it are named, not unknown, and write nothing.
TEST_F(CliMessages, CommandsThatNeedVtkSaySoInABuildWithout) {
  for (const std::string command : {"render", "export", "view", "atlas", "report"}) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{command}, {command, "--out", "x.png"}, {command, "--help"}}) {
      const std::string message = expectUsageError(
          args, {"'" + command + "' needs a build with VTK",
                 "GAITSCOPE_WITH_VTK=OFF; available: simulate, check, keys, fit)"});
      EXPECT_EQ(message.find("unknown command"), std::string::npos) << message;
    }
  }
  EXPECT_EQ(listFiles(), std::vector<std::string>{});
  const CommandResult help = run({"--help"});
  ASSERT_EQ(help.exitCode, 0) << help.err;
  EXPECT_NE(help.out.find("Not in this build (it was built without VTK): render, export, view, "
                          "atlas, report."),
            std::string::npos)
      << help.out;
}
#else
TEST_F(CliMessages, TheHelpOfABuildWithVtkListsEveryCommand) {
  const CommandResult help = run({"--help"});
  ASSERT_EQ(help.exitCode, 0) << help.err;
  for (const std::string command :
       {"simulate", "check", "render", "export", "view", "atlas", "keys", "fit", "report"})
    EXPECT_NE(help.out.find("  " + command + " "), std::string::npos) << command << "\n"
                                                                      << help.out;
  EXPECT_EQ(help.out.find("Not in this build"), std::string::npos) << help.out;
}
#endif

} // namespace
} // namespace gaitscope::testing
