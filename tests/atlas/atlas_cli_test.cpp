// `gaitscope atlas` as a user runs it: cells agree with `check --json` run on their own,
// bad sweeps exit 2 and leave nothing, the bytes do not depend on threads or MPI ranks,
// the paper solver's atlas marks slipping and lost walks, Ctrl-C leaves nothing.
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sched.h>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include "atlas_cli_fixture.h"

using namespace gaitscope::params;
using namespace gaitscope::sweep;

namespace fs = std::filesystem;
using namespace gaitscope::atlastest;
using Json = nlohmann::json;

namespace {

/// Every number of a JSON object by its dotted path, null as NaN (a number that does not
/// exist); booleans and strings left out, and the top-level "error" (a text or null).
void flatten(const Json& json, const std::string& prefix, std::map<std::string, double>& out) {
  for (const auto& [key, value] : json.items()) {
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object())
      flatten(value, path, out);
    else if (value.is_number())
      out[path] = value.get<double>();
    else if (value.is_null() && path != "error")
      out[path] = std::nan("");
  }
}

} // namespace

TEST_F(AtlasCli, EveryCellAgreesWithCheckJsonRunOnItsOwn) {
  // Two cycles: a complete stride of each leg, so check reports its realism numbers too.
  const CommandResult made =
      atlas("--set cycles=2 --sweep theta_max_deg=15:30:4 --sweep step_length=0.6:0.8:3 --out a");
  ASSERT_EQ(made.exitCode, 0) << made.err;
  EXPECT_NE(made.err.find("wrote an atlas of 12 cells (4 theta_max_deg x 3 step_length)"),
            std::string::npos)
      << made.err;
  EXPECT_TRUE(made.out.empty()) << "files are the result; the report goes to stderr";
  const CsvTable csv = parseCsv(readText(parent_ / "a" / "atlas.csv"));
  ASSERT_EQ(csv.rows.size(), 12u);
  int feasibleCells = 0, infeasibleCells = 0;
  for (const auto& row : csv.rows) {
    const std::string theta = row[csv.column("theta_max_deg")];
    const std::string step = row[csv.column("step_length")];
    const CommandResult check = gaitscope(
        "check --json --set cycles=2 --set theta_max_deg=" + theta + " --set step_length=" + step);
    if (row[csv.column("feasible")] == "0") {
      ++infeasibleCells;
      EXPECT_EQ(check.exitCode, 2) << check.err;
      EXPECT_NE(check.err.find(row[csv.column("problem")]), std::string::npos)
          << "check says: " << check.err << "\natlas says: " << row[csv.column("problem")];
      continue;
    }
    ++feasibleCells;
    const Json json = Json::parse(check.out);
    EXPECT_EQ(row[csv.column("passed")], json["passed"].get<bool>() ? "1" : "0");
    EXPECT_EQ(row[csv.column("completed")], json["completed"].get<bool>() ? "1" : "0");
    EXPECT_EQ(check.exitCode, json["passed"].get<bool>() ? 0 : 1);
    std::map<std::string, double> numbers;
    flatten(json, "", numbers);
    // The --max-gps option itself (null here) is not a measurement of the walk.
    numbers.erase("realism.max_gps_deg");
    ASSERT_GT(numbers.size(), 40u);
    ASSERT_FALSE(std::isnan(numbers["realism.gps_sagittal_deg"])) << "no realism in check";
    for (const auto& [path, value] : numbers) {
      const std::string& field = row[csv.column(path)];
      if (std::isnan(value))
        EXPECT_EQ(field, "") << path;
      else
        EXPECT_EQ(std::strtod(field.c_str(), nullptr), value)
            << path << " at theta " << theta << ", step " << step;
    }
    // And nothing in the CSV that check does not report (beyond the keys and verdicts).
    EXPECT_EQ(csv.columns.size(), 7 + numbers.size());
  }
  EXPECT_GT(feasibleCells, 0);
  EXPECT_GT(infeasibleCells, 0);
}

TEST_F(AtlasCli, ThePaperSolversAtlasMarksSlippingAndLostWalks) {
  const CommandResult made =
      atlas("--set solver=paper --sweep step_length=0.5:0.8:4 --sweep lean.c2=-1200:-600:4 "
            "--out paper --quiet");
  ASSERT_EQ(made.exitCode, 0) << made.err;
  EXPECT_TRUE(made.err.empty()) << made.err;
  const CsvTable csv = parseCsv(readText(parent_ / "paper" / "atlas.csv"));
  int slipping = 0, lost = 0;
  for (const auto& row : csv.rows) {
    const bool completed = row[csv.column("completed")] == "1";
    const std::string& problem = row[csv.column("problem")];
    if (row[csv.column("feasible")] != "1")
      continue;
    EXPECT_EQ(row[csv.column("passed")], "0") << "the paper solver never meets the limits";
    if (completed) {
      ++slipping;
      EXPECT_NE(problem.find("max_stance_slip_m"), std::string::npos) << problem;
      EXPECT_GT(std::strtod(row[csv.column("legs.right.max_stance_slip_m")].c_str(), nullptr),
                1e-6);
    } else {
      ++lost;
      EXPECT_NE(problem.find("diverged"), std::string::npos) << problem;
      EXPECT_EQ(row[csv.column("speed_m_per_s")], "") << "no metrics for a walk cut short";
      // check reports the same reason for the same parameters.
      const CommandResult check = gaitscope(
          "check --json --set solver=paper --set step_length=" + row[csv.column("step_length")] +
          " --set lean.c2=" + row[csv.column("lean.c2")]);
      EXPECT_EQ(check.exitCode, 1);
      EXPECT_EQ(Json::parse(check.out)["error"].get<std::string>(), problem);
    }
  }
  EXPECT_GT(slipping, 0);
  EXPECT_GT(lost, 0);
}

TEST_F(AtlasCli, BadSweepsExitTwoNamingTheFlagAndLeaveNothing) {
  const std::string hint = "\nRun 'gaitscope atlas --help' for usage.\n";
  const struct {
    const char* arguments;
    std::vector<std::string> names;
    bool flag = true; ///< a flag error (followed by the usage hint), not the configuration's
  } cases[] = {
      {"--sweep thetamax=10:40:4", {"--sweep 'thetamax=10:40:4'"}},
      {"--sweep theta_max_dg=10:40:4", {"did you mean \"theta_max_deg\"?"}},
      // A key typed without its unit gets the same suggestion as --set and fit --keys.
      {"--sweep theta_max=10:40:3", {"key \"theta_max\"", "did you mean \"theta_max_deg\"?"}},
      {"--sweep theta_max_deg=10:40:0", {"--sweep 'theta_max_deg=10:40:0'"}},
      {"--sweep theta_max_deg=40:10:4", {"--sweep 'theta_max_deg=40:10:4'"}},
      {"--sweep theta_max_deg=ten:40:4", {"--sweep 'theta_max_deg=ten:40:4'"}},
      {"--sweep theta_max_deg=10:40:4 --sweep theta_max_deg=10:20:3",
       {"--sweep 'theta_max_deg=10:20:3'"}},
      {"--sweep direction=0:1:2", {"--sweep 'direction=0:1:2'"}},
      {"--sweep steps_per_state=10:20:4",
       {"--sweep 'steps_per_state=10:20:4'", "a multiple of COUNT - 1"}},
      // Whole numbers beyond an int: the range, not divisibility.
      {"--sweep steps_per_state=2147483646:2147483648:3",
       {"MAX 2147483648 does not fit the integer range of key \"steps_per_state\" "
        "(-2147483648 to 2147483647)"}},
      {"--sweep turn_frames=-2147483649:1:3", {"MIN -2147483649 does not fit the integer range"}},
      {"", {"--sweep"}},
      {"--sweep theta_max_deg=10:40:4 --threads 0", {"--threads '0'"}},
      {"--sweep theta_max_deg=10:40:4 --max-gps ''", {"--max-gps '':"}},
      {"--sweep theta_max_deg=10:40:4 --max-gps 1e400", {"--max-gps '1e400':"}},
      {"--sweep theta_max_deg=10:40:4 --max-gps nan", {"--max-gps 'nan':"}},
      {"--sweep theta_max_deg=10:40:4 --reference ''", {"--reference '': the class name is empty"}},
      {"--sweep theta_max_deg=10:40:4 --set theta_max_deg=abc", {"theta_max_deg"}, false},
  };
  for (const auto& c : cases) {
    const CommandResult result = atlas(std::string(c.arguments) + " --out bad");
    EXPECT_EQ(result.exitCode, 2) << c.arguments << "\n" << result.err;
    EXPECT_EQ(result.err.rfind("gaitscope: ", 0), 0u) << result.err;
    for (const std::string& name : c.names)
      EXPECT_NE(result.err.find(name), std::string::npos) << c.arguments << "\n" << result.err;
    // One line of message, then the hint for a flag error.
    const std::string firstLine = result.err.substr(0, result.err.find('\n') + 1);
    EXPECT_EQ(result.err, c.flag ? firstLine.substr(0, firstLine.size() - 1) + hint : firstLine)
        << c.arguments;
    EXPECT_TRUE(listFolder(parent_).empty()) << c.arguments;
  }
  const CommandResult noOut = atlas("--sweep theta_max_deg=10:40:4");
  EXPECT_EQ(noOut.exitCode, 2);
  EXPECT_NE(noOut.err.find("--out"), std::string::npos) << noOut.err;
  EXPECT_NE(noOut.err.find(hint), std::string::npos) << noOut.err;
}

TEST_F(AtlasCli, TheBaseMayBeInfeasibleWhereTheSweepOverridesIt) {
  // step_length=5 alone is not a walk, but every cell sets its own step length.
  const CommandResult made =
      atlas("--set cycles=1 --set step_length=5 --sweep step_length=0.5:0.6:2 --out a -q");
  ASSERT_EQ(made.exitCode, 0) << made.err;
  const CsvTable csv = parseCsv(readText(parent_ / "a" / "atlas.csv"));
  for (const auto& row : csv.rows)
    EXPECT_EQ(row[csv.column("feasible")], "1");
  EXPECT_NE(readText(parent_ / "a" / "README.txt").find("step_length=5"), std::string::npos);
}

TEST_F(AtlasCli, ThreadCountsGiveIdenticalFiles) {
  ASSERT_EQ(atlas(std::string(kSweeps) + " --threads 1 --out one -q").exitCode, 0);
  ASSERT_EQ(atlas(std::string(kSweeps) + " --threads 4 --out four -q").exitCode, 0);
  for (const char* name :
       {"atlas.csv", "atlas.vti", "atlas.pvti", "README.txt", "open_in_paraview.py"})
    EXPECT_EQ(readText(parent_ / "one" / name), readText(parent_ / "four" / name)) << name;
}

// More threads than cores: oneTBB would run fewer and print its own warning; gaitscope caps
// the request at the cores the process may use (its affinity mask) and says how many threads
// evaluated cells.
TEST_F(AtlasCli, MoreThreadsThanCoresRunOnTheCoresAndTheSummarySaysHowMany) {
  cpu_set_t mask;
  ASSERT_EQ(sched_getaffinity(0, sizeof mask, &mask), 0);
  const int cores = CPU_COUNT(&mask);
  const CommandResult many = atlas(std::string(kSweeps) + " --threads 1024 --out many");
  ASSERT_EQ(many.exitCode, 0) << many.err;
  EXPECT_EQ(many.err.find("TBB"), std::string::npos) << many.err;
  EXPECT_EQ(many.err.find("1024 threads"), std::string::npos) << many.err;
  const std::string capped = "(--threads 1024: this process may use " + std::to_string(cores) +
                             (cores == 1 ? " core)" : " cores)");
  EXPECT_NE(many.err.find(capped), std::string::npos) << many.err;
  const auto on = many.err.find("/ on ");
  ASSERT_NE(on, std::string::npos) << many.err;
  const int ran = std::atoi(many.err.c_str() + on + 5);
  EXPECT_GE(ran, 1);
  EXPECT_LE(ran, cores) << many.err;

  const CommandResult one = atlas(std::string(kSweeps) + " --threads 1 --out one");
  ASSERT_EQ(one.exitCode, 0) << one.err;
  EXPECT_NE(one.err.find("/ on 1 thread: "), std::string::npos) << one.err;
  EXPECT_EQ(readText(parent_ / "one" / "atlas.csv"), readText(parent_ / "many" / "atlas.csv"));
}

TEST_F(AtlasCli, AnExistingFolderIsKeptWithoutForceAndReplacedWithIt) {
  fs::create_directory(parent_ / "a");
  std::ofstream(parent_ / "a" / "mine.txt") << "keep";
  const CommandResult refused = atlas(std::string(kSweeps) + " --out a");
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  EXPECT_TRUE(fs::exists(parent_ / "a" / "mine.txt"));
  ASSERT_EQ(atlas(std::string(kSweeps) + " --out a --force -q").exitCode, 0);
  EXPECT_FALSE(fs::exists(parent_ / "a" / "mine.txt"));
  EXPECT_TRUE(fs::exists(parent_ / "a" / "atlas.csv"));
  EXPECT_EQ(listFolder(parent_), std::vector<std::string>{"a"});
}

class AtlasSignal : public AtlasCli, public ::testing::WithParamInterface<int> {};

TEST_P(AtlasSignal, AnInterruptKeepsThePartialFolderForResumeAndEndsWithTheSignal) {
  // A large atlas, signalled once the temporary folder exists (while its cells run on the
  // worker threads). A background job of a non-interactive shell ignores SIGINT: env
  // restores its default action first.
  const int signal = GetParam();
  const CommandResult result =
      // The cd is its own command: in `cd P && cmd &` it would only apply to the background
      // job and `ls` would look at the test's folder (never empty), so the signal would come
      // after a fixed 0.3 s, before the handlers on a slow (sanitized) build.
      runShell("cd " + shellQuote(parent_.string()) +
               " || exit 9; ulimit -c 0; env --default-signal=INT " + gaitscopeCommand() +
               " atlas --set cycles=1000 --sweep theta_max_deg=10:40:200 --threads 2 --out big & "
               "pid=$!; n=0; while [ -z \"$(ls -A)\" ] && [ $n -lt 6000 ]; do sleep 0.01; "
               "n=$((n+1)); done; sleep 0.3; kill -" +
               std::to_string(signal) + " $pid; wait $pid");
  EXPECT_EQ(result.exitCode, 128 + signal) << result.err;
  EXPECT_NE(result.err.find("run the same command with --resume to continue"), std::string::npos)
      << result.err;
  EXPECT_EQ(listFolder(parent_), std::vector<std::string>{".big.partial"});
}

INSTANTIATE_TEST_SUITE_P(Signals, AtlasSignal, ::testing::Values(SIGINT, SIGTERM),
                         [](const auto& info) { return std::string(sigabbrev_np(info.param)); });

TEST_F(AtlasCli, ProgressBarIsDrawnOnATerminalOnly) {
  if (runShell("command -v script").exitCode != 0)
    GTEST_SKIP() << "'script' (bsdutils, installed by scripts/setup; it runs the atlas on a "
                    "pseudo-terminal) is missing";
  const fs::path log = parent_ / "tty.log";
  const auto onTerminal = [&](const std::string& flags) {
    const std::string command = "cd " + shellQuote(parent_.string()) + " && " + gaitscopeCommand() +
                                " atlas " + kSweeps + " " + flags;
    return runShell("script -q -e -c " + shellQuote(command) + " " + shellQuote(log.string()));
  };
  ASSERT_EQ(onTerminal("--out tty").exitCode, 0);
  std::string transcript = readText(log);
  EXPECT_NE(transcript.find("\ratlas ["), std::string::npos) << transcript;
  EXPECT_NE(transcript.find("100%  12/12 cells"), std::string::npos) << transcript;
  ASSERT_EQ(onTerminal("--out quiet --quiet").exitCode, 0);
  transcript = readText(log);
  EXPECT_EQ(transcript.find("atlas ["), std::string::npos) << transcript;
  // Not a terminal: no bar either.
  const CommandResult piped = atlas(std::string(kSweeps) + " --out piped");
  EXPECT_EQ(piped.err.find("atlas ["), std::string::npos) << piped.err;
  EXPECT_NE(piped.err.find("wrote an atlas"), std::string::npos) << piped.err;
}
