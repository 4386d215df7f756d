// --resume as a user meets it: runs killed (SIGKILL, SIGTERM) at random moments and resumed
// until done end with the files of an uninterrupted run, byte for byte, each resume
// computing only what was missing; the partial folder is never a finished atlas; without
// --resume it is refused (or replaced with --force); --resume on another command's folder
// exits 2 naming what differs and touches nothing, on a finished atlas it exits 0; a full
// disk exits 3 and leaves a folder --resume continues.
#include <chrono>
#include <csignal>
#include <random>
#include <regex>

#include <gtest/gtest.h>

#include "atlas_cli_fixture.h"
#include "gaitscope/sweep/atlas_cells.h"
#include "gaitscope/sweep/atlas_run.h"

using namespace gaitscope::sweep;
using namespace gaitscope::atlastest;
namespace fs = std::filesystem;

namespace {

// 1200 cells of 40 cycles (about half infeasible, 75 chunks): long enough (about 0.6 core
// seconds) to be killed at many moments.
constexpr const char* kLongSweeps =
    "--set cycles=40 --sweep step_length=0.3:1.3:30 --sweep theta_max_deg=20:40:40 --threads 2";
constexpr std::int64_t kLongCells = 30 * 40;

const char* const kFiles[] = {"atlas.csv",           "atlas.vti", "atlas.pvti",       "README.txt",
                              "open_in_paraview.py", "atlas.run", "atlas/atlas_0.vti"};

/// Every file of a folder tree with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& folder) {
  std::map<std::string, std::string> files;
  std::error_code error;
  if (!fs::exists(folder, error))
    return files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), folder).string()] = readText(entry.path());
  return files;
}

/// Cells the records of a partial folder hold.
std::int64_t cellsRecorded(const fs::path& partial, std::int64_t cells) {
  const CellScan scan = scanCellRecords(partial / "cells", chunkingFor(cells));
  std::int64_t present = 0;
  const AtlasChunking chunking = chunkingFor(cells);
  for (std::size_t chunk = 0; chunk < scan.locations.size(); ++chunk)
    if (scan.locations[chunk].present())
      present += chunking.count(static_cast<std::int64_t>(chunk));
  return present;
}

/// A shell line that starts `gaitscope atlas <arguments>` in `folder` and SIGKILLs it as soon
/// as its partial folder `partial` holds a record (or lets it end if it finishes first).
std::string killedOnceRecorded(const std::filesystem::path& folder, const std::string& arguments,
                               const std::string& partial) {
  return "cd " + shellQuote(folder.string()) + " || exit 9; " + gaitscopeCommand() + " atlas " +
         arguments + " & pid=$!; while kill -0 $pid 2>/dev/null && [ -z \"$(find " + partial +
         "/cells -type f -size +0c 2>/dev/null)\" ]; do sleep 0.01; done; kill -9 $pid "
         "2>/dev/null; wait $pid";
}

} // namespace

TEST_F(AtlasCli, ResumingAfterKillsAtRandomMomentsGivesTheUninterruptedFiles) {
  // The kill delays are fractions of an uninterrupted run's wall time on this machine now.
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(atlas(std::string(kLongSweeps) + " --out whole -q").exitCode, 0);
  const double wholeMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const std::random_device::result_type seed = std::random_device()();
  SCOPED_TRACE("kill delays from seed " + std::to_string(seed) + ", uninterrupted run " +
               std::to_string(wholeMs) + " ms");
  std::mt19937 random(seed);
  // Anywhere in half a run (start-up, cells, the files at the end of a resume with little
  // left); the first kill lands within the first third, so it cannot miss the run.
  std::uniform_real_distribution<double> fraction(0.0, 0.5);
  int kills = 0, resumedWithCells = 0;
  bool done = false;
  for (int attempt = 0; attempt < 60 && !done; ++attempt) {
    const std::int64_t before = cellsRecorded(parent_ / ".part.partial", kLongCells);
    const auto partialBefore = snapshot(parent_ / ".part.partial");
    const int signal = attempt % 2 ? SIGTERM : SIGKILL;
    const int delay = static_cast<int>(fraction(random) * (attempt == 0 ? 0.6 : 1.0) * wholeMs);
    const CommandResult run = runShell(
        "cd " + shellQuote(parent_.string()) + " || exit 9; " + gaitscopeCommand() + " atlas " +
        kLongSweeps + " --resume --out part & pid=$!; sleep " + std::to_string(delay / 1000.0) +
        "; kill -" + std::to_string(signal) + " $pid 2>/dev/null; wait $pid");
    if (run.exitCode == 0) {
      done = true;
      // The last run computed exactly what the records lacked.
      if (before > 0) {
        ++resumedWithCells;
        const std::regex counts(R"((\d+) cells from the interrupted run, (\d+) now)");
        std::smatch match;
        ASSERT_TRUE(std::regex_search(run.err, match, counts)) << run.err;
        EXPECT_EQ(std::stoll(match[1]), before) << run.err;
        EXPECT_EQ(std::stoll(match[1]) + std::stoll(match[2]), kLongCells) << run.err;
      }
      break;
    }
    ++kills;
    EXPECT_EQ(run.exitCode, 128 + signal) << "delay " << delay << " ms\n" << run.err;
    // Interrupted: a partial folder or, killed between the rename and the exit, the finished
    // atlas (then the next --resume says so), never both.
    EXPECT_FALSE(fs::exists(parent_ / "part") && fs::exists(parent_ / ".part.partial"))
        << "delay " << delay << " ms";
    // A SIGTERM that finds a partial folder this run changed says how to go on.
    if (signal == SIGTERM && fs::exists(parent_ / ".part.partial") &&
        snapshot(parent_ / ".part.partial") != partialBefore) {
      EXPECT_NE(run.err.find("--resume to continue"), std::string::npos) << run.err;
    }
  }
  ASSERT_TRUE(done) << kills << " kills and never finished";
  RecordProperty("kills", kills);
  EXPECT_GT(kills, 0);
  for (const char* file : kFiles)
    EXPECT_TRUE(readText(parent_ / "whole" / file) == readText(parent_ / "part" / file)) << file;
  EXPECT_EQ(listFolder(parent_), (std::vector<std::string>{"part", "whole"}));
  EXPECT_FALSE(fs::exists(parent_ / "part" / "cells"));
}

TEST_F(AtlasCli, APartialFolderIsRefusedWithoutResumeAndNotAnAtlas) {
  // Killed early on purpose: the partial folder exists, the atlas does not.
  runShell(killedOnceRecorded(parent_, std::string(kLongSweeps) + " --out a -q", ".a.partial"));
  ASSERT_TRUE(fs::is_directory(parent_ / ".a.partial"));
  EXPECT_FALSE(fs::exists(parent_ / "a"));
  const CommandResult view = gaitscope("render --view atlas --atlas a --out a.png");
  EXPECT_EQ(view.exitCode, 2) << view.err;
  const auto partial = snapshot(parent_ / ".a.partial");
  const CommandResult refused = atlas(std::string(kLongSweeps) + " --out a");
  EXPECT_EQ(refused.exitCode, 2) << refused.err;
  EXPECT_NE(refused.err.find("--resume"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  EXPECT_EQ(snapshot(parent_ / ".a.partial"), partial) << "refusing touches nothing";
  // --force starts again: no cell of the partial run is reused.
  const CommandResult forced = atlas(std::string(kLongSweeps) + " --out a --force");
  ASSERT_EQ(forced.exitCode, 0) << forced.err;
  EXPECT_EQ(forced.err.find("from the interrupted run"), std::string::npos) << forced.err;
  EXPECT_EQ(listFolder(parent_), std::vector<std::string>{"a"});
}

TEST_F(AtlasCli, ResumeOnAnotherCommandsFolderExitsTwoNamingWhatDiffersAndTouchesNothing) {
  ASSERT_EQ(atlas(std::string(kSweeps) + " --out done -q").exitCode, 0);
  runShell(
      killedOnceRecorded(parent_, std::string(kLongSweeps) + " --out part -q", ".part.partial"));
  ASSERT_TRUE(fs::is_directory(parent_ / ".part.partial"));
  const auto before = snapshot(parent_);
  const struct {
    std::string arguments, names;
  } cases[] = {
      // A finished atlas of other ranges, and another base configuration.
      {std::string(kSweeps) + " --set cycles=2 --resume --out done",
       "base cycles: 1 in the folder, 2 now"},
      {"--set cycles=1 --sweep theta_max_deg=15:30:5 --sweep step_length=0.6:0.8:3 --resume --out "
       "done",
       "sweep 1: theta_max_deg=15:30:4 in the folder, theta_max_deg=15:30:5 now"},
      // The partial folder of another command: other keys, another reference.
      {"--set cycles=40 --sweep step_length=0.3:1.3:30 --sweep lean.c1=-60:0:40 --resume --out "
       "part",
       "sweep 2: theta_max_deg=20:40:40 in the folder, lean.c1=-60:0:40 now"},
      {std::string(kLongSweeps) + " --reference free --resume --out part", "reference class"},
  };
  for (const auto& c : cases) {
    const CommandResult result = atlas(c.arguments);
    EXPECT_EQ(result.exitCode, 2) << c.arguments << "\n" << result.err;
    EXPECT_NE(result.err.find(c.names), std::string::npos) << c.arguments << "\n" << result.err;
    EXPECT_NE(result.err.find("nothing was changed"), std::string::npos) << result.err;
    EXPECT_EQ(snapshot(parent_), before) << c.arguments;
  }
  // A folder that no atlas run made.
  fs::create_directory(parent_ / "other");
  const CommandResult other = atlas(std::string(kSweeps) + " --resume --out other");
  EXPECT_EQ(other.exitCode, 2) << other.err;
  EXPECT_NE(other.err.find("atlas.run"), std::string::npos) << other.err;
}

TEST_F(AtlasCli, ResumeOnAFinishedAtlasSaysSoAndExitsZero) {
  ASSERT_EQ(atlas(std::string(kSweeps) + " --out a -q").exitCode, 0);
  const auto before = snapshot(parent_);
  const CommandResult again = atlas(std::string(kSweeps) + " --out a --resume");
  EXPECT_EQ(again.exitCode, 0) << again.err;
  EXPECT_NE(again.err.find("already a finished atlas"), std::string::npos) << again.err;
  EXPECT_EQ(snapshot(parent_), before);
  // --resume where nothing was started: an ordinary run (so batch jobs can always pass it).
  const CommandResult fresh = atlas(std::string(kSweeps) + " --out b --resume -q");
  EXPECT_EQ(fresh.exitCode, 0) << fresh.err;
  EXPECT_EQ(readText(parent_ / "a" / "atlas.csv"), readText(parent_ / "b" / "atlas.csv"));
}

TEST_F(AtlasCli, AFullDiskExitsThreeAndLeavesAFolderResumeContinues) {
  ASSERT_EQ(atlas(std::string(kLongSweeps) + " --out whole -q").exitCode, 0);
  // A file-size limit makes the record file's write fail as a full disk would (EFBIG; the
  // command ignores SIGXFSZ). 120 KiB: a part of the records.
  const CommandResult full = atlas(std::string(kLongSweeps) + " --out a", "ulimit -f 120;");
  EXPECT_EQ(full.exitCode, 3) << full.err;
  EXPECT_NE(full.err.find("--resume"), std::string::npos) << full.err;
  EXPECT_FALSE(fs::exists(parent_ / "a"));
  const std::int64_t recorded = cellsRecorded(parent_ / ".a.partial", kLongCells);
  EXPECT_GT(recorded, 0);
  EXPECT_LT(recorded, kLongCells);
  const CommandResult resumed = atlas(std::string(kLongSweeps) + " --out a --resume");
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_NE(resumed.err.find(std::to_string(recorded) + " cells from the interrupted run"),
            std::string::npos)
      << resumed.err;
  for (const char* file : kFiles)
    EXPECT_TRUE(readText(parent_ / "whole" / file) == readText(parent_ / "a" / file)) << file;
}

TEST_F(AtlasCli, MoreThanSixSweepsOrCellsPastTheIndexExitTwo) {
  const CommandResult seven =
      atlas("--sweep theta_max_deg=10:40:2 --sweep step_length=0.5:0.6:2 --sweep lean.c1=-9:0:2 "
            "--sweep lean.c2=-9:0:2 --sweep dt=0.01:0.02:2 --sweep upper_leg_length=0.4:0.5:2 "
            "--sweep lower_leg_length=0.4:0.5:2 --out bad");
  EXPECT_EQ(seven.exitCode, 2) << seven.err;
  EXPECT_NE(seven.err.find("--sweep 'lower_leg_length=0.4:0.5:2'"), std::string::npos) << seven.err;
  EXPECT_NE(seven.err.find("1 to 6 swept keys"), std::string::npos) << seven.err;
  // 10^6 ^ 4 > 2^63.
  const CommandResult huge =
      atlas("--sweep theta_max_deg=10:40:1000000 --sweep step_length=0.5:0.6:1000000 "
            "--sweep lean.c1=-9:0:1000000 --sweep lean.c2=-9:0:1000000 --out bad");
  EXPECT_EQ(huge.exitCode, 2) << huge.err;
  EXPECT_NE(huge.err.find("--sweep 'lean.c2=-9:0:1000000'"), std::string::npos) << huge.err;
  EXPECT_NE(huge.err.find("64-bit"), std::string::npos) << huge.err;
  EXPECT_TRUE(listFolder(parent_).empty());
}
