// Where the executable's output goes (README, "Output conventions"): devices, FIFOs and
// standard output are written directly and never replaced, symbolic links are followed and
// kept, a regular file is replaced only by a complete one, lost standard output is exit 3,
// a closed reader ends quietly, and no interrupt or file-size limit leaves a temporary.
#include <sys/stat.h>

#include <csignal>
#include <string>

#include "cli_support.h"
#include "gaitscope/io/csv.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::io;

namespace gaitscope::testing {
namespace {

namespace fs = std::filesystem;

std::string oneCycleCsv() {
  GaitParameters parameters;
  parameters.cycles = 1;
  std::string text = csvHeader() + "\n";
  for (const FrameData& frame : simulateWalk(GaitModel(parameters)))
    text += csvRow(frame) + "\n";
  return text;
}

bool isCharacterDevice(const char* path) {
  struct stat status {};
  return ::stat(path, &status) == 0 && S_ISCHR(status.st_mode);
}

TEST_F(CliTest, DevicesAreWrittenDirectlyAndNeverReplaced) {
  const CommandResult null = run({"simulate", "--set", "cycles=1", "--csv", "/dev/null"});
  EXPECT_EQ(null.exitCode, 0) << null.err;
  EXPECT_TRUE(isCharacterDevice("/dev/null"));

  const CommandResult full = run({"simulate", "--set", "cycles=1", "--csv", "/dev/full"});
  EXPECT_EQ(full.exitCode, 3) << full.err;
  EXPECT_EQ(full.err, "gaitscope: --csv '/dev/full': cannot write: No space left on device\n");
  EXPECT_TRUE(isCharacterDevice("/dev/full"));
  EXPECT_EQ(listFiles(), std::vector<std::string>{});
}

TEST_F(CliTest, AFifoIsStreamedToItsReaderAndStaysAFifo) {
  const CommandResult result =
      runScript("mkfifo walk.csv || exit 9\n"
                "cat walk.csv > got.csv & reader=$!\n"
                "\"$GAITSCOPE\" simulate --set cycles=1 --csv walk.csv; status=$?\n"
                "wait $reader; exit $status");
  EXPECT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(readText(file("got.csv")), oneCycleCsv());
  struct stat status {};
  ASSERT_EQ(::lstat(file("walk.csv").c_str(), &status), 0);
  EXPECT_TRUE(S_ISFIFO(status.st_mode));
}

TEST_F(CliTest, ASymlinkIsKeptAndItsTargetReplaced) {
  fs::create_directory(file("data"));
  writeText(file("data/real.csv"), "old\n");
  fs::create_symlink("data/real.csv", file("link.csv"));
  fs::create_symlink("data/new.csv", file("dangling.csv"));
  for (const char* name : {"link.csv", "dangling.csv"}) {
    const CommandResult result = run({"simulate", "--set", "cycles=1", "--csv", name});
    EXPECT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(fs::is_symlink(file(name))) << name;
  }
  EXPECT_EQ(readText(file("data/real.csv")), oneCycleCsv());
  EXPECT_EQ(readText(file("data/new.csv")), oneCycleCsv());
  EXPECT_EQ(listFiles(), (std::vector<std::string>{"dangling.csv", "data", "link.csv"}));
  EXPECT_EQ(fs::read_symlink(file("link.csv")), "data/real.csv");
}

TEST_F(CliTest, StandardOutputIsStreamedAndAClosedReaderEndsQuietly) {
  // A walk of 10^8 frames: only streaming, and stopping at the closed pipe, ends this soon
  // (spooling it first would need tens of gigabytes and many minutes).
  const CommandResult result = runScript(
      "{ \"$GAITSCOPE\" simulate --set cycles=1000000 --csv -; echo $? > status; } | head -n 2");
  EXPECT_EQ(result.exitCode, 0);
  EXPECT_EQ(result.err, "");
  EXPECT_EQ(readText(file("status")), "0\n");
  const std::vector<std::string> lines = splitLines(result.out);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], csvHeader());
  EXPECT_EQ(lines[1].rfind("0,0,0,", 0), 0u) << lines[1];
}

TEST_F(CliTest, DevStdoutWritesToTheOpenDescriptorKeepingAnAppend) {
  const CommandResult result = runScript("echo first > out.csv\n"
                                         "\"$GAITSCOPE\" simulate --set cycles=1 --csv /dev/stdout "
                                         ">> out.csv");
  EXPECT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(readText(file("out.csv")), "first\n" + oneCycleCsv());
}

TEST_F(CliTest, LostStandardOutputIsExitThreeWithTheReason) {
  for (const std::string command :
       {"simulate --set cycles=1 --csv -", "check", "check --json", "--help", "simulate --help"}) {
    SCOPED_TRACE(command);
    const CommandResult full = runScript("\"$GAITSCOPE\" " + command + " > /dev/full");
    EXPECT_EQ(full.exitCode, 3) << full.err;
    EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
    EXPECT_EQ(splitLines(full.err).size(), 1u) << full.err;
  }
  const CommandResult closed = runScript("\"$GAITSCOPE\" check >&-");
  EXPECT_EQ(closed.exitCode, 3) << closed.err;
  EXPECT_NE(closed.err.find("Bad file descriptor"), std::string::npos) << closed.err;
  // A closed reader is not lost output: check keeps its own verdict.
  const CommandResult piped = runScript("\"$GAITSCOPE\" check | true");
  EXPECT_EQ(piped.exitCode, 0) << piped.err;
}

TEST_F(CliTest, AFileSizeLimitIsACleanErrorThatKeepsTheOldFile) {
  writeText(file("walk.csv"), "old\n");
  // No `trap '' XFSZ`: gaitscope itself ignores SIGXFSZ, so the write fails with EFBIG.
  const CommandResult result =
      runScript("ulimit -f 16 && \"$GAITSCOPE\" simulate --set cycles=1 --csv walk.csv");
  EXPECT_EQ(result.exitCode, 3) << result.err;
  EXPECT_NE(result.err.find("--csv 'walk.csv': cannot write: File too large"), std::string::npos)
      << result.err;
  EXPECT_EQ(readText(file("walk.csv")), "old\n");
  EXPECT_EQ(listFiles(), std::vector<std::string>{"walk.csv"});
}

TEST_F(CliTest, AReachLostWhileStreamingSaysTheOutputIsIncomplete) {
  const std::string preset = sourcePath("data/presets/paper-cannot-walk.json").string();
  const CommandResult streamed = run({"simulate", preset, "--csv", "-"});
  EXPECT_EQ(streamed.exitCode, 3);
  EXPECT_NE(streamed.err.find("incomplete"), std::string::npos) << streamed.err;
  const std::vector<std::string> rows = splitLines(streamed.out); // the rows so far, streamed
  ASSERT_EQ(rows.size(), 1u + 24u) << streamed.out;               // header, frames 0..23
  EXPECT_EQ(rows.front(), csvHeader());
  const CommandResult toFile = run({"simulate", preset, "--csv", "walk.csv"});
  EXPECT_EQ(toFile.exitCode, 3);
  EXPECT_NE(toFile.err.find("no CSV was written"), std::string::npos) << toFile.err;
  EXPECT_EQ(listFiles(), std::vector<std::string>{});
}

class CliSignal : public CliTest, public ::testing::WithParamInterface<int> {};

TEST_P(CliSignal, AnInterruptRemovesTheTemporaryKeepsTheFileAndEndsWithTheSignal) {
  const int signal = GetParam();
  writeText(file("walk.csv"), "old\n");
  // A background job of a non-interactive shell ignores SIGINT and SIGQUIT (and gaitscope
  // keeps an ignored signal ignored): env restores their default. Signalled only once the
  // temporary exists; 10^7 frames keep the walk going until then, however loaded the machine.
  const CommandResult result = runScript(
      "ulimit -c 0\n"
      "env --default-signal=INT,QUIT \"$GAITSCOPE\" simulate --set cycles=100000 --csv walk.csv &\n"
      "pid=$!; n=0\n"
      "until ls -A | grep -q '^\\.walk\\.csv\\.tmp-'; do\n"
      "  n=$((n+1)); [ $n -gt 6000 ] && break; sleep 0.01\n"
      "done\n"
      "kill -" +
      std::to_string(signal) + " $pid; wait $pid");
  EXPECT_EQ(result.exitCode, 128 + signal) << result.err;
  EXPECT_NE(result.err.find("the unfinished output was removed"), std::string::npos) << result.err;
  EXPECT_EQ(readText(file("walk.csv")), "old\n");
  EXPECT_EQ(listFiles(), std::vector<std::string>{"walk.csv"});
}

INSTANTIATE_TEST_SUITE_P(Signals, CliSignal, ::testing::Values(SIGINT, SIGTERM, SIGHUP, SIGQUIT),
                         [](const auto& info) { return std::string(sigabbrev_np(info.param)); });

} // namespace
} // namespace gaitscope::testing
