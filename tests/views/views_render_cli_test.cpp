// `gaitscope render` as a user runs it: PNGs of the requested size (read back with
// vtkPNGReader), numbered sequences, and clear exit-2 errors that leave no file behind.
// Rendering cases need an X display (run under xvfb-run, as scripts/test does).
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include "cli_support.h"
#include "gaitscope_views/offscreen.h"
#include "gaitscope_views/view_registry.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

namespace fs = std::filesystem;

class RenderCli : public CliTest {
protected:
  void requireDisplay() {
    std::string why;
    ASSERT_TRUE(views::displayAvailable(&why))
        << "render tests need an X display (" << why
        << "); run under xvfb-run -a -s \"-screen 0 1280x1024x24\"";
  }
  /// Width and height of a PNG, (0, 0) when it cannot be read.
  static std::pair<int, int> pngSize(const fs::path& path) {
    vtkNew<vtkPNGReader> reader;
    if (!reader->CanReadFile(path.string().c_str()))
      return {0, 0};
    reader->SetFileName(path.string().c_str());
    reader->Update();
    int dims[3];
    reader->GetOutput()->GetDimensions(dims);
    return {dims[0], dims[1]};
  }
  /// Nothing at all was written into the test folder (no target, no temporary file).
  void expectNoOutputFiles() const {
    for (const auto& entry : fs::directory_iterator(directory())) {
      const std::string name = entry.path().filename().string();
      EXPECT_TRUE(name == ".stdout" || name == ".stderr") << "unexpected file " << name;
    }
  }
  void expectUsageError(const std::vector<std::string>& args,
                        const std::vector<std::string>& mentions) {
    const CommandResult result = run(args);
    EXPECT_EQ(result.exitCode, 2) << result.err;
    for (const std::string& text : mentions)
      EXPECT_NE(result.err.find(text), std::string::npos) << result.err;
    expectNoOutputFiles();
  }
};

TEST_F(RenderCli, WritesAPngOfTheRequestedSizeForEveryView) {
  requireDisplay();
  for (const std::string view : {"skeleton", "chart", "detj", "workspace", "dashboard"}) {
    const std::string name = view + ".png";
    const CommandResult result =
        run({"render", "--view", view, "--size", "320x240", "--frame", "30", "--out", name});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.err.find(name), std::string::npos) << "says where it wrote";
    EXPECT_EQ(pngSize(file(name)), std::make_pair(320, 240)) << view;
  }
}

TEST_F(RenderCli, DefaultIsTheDashboardAtTheFirstSingularWalkingFrame) {
  requireDisplay();
  const CommandResult result =
      run({"render", "--out", "demo.png", "--size", "640x360", "--mode", "stick"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("dashboard"), std::string::npos) << result.err;
  EXPECT_EQ(pngSize(file("demo.png")), std::make_pair(640, 360));
}

TEST_F(RenderCli, FramesWritesANumberedSequence) {
  requireDisplay();
  const CommandResult result = run({"render", "--view", "skeleton", "--size", "160x120", "--frames",
                                    "0:20:10", "--out", "seq/"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::vector<std::string> names = listFolder(file("seq"));
  // The default walk has 325 frames (0..324): three-digit numbers.
  EXPECT_EQ(names, (std::vector<std::string>{"frame_000.png", "frame_010.png", "frame_020.png"}));
  for (const auto& name : names)
    EXPECT_EQ(pngSize(file("seq") / name), std::make_pair(160, 120));
}

// render's help lists the views and modes of the code's own tables (the view registry, the
// display modes), not a copy of them.
TEST_F(RenderCli, HelpListsTheRegisteredViewsAndModes) {
  const CommandResult help = run({"render", "--help"});
  ASSERT_EQ(help.exitCode, 0) << help.err;
  for (const std::string& text :
       {views::allowedViewKinds() + " (default " + views::toString(views::ViewKind::Dashboard) +
            ")",
        "Skeleton display mode: " + views::allowedDisplayModes() + " (default full)",
        "Normative mode of --view " + views::normativeViewNames() + ":"})
    EXPECT_NE(help.out.find(text), std::string::npos) << text << " not in:\n" << help.out;
}

TEST_F(RenderCli, BadViewModeAndSizeAreUsageErrors) {
  expectUsageError({"render", "--view", "side", "--out", "x.png"},
                   {"--view", "'side'", "dashboard|skeleton|chart|detj|workspace"});
  expectUsageError({"render", "--mode", "wire", "--out", "x.png"},
                   {"--mode", "'wire'", "full|stick|legs"});
  for (const std::string size : {"10x10", "640", "axb", "640x0", "99999x480"})
    expectUsageError({"render", "--size", size, "--out", "x.png"},
                     {"--size", "'" + size + "'", "64..4096"});
}

TEST_F(RenderCli, BadFrameValuesAreUsageErrorsNamingTheRange) {
  for (const std::string frame : {"-1", "325", "abc", "1.5"})
    expectUsageError({"render", "--frame", frame, "--out", "x.png"},
                     {"--frame", "'" + frame + "'", "0..324"});
  expectUsageError({"render", "--cycle-percent", "120", "--out", "x.png"},
                   {"--cycle-percent", "0 to 100"});
  expectUsageError({"render", "--frames", "20:10:1", "--out", "seq/"},
                   {"--frames", "'20:10:1'", "A:B:STEP"});
  expectUsageError({"render", "--frames", "0:400:10", "--out", "seq/"}, {"--frames", "0..324"});
  expectUsageError({"render", "--frames", "0:10:0", "--out", "seq/"}, {"--frames", "STEP >= 1"});
  expectUsageError({"render", "--frames", "0:10:5", "--frame", "3", "--out", "seq/"},
                   {"--frames", "--frame"});
}

TEST_F(RenderCli, BadOutputNamesAreUsageErrors) {
  expectUsageError({"render", "--out", "picture.jpg"}, {"--out", "'picture.jpg'", ".png"});
  expectUsageError({"render", "--out", "missing/x.png"}, {"--out", "does not exist"});
}

TEST_F(RenderCli, WithoutADisplayItSaysHowToRunIt) {
  const std::string command = "cd '" + directory().string() + "' && env -u DISPLAY '" +
                              GAITSCOPE_EXE + "' render --out x.png >.stdout 2>.stderr";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string err = readText(file(".stderr"));
  EXPECT_NE(err.find("needs an X display"), std::string::npos) << err;
  EXPECT_NE(err.find("xvfb-run"), std::string::npos) << err;
  expectNoOutputFiles();
}

TEST_F(RenderCli, AnExistingTargetIsLeftAloneByAFailedRun) {
  writeText(file("keep.png"), "old");
  const CommandResult result = run({"render", "--frame", "9999", "--out", "keep.png"});
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_EQ(readText(file("keep.png")), "old");
}

TEST_F(RenderCli, FramesRefusesAPngNameAFileAndANonEmptyFolderUnlessForced) {
  requireDisplay();
  const std::vector<std::string> frames = {"render",  "--view",   "skeleton", "--size",
                                           "160x120", "--frames", "0:20:10",  "--out"};
  const auto with = [&](std::vector<std::string> tail) {
    std::vector<std::string> args = frames;
    args.insert(args.end(), tail.begin(), tail.end());
    return run(args);
  };
  // A new name that looks like a picture is a forgotten --frames, not a folder to create.
  CommandResult result = with({"x.png"});
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_NE(result.err.find("not a .png file"), std::string::npos) << result.err;
  EXPECT_EQ(listFiles(), std::vector<std::string>{});

  writeText(file("picture.png"), "mine");
  result = with({"picture.png", "--force"}); // a file is never replaced by a folder
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_EQ(readText(file("picture.png")), "mine");

  std::filesystem::create_directory(file("seq"));
  writeText(file("seq/keep.txt"), "mine");
  result = with({"seq/"});
  EXPECT_EQ(result.exitCode, 2) << result.err;
  EXPECT_NE(result.err.find("not empty; pass --force"), std::string::npos) << result.err;
  EXPECT_EQ(readText(file("seq/keep.txt")), "mine");

  result = with({"seq/", "--force"}); // replaced whole: no old file mixed with new frames
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const std::vector<std::string> names = listFolder(file("seq"));
  EXPECT_EQ(names, (std::vector<std::string>{"frame_000.png", "frame_010.png", "frame_020.png"}));
  EXPECT_EQ(listFiles(), (std::vector<std::string>{"picture.png", "seq"})); // no temporaries

  std::filesystem::create_directory(file("empty"));
  EXPECT_EQ(with({"empty"}).exitCode, 0);
  EXPECT_EQ(pngSize(file("empty/frame_020.png")), std::make_pair(160, 120));
}

TEST_F(RenderCli, APngFollowsTheOutputRules) {
  requireDisplay();
  const std::vector<std::string> small = {"render", "--view", "chart", "--size", "96x64", "--out"};
  const auto to = [&](const std::string& out) {
    std::vector<std::string> args = small;
    args.push_back(out);
    return run(args);
  };
  // A link is followed and kept.
  std::filesystem::create_directory(file("real"));
  writeText(file("real/picture.png"), "old");
  std::filesystem::create_symlink("real/picture.png", file("link.png"));
  ASSERT_EQ(to("link.png").exitCode, 0);
  EXPECT_TRUE(std::filesystem::is_symlink(file("link.png")));
  EXPECT_EQ(pngSize(file("real/picture.png")), std::make_pair(96, 64));
  EXPECT_EQ(listFiles(), (std::vector<std::string>{"link.png", "real"}));

  // A FIFO (named like a PNG) is streamed to its reader and stays a FIFO.
  const CommandResult fifo =
      runScript("mkfifo live.png || exit 9\n"
                "head -c 8 live.png > signature & reader=$!\n"
                "\"$GAITSCOPE\" render --view chart --size 96x64 --out live.png\n"
                "wait $reader");
  EXPECT_EQ(fifo.exitCode, 0) << fifo.err;
  EXPECT_EQ(readText(file("signature")), "\x89PNG\r\n\x1a\n");
  struct stat status {};
  ASSERT_EQ(::lstat(file("live.png").c_str(), &status), 0);
  EXPECT_TRUE(S_ISFIFO(status.st_mode));

  // A folder VTK cannot write into: one gaitscope line with the path and the OS reason.
  const CommandResult refused = to("/proc/gaitscope-test.png");
  EXPECT_EQ(refused.exitCode, 3) << refused.err;
  EXPECT_EQ(splitLines(refused.err).size(), 1u) << refused.err;
  EXPECT_EQ(refused.err.rfind("gaitscope: --out '/proc/gaitscope-test.png': ", 0), 0u)
      << refused.err;
  EXPECT_NE(refused.err.find("No such file or directory"), std::string::npos) << refused.err;
  for (const char* noise : {"ERR|", "disk space", "vtk", "0x"})
    EXPECT_EQ(refused.err.find(noise), std::string::npos) << noise << " in " << refused.err;

  // A file-size limit: a clean error (SIGXFSZ is ignored), the old file kept.
  writeText(file("keep.png"), "old");
  const CommandResult limited =
      runScript("ulimit -f 1 && \"$GAITSCOPE\" render --view chart --size 400x300 --out keep.png");
  EXPECT_EQ(limited.exitCode, 3) << limited.err;
  EXPECT_NE(limited.err.find("File too large"), std::string::npos) << limited.err;
  EXPECT_EQ(readText(file("keep.png")), "old");
}

/// Runs `gaitscope args...` in `folder` as a direct child and returns (exit code, max RSS in kB).
std::pair<int, long> runMeasured(const fs::path& folder, const std::vector<std::string>& args) {
  std::string command = "cd '" + folder.string() + "' && exec '" + GAITSCOPE_EXE + "'";
  for (const std::string& arg : args)
    command += " '" + arg + "'";
  command += " >/dev/null 2>&1";
  const char* argv[] = {"/bin/sh", "-c", command.c_str(), nullptr};
  pid_t child = 0;
  if (::posix_spawn(&child, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0)
    return {-1, 0};
  int status = 0;
  struct rusage usage {};
  ::wait4(child, &status, 0, &usage); // the shell execs gaitscope: its own peak
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, usage.ru_maxrss};
}

TEST_F(RenderCli, AnEarlyFrameOfAHugeWalkIsTheSamePictureInTheSameMemory) {
  requireDisplay();
  // The longest walk the configuration allows (10^8 frames) is never computed in full:
  // the picture needs the frames up to the one shown and the cycle the chart plots.
  for (const std::string view : {"skeleton", "chart", "detj", "workspace"}) {
    SCOPED_TRACE(view);
    const auto render = [&](const std::string& cycles, const std::string& out) {
      return runMeasured(directory(), {"render", "--set", "cycles=" + cycles, "--view", view,
                                       "--frame", "60", "--size", "320x240", "--out", out});
    };
    const auto [shortCode, shortRss] = render("3", "short.png");
    const auto [hugeCode, hugeRss] = render("1000000", "huge.png");
    ASSERT_EQ(shortCode, 0);
    ASSERT_EQ(hugeCode, 0);
    EXPECT_EQ(readText(file("huge.png")), readText(file("short.png"))); // identical pixels
    EXPECT_LT(hugeRss, shortRss + 20 * 1024) << "kB: " << shortRss << " vs " << hugeRss;
  }
  // Beyond what render keeps in memory: a usage error naming the limit, before any work.
  fs::remove(file("short.png"));
  fs::remove(file("huge.png"));
  expectUsageError({"render", "--set", "cycles=1000000", "--frame", "2000000", "--out", "x.png"},
                   {"--frame", "'2000000'", "0..999999"});
}

class RenderSignal : public RenderCli, public ::testing::WithParamInterface<int> {};

TEST_P(RenderSignal, AnInterruptDuringASequenceLeavesNothingBehind) {
  requireDisplay();
  const int signal = GetParam();
  const CommandResult result =
      runScript("ulimit -c 0\n"
                "env --default-signal=INT,QUIT \"$GAITSCOPE\" render --view chart --size 96x64 "
                "--frames 0:324:1 --out seq/ &\n"
                "pid=$!; n=0\n"
                "until ls -A | grep -q '^\\.seq\\.tmp-'; do\n"
                "  n=$((n+1)); [ $n -gt 6000 ] && break; sleep 0.01\n"
                "done\n"
                "kill -" +
                std::to_string(signal) + " $pid; wait $pid");
  EXPECT_EQ(result.exitCode, 128 + signal) << result.err;
  EXPECT_EQ(listFiles(), std::vector<std::string>{});
}

INSTANTIATE_TEST_SUITE_P(Signals, RenderSignal, ::testing::Values(SIGINT, SIGTERM, SIGHUP, SIGQUIT),
                         [](const auto& info) { return std::string(sigabbrev_np(info.param)); });

} // namespace
} // namespace gaitscope::testing

namespace gaitscope::testing {
namespace {

class RenderAtlasCli : public CliTest {
protected:
  void SetUp() override {
    CliTest::SetUp();
    const CommandResult made =
        run({"atlas", "--set", "cycles=1", "--sweep", "theta_max_deg=15:30:4", "--sweep",
             "step_length=0.6:0.8:3", "--out", "a", "--quiet"});
    ASSERT_EQ(made.exitCode, 0) << made.err;
  }
  void expectUsageError(const std::vector<std::string>& args, const std::string& mentions) {
    const CommandResult result = run(args);
    EXPECT_EQ(result.exitCode, 2) << result.err;
    EXPECT_NE(result.err.find(mentions), std::string::npos) << result.err;
    EXPECT_FALSE(std::filesystem::exists(file("atlas.png")));
  }
};

TEST_F(RenderAtlasCli, WritesTheHeatMapOfTheRequestedSize) {
  std::string why;
  ASSERT_TRUE(views::displayAvailable(&why)) << why;
  const CommandResult result = run({"render", "--view", "atlas", "--atlas", "a", "--metric",
                                    "speed_m_per_s", "--size", "320x240", "--out", "atlas.png"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("atlas.png"), std::string::npos);
  EXPECT_NE(result.err.find("speed_m_per_s"), std::string::npos);
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(file("atlas.png").c_str());
  reader->Update();
  int dims[3];
  reader->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[0], 320);
  EXPECT_EQ(dims[1], 240);
}

// A one-cell atlas: "1 cell" in what render reports and in the atlas's README.
TEST_F(RenderAtlasCli, AOneCellAtlasIsCountedAsOneCell) {
  std::string why;
  ASSERT_TRUE(views::displayAvailable(&why)) << why;
  const CommandResult made = run({"atlas", "--set", "cycles=1", "--sweep", "theta_max_deg=30:30:1",
                                  "--out", "one", "--quiet"});
  ASSERT_EQ(made.exitCode, 0) << made.err;
  const CommandResult result =
      run({"render", "--view", "atlas", "--atlas", "one", "--size", "320x240", "--out", "one.png"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("(atlas of 1 cell, "), std::string::npos) << result.err;
  EXPECT_NE(readText(file("one/README.txt")).find("1 cell = 1 theta_max_deg"), std::string::npos);
}

TEST_F(RenderAtlasCli, BadAtlasFlagsAreUsageErrorsThatWriteNothing) {
  expectUsageError(
      {"render", "--view", "atlas", "--atlas", "a", "--metric", "slip", "--out", "atlas.png"},
      "available: feasible, completed, passed, frames");
  expectUsageError({"render", "--view", "atlas", "--out", "atlas.png"}, "--atlas DIR");
  expectUsageError({"render", "--view", "atlas", "--atlas", "nowhere", "--out", "atlas.png"},
                   "--atlas 'nowhere': no such folder");
  // A file is not a folder, and a file of the folder names the folder to give.
  expectUsageError(
      {"render", "--view", "atlas", "--atlas", "a/atlas.csv", "--out", "atlas.png"},
      "--atlas 'a/atlas.csv': is a file, not an atlas folder (give the folder that gaitscope "
      "atlas ... --out DIR made)");
  expectUsageError(
      {"render", "--view", "atlas", "--atlas", "a/atlas.vti", "--out", "atlas.png"},
      "is a file, not an atlas folder (give the folder that gaitscope atlas ... --out DIR made: "
      "a)");
  expectUsageError(
      {"render", "--view", "atlas", "--atlas", "a", "--slice", "lean.c1=0", "--out", "atlas.png"},
      "--slice 'lean.c1=0'");
  expectUsageError(
      {"render", "--view", "atlas", "--atlas", "a", "--frame", "3", "--out", "atlas.png"},
      "--frame");
  expectUsageError({"render", "--view", "skeleton", "--atlas", "a", "--out", "atlas.png"},
                   "--view atlas");
  expectUsageError({"render", "--view", "atlas", "--atlas", "a", "--animation", "v.ogv"},
                   "--out FILE.png");
}

TEST_F(RenderCli, EveryViewRendersAnExtendedWalkInDoubleSupportAndInSwing) {
  requireDisplay();
  // Frame 50 is in the first double support (after the start's 45 frames), 90 in a swing;
  // the normative chart scores its strides.
  for (const std::string frame : {"50", "90"}) {
    for (const std::string view : {"skeleton", "chart", "detj", "workspace", "dashboard"}) {
      const std::string name = view + "-" + frame + ".png";
      const CommandResult result = run({"render", "--set", "model=extended", "--view", view,
                                        "--size", "320x240", "--frame", frame, "--out", name});
      ASSERT_EQ(result.exitCode, 0) << result.err;
      EXPECT_EQ(pngSize(file(name)), std::make_pair(320, 240)) << view;
    }
  }
  EXPECT_NE(readText(file("skeleton-50.png")), readText(file("skeleton-90.png")))
      << "the figure moves between double support and swing";
  const CommandResult normative =
      run({"render", "--set", "model=extended", "--view", "chart", "--normative", "--size",
           "320x240", "--out", "normative.png"});
  ASSERT_EQ(normative.exitCode, 0) << normative.err;
  EXPECT_EQ(pngSize(file("normative.png")), std::make_pair(320, 240));
}

} // namespace
} // namespace gaitscope::testing
