// `gaitscope export` as a user runs it: the folder appears whole or not at all, --force is
// needed to replace one, --ascii writes ASCII, errors exit 2 (usage) or 3 (run time).
#include <cmath>
#include <csignal>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <vtkPolyData.h>

#include "export_test_support.h"
#include "gaitscope/analysis/normative.h"
#include "gaitscope/io/csv.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace fs = std::filesystem;
using namespace gaitscope;
using namespace gaitscope::exporttest;
using namespace gaitscope::io;

namespace {

class ExportCli : public ::testing::Test {
protected:
  void SetUp() override { parent_ = makeScratchFolder("cli"); }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(parent_, ignored);
  }

  /// `gaitscope export --out <parent>/<name> <arguments>` with the working directory parent.
  CommandResult exportTo(const std::string& name, const std::string& arguments) const {
    return runShell("cd " + shellQuote(parent_.string()) + " && " + gaitscopeCommand() +
                    " export --out " + shellQuote(name) + " " + arguments);
  }

  fs::path parent_;
};

const char* kSmall = "--set cycles=1";

} // namespace

TEST_F(ExportCli, WritesTheDocumentedFilesQuietlyWhenNotATerminal) {
  const CommandResult result = exportTo("walk", kSmall);
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.out, "");                           // reports go to stderr
  EXPECT_EQ(result.err.find('\r'), std::string::npos); // no progress bar when not a TTY
  EXPECT_NE(result.err.find("open_in_paraview.py"), std::string::npos) << result.err;
  EXPECT_EQ(listFolder(parent_), std::vector<std::string>{"walk"}); // no temporary left
  const std::vector<std::string> expected = {"README.txt",
                                             "angles.csv",
                                             "body",
                                             "detj_field.vti",
                                             "frames",
                                             "gait.mot",
                                             "gait.pvd",
                                             "normalised_cycle.csv",
                                             "open_in_paraview.py",
                                             "trajectory.vtp"};
  EXPECT_EQ(listFolder(parent_ / "walk"), expected);
  GaitParameters parameters;
  parameters.cycles = 1;
  const auto frames = static_cast<std::size_t>(expectedFrameCount(GaitModel(parameters)));
  EXPECT_EQ(listFolder(parent_ / "walk" / "frames").size(), frames);
  EXPECT_EQ(listFolder(parent_ / "walk" / "body").size(), frames);
  const std::string xml = readText(parent_ / "walk" / "frames" / "frame_000000.vtp");
  EXPECT_NE(xml.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(xml.find("format=\"appended\""), std::string::npos);
}

TEST_F(ExportCli, QuietPrintsNothing) {
  const CommandResult result = exportTo("walk", std::string(kSmall) + " --quiet");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.out, "");
  EXPECT_EQ(result.err, "");
}

TEST_F(ExportCli, AsciiWritesReadableXmlWithTheSameValues) {
  ASSERT_EQ(exportTo("binary", kSmall).exitCode, 0);
  const CommandResult result = exportTo("ascii", std::string(kSmall) + " --ascii");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  for (const char* file :
       {"frames/frame_000050.vtp", "body/frame_000050.vtp", "trajectory.vtp", "detj_field.vti"}) {
    const std::string xml = readText(parent_ / "ascii" / file);
    EXPECT_NE(xml.find("format=\"ascii\""), std::string::npos) << file;
    EXPECT_EQ(xml.find("format=\"appended\""), std::string::npos) << file;
    EXPECT_EQ(xml.find("format=\"binary\""), std::string::npos) << file;
    EXPECT_EQ(xml.find("AppendedData"), std::string::npos) << file;
    EXPECT_EQ(xml.find("compressor="), std::string::npos) << file;
  }
  auto ascii = readPolyData(parent_ / "ascii" / "frames" / "frame_000050.vtp");
  auto binary = readPolyData(parent_ / "binary" / "frames" / "frame_000050.vtp");
  ASSERT_EQ(ascii->GetNumberOfPoints(), binary->GetNumberOfPoints());
  for (vtkIdType i = 0; i < ascii->GetNumberOfPoints(); ++i) {
    double a[3], b[3];
    ascii->GetPoint(i, a);
    binary->GetPoint(i, b);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(a[axis], b[axis], 1e-9);
    }
  }
  EXPECT_EQ(fieldValue(ascii, "TimeValue"), fieldValue(binary, "TimeValue"));
}

TEST_F(ExportCli, ExistingFolderIsKeptWithoutForceAndReplacedWithIt) {
  fs::create_directory(parent_ / "walk");
  { std::ofstream(parent_ / "walk" / "keep.txt") << "mine"; }
  const CommandResult refused = exportTo("walk", kSmall);
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("walk"), std::string::npos) << refused.err;
  EXPECT_EQ(listFolder(parent_ / "walk"), std::vector<std::string>{"keep.txt"});
  EXPECT_EQ(readText(parent_ / "walk" / "keep.txt"), "mine");
  EXPECT_EQ(listFolder(parent_), std::vector<std::string>{"walk"});

  const CommandResult replaced = exportTo("walk", std::string(kSmall) + " --force");
  ASSERT_EQ(replaced.exitCode, 0) << replaced.err;
  EXPECT_FALSE(fs::exists(parent_ / "walk" / "keep.txt"));
  EXPECT_TRUE(fs::is_regular_file(parent_ / "walk" / "gait.pvd"));
  EXPECT_EQ(listFolder(parent_), std::vector<std::string>{"walk"}); // old copy deleted
}

TEST_F(ExportCli, InvalidParameterLeavesNothingBehind) {
  const CommandResult result = exportTo("walk", "--set step_length=5");
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("step_length"), std::string::npos) << result.err;
  EXPECT_TRUE(listFolder(parent_).empty());
}

TEST_F(ExportCli, MissingOutIsAUsageError) {
  const CommandResult result = runShell("cd " + shellQuote(parent_.string()) + " && " +
                                        gaitscopeCommand() + " export --set cycles=1");
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("--out"), std::string::npos) << result.err;
  EXPECT_TRUE(listFolder(parent_).empty());
}

TEST_F(ExportCli, MissingParentFolderIsAUsageError) {
  const CommandResult result = exportTo("no/such/parent/walk", kSmall);
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("does not exist"), std::string::npos) << result.err;
  EXPECT_TRUE(listFolder(parent_).empty());
}

TEST_F(ExportCli, UnwritableParentIsARunTimeErrorAndCreatesNothing) {
  // /proc refuses new entries even to root, unlike a chmod'ed folder.
  const CommandResult result =
      runShell(gaitscopeCommand() + " export --set cycles=1 --out /proc/gaitscope-export-test");
  EXPECT_EQ(result.exitCode, 3);
  EXPECT_NE(result.err.find("/proc"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists("/proc/gaitscope-export-test"));
}

TEST_F(ExportCli, WriteFailurePartWayRemovesTheTemporaryFolder) {
  // A 16 KiB file-size limit (ulimit -f counts 512-byte blocks in dash and 1 KiB in bash:
  // both far below angles.csv) makes a write fail with EFBIG part-way through the walk,
  // like a full disk. No `trap '' XFSZ`: gaitscope ignores SIGXFSZ itself, so the write
  // returns the error instead of the signal killing the process.
  const CommandResult result =
      runShell("cd " + shellQuote(parent_.string()) + " && ulimit -f 32 && " + gaitscopeCommand() +
               " export --set cycles=1 --out walk");
  EXPECT_EQ(result.exitCode, 3) << result.err;
  EXPECT_NE(result.err.find("nothing was written"), std::string::npos) << result.err;
  EXPECT_TRUE(listFolder(parent_).empty());
}

TEST_F(ExportCli, WalkThatLosesReachFailsAndLeavesNothingBehind) {
  // The paper's open-loop solver diverges on this preset part-way through the walk.
  const std::string preset =
      (fs::path(GAITSCOPE_SOURCE_DIR) / "data" / "presets" / "paper-cannot-walk.json").string();
  const CommandResult result = exportTo("walk", shellQuote(preset));
  EXPECT_EQ(result.exitCode, 3) << result.err;
  EXPECT_NE(result.err.find("frame"), std::string::npos) << result.err;
  EXPECT_TRUE(listFolder(parent_).empty());
}

TEST_F(ExportCli, ExistingFileIsNeverReplaced) {
  { std::ofstream(parent_ / "walk") << "a file"; }
  const CommandResult result = exportTo("walk", std::string(kSmall) + " --force");
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("not a folder"), std::string::npos) << result.err;
  EXPECT_EQ(readText(parent_ / "walk"), "a file");
  EXPECT_EQ(listFolder(parent_), std::vector<std::string>{"walk"});
}

class ExportSignal : public ExportCli, public ::testing::WithParamInterface<int> {};

TEST_P(ExportSignal, AnInterruptRemovesTheTemporaryFolderAndEndsWithTheSignal) {
  const int signal = GetParam();
  // A long walk, signalled once the temporary folder exists. A background job of a
  // non-interactive shell ignores SIGINT and SIGQUIT (gaitscope keeps an ignored signal
  // ignored): env restores their default action first.
  const CommandResult result = runShell(
      "cd " + shellQuote(parent_.string()) + " || exit 9; ulimit -c 0; " +
      "env --default-signal=INT,QUIT " + gaitscopeCommand() +
      " export --set cycles=2000 --out walk & pid=$!; "
      // The cd is its own command: in `cd P && cmd &` it would only apply to the background
      // job, `ls` would look at the test's folder and the signal would come after a fixed
      // 0.2 s, before the handlers on a slow (sanitized) build.
      "n=0; while [ -z \"$(ls -A)\" ] && [ $n -lt 6000 ]; do sleep 0.01; n=$((n+1)); done; "
      "sleep 0.2; kill -" +
      std::to_string(signal) + " $pid; wait $pid");
  EXPECT_EQ(result.exitCode, 128 + signal) << result.err;
  EXPECT_NE(result.err.find("the unfinished output was removed"), std::string::npos) << result.err;
  EXPECT_TRUE(listFolder(parent_).empty());
}

INSTANTIATE_TEST_SUITE_P(Signals, ExportSignal, ::testing::Values(SIGINT, SIGTERM, SIGHUP, SIGQUIT),
                         [](const auto& info) { return std::string(sigabbrev_np(info.param)); });

TEST_F(ExportCli, ALinkToAFolderIsKeptAndTheFolderReplaced) {
  fs::create_directory(parent_ / "real");
  { std::ofstream(parent_ / "real" / "old.txt") << "old"; }
  fs::create_symlink("real", parent_ / "walk");
  const CommandResult result = exportTo("walk", std::string(kSmall) + " --force");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_TRUE(fs::is_symlink(parent_ / "walk"));
  EXPECT_FALSE(fs::exists(parent_ / "real" / "old.txt"));
  EXPECT_TRUE(fs::is_regular_file(parent_ / "real" / "gait.pvd"));
  EXPECT_EQ(listFolder(parent_), (std::vector<std::string>{"real", "walk"}));
}

TEST_F(ExportCli, ReferenceNamesTheClassOfTheNormalisedCycle) {
  const NormativeReference shipped = loadDefaultNormativeReference();
  for (const char* name : {"very_slow", "fast"}) {
    // The default walk: complete strides, so every cell of the table is a number.
    const CommandResult result = exportTo(name, std::string("--reference ") + name);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const Table cycle = parseCsv(readText(parent_ / name / "normalised_cycle.csv"));
    const NormativeClass* cls = shipped.find(name);
    ASSERT_NE(cls, nullptr);
    // 0 % and 100 % are samples of the data itself (no interpolation).
    const auto& knee = cls->curve(NormativeQuantity::KneeFlexion);
    const std::size_t mean = cycle.column("reference_knee_mean_deg");
    const std::size_t sd = cycle.column("reference_knee_sd_deg");
    ASSERT_EQ(cycle.rows.size(), 101u);
    EXPECT_EQ(cycle.rows.front()[mean], knee.meanDeg.front()) << name;
    EXPECT_EQ(cycle.rows.back()[mean], knee.meanDeg.back()) << name;
    EXPECT_EQ(cycle.rows.front()[sd], knee.sdDeg.front()) << name;
    const std::string quotedClass = std::string("\"") + name + "\" class";
    EXPECT_NE(readText(parent_ / name / "README.txt").find(quotedClass), std::string::npos) << name;
  }
}

TEST_F(ExportCli, AnUnknownReferenceClassExitsTwoListingTheClassesAndWritesNothing) {
  const CommandResult result = exportTo("walk", std::string(kSmall) + " --reference quick");
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("--reference 'quick'"), std::string::npos) << result.err;
  std::string classes;
  for (const std::string& name : loadDefaultNormativeReference().classNames())
    classes += (classes.empty() ? "" : ", ") + name;
  EXPECT_NE(result.err.find("(allowed: " + classes + ")"), std::string::npos) << result.err;
  EXPECT_TRUE(listFolder(parent_).empty());
}

TEST_F(ExportCli, ProgressBarIsDrawnOnATerminalOnly) {
  if (runShell("command -v script").exitCode != 0) {
    GTEST_SKIP() << "'script' (bsdutils, installed by scripts/setup; it runs the export on a "
                    "pseudo-terminal) is missing";
  }
  const fs::path log = parent_ / "tty.log";
  const auto onTerminal = [&](const std::string& flags) {
    const std::string command = "cd " + shellQuote(parent_.string()) + " && " + gaitscopeCommand() +
                                " export --set cycles=1 " + flags;
    return runShell("script -q -e -c " + shellQuote(command) + " " + shellQuote(log.string()));
  };
  ASSERT_EQ(onTerminal("--out walk").exitCode, 0);
  std::string transcript = readText(log);
  EXPECT_NE(transcript.find("\rexport ["), std::string::npos) << transcript;
  EXPECT_NE(transcript.find("100%"), std::string::npos) << transcript;

  ASSERT_EQ(onTerminal("--out quiet --quiet").exitCode, 0);
  transcript = readText(log);
  EXPECT_EQ(transcript.find("export ["), std::string::npos) << transcript;
}

TEST_F(ExportCli, AnExtendedWalkExportsEveryFrameWithItsStanceColumns) {
  const CommandResult result = exportTo("extended", "--set model=extended --set cycles=2 --quiet");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  GaitParameters parameters;
  parameters.model = "extended";
  parameters.cycles = 2;
  const auto frames = static_cast<std::size_t>(expectedFrameCount(GaitModel(parameters)));
  EXPECT_EQ(listFolder(parent_ / "extended" / "frames").size(), frames);
  const std::string angles = readText(parent_ / "extended" / "angles.csv");
  EXPECT_EQ(angles.substr(0, angles.find('\n')), csvHeader());
  EXPECT_NE(readText(parent_ / "extended" / "normalised_cycle.csv").find("100,"),
            std::string::npos);
}
