// `gaitscope view` and `gaitscope render --animation` through the real executable. The
// video is checked through its own headers (Ogg pages, Theora identification header, last
// granule position), not by bytes: vtkOggTheoraWriter's output differs run to run.
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include "cli_support.h"
#include "gaitscope_views/offscreen.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

/// What the Theora identification header and the last Ogg page say about a video.
struct TheoraFacts {
  int width = 0, height = 0;
  std::uint32_t rateNumerator = 0, rateDenominator = 0;
  std::int64_t frames = 0;
  int pages = 0;
};

std::uint32_t bigEndian(const std::string& bytes, std::size_t at, int count) {
  std::uint32_t value = 0;
  for (int i = 0; i < count; ++i)
    value = (value << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
  return value;
}

std::optional<TheoraFacts> readTheora(const std::string& file) {
  TheoraFacts facts;
  const std::size_t id = file.find("\x80theora");
  if (file.compare(0, 4, "OggS") != 0 || id == std::string::npos || id + 42 > file.size())
    return std::nullopt;
  // Theora spec 6.2: PICW/PICH (24 bits) at 14/17, FRN/FRD (32 bits) at 22/26, KFGSHIFT in
  // the 5 bits after the 6-bit quality at byte 40.
  facts.width = static_cast<int>(bigEndian(file, id + 14, 3));
  facts.height = static_cast<int>(bigEndian(file, id + 17, 3));
  facts.rateNumerator = bigEndian(file, id + 22, 4);
  facts.rateDenominator = bigEndian(file, id + 26, 4);
  const int shift = ((static_cast<unsigned char>(file[id + 40]) & 0x3) << 3) |
                    (static_cast<unsigned char>(file[id + 41]) >> 5);
  const int revision = static_cast<unsigned char>(file[id + 9]);
  // The last page's granule position: keyframe number << shift | frames since it. From
  // bitstream 3.2.1 on it counts frames from 1, so it is the number of frames.
  std::int64_t granule = -1;
  for (std::size_t at = file.find("OggS"); at != std::string::npos;
       at = file.find("OggS", at + 4)) {
    if (at + 14 > file.size())
      break;
    ++facts.pages;
    std::int64_t g = 0;
    for (int i = 7; i >= 0; --i)
      g = (g << 8) | static_cast<unsigned char>(file[at + 6 + static_cast<std::size_t>(i)]);
    if (g >= 0)
      granule = g;
  }
  if (granule < 0)
    return std::nullopt;
  facts.frames =
      (granule >> shift) + (granule & ((std::int64_t{1} << shift) - 1)) + (revision >= 1 ? 0 : 1);
  return facts;
}

class ViewerCli : public CliTest {
protected:
  void requireDisplay() {
    std::string why;
    ASSERT_TRUE(views::displayAvailable(&why))
        << "needs an X display (" << why
        << "); run under xvfb-run -a -s \"-screen 0 1280x1024x24\"";
  }
  void expectUsageError(const std::vector<std::string>& args, const std::string& mentions) {
    const CommandResult result = run(args);
    EXPECT_EQ(result.exitCode, 2) << result.err;
    EXPECT_NE(result.err.find(mentions), std::string::npos) << result.err;
    EXPECT_TRUE(listFiles().empty()) << "a failed command left files behind";
  }
};

TEST_F(ViewerCli, ViewWithoutADisplayExitsTwoAndSaysSo) {
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display ? display : "";
  ::unsetenv("DISPLAY");
  const CommandResult result = run({"view"});
  if (!saved.empty())
    ::setenv("DISPLAY", saved.c_str(), 1);
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("needs a display (DISPLAY is not set)"), std::string::npos)
      << result.err;
}

TEST_F(ViewerCli, ViewChecksItsFlagsAndConfiguration) {
  expectUsageError({"view", "--size", "100x100"}, "--size '100x100'");
  expectUsageError({"view", "--set", "theta_max_deg=200"}, "theta_max_deg");
  expectUsageError({"view", "--cycles", "0"}, "--cycles 0");
  expectUsageError({"view", "--cycles", "two"}, "--cycles");
  expectUsageError({"view", "--cycles", "2000000"}, "cycles");
}

TEST_F(ViewerCli, ViewWalksOnByDefaultAndCyclesBoundsIt) {
  requireDisplay();
  CommandResult result = run({"view", "--size", "640x480", "--exit-after", "0.3"});
  EXPECT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("walking on until you quit (the last 10 cycles are kept"),
            std::string::npos)
      << result.err;
  // --cycles N, or an explicit --set cycles=N: the configured walk, which stops.
  result = run({"view", "--size", "640x480", "--cycles", "2", "--exit-after", "0.3"});
  EXPECT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("2 cycles, 217 frames"), std::string::npos) << result.err;
  result = run({"view", "--size", "640x480", "--set", "cycles=1", "--exit-after", "0.3"});
  EXPECT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("1 cycle, 109 frames"), std::string::npos) << result.err;
}

TEST_F(ViewerCli, ViewWithAnAtlasStartsFromItsBaseAndChecksItsFlags) {
  const CommandResult made =
      run({"atlas", "--set", "cycles=1", "--sweep", "theta_max_deg=20:30:3", "--out", "a", "-q"});
  ASSERT_EQ(made.exitCode, 0) << made.err;
  const auto refused = [&](const std::vector<std::string>& args, const std::string& mentions) {
    const CommandResult result = run(args);
    EXPECT_EQ(result.exitCode, 2) << result.err;
    EXPECT_NE(result.err.find(mentions), std::string::npos) << result.err;
    EXPECT_EQ(listFiles(), std::vector<std::string>{"a"}) << "nothing but the atlas";
  };
  refused({"view", "--atlas", "nowhere"}, "--atlas 'nowhere'");
  refused({"view", "--atlas", "a/README.txt"}, "is a file, not an atlas folder");
  refused({"view", "--metric", "frames"}, "--metric and --slice go with --atlas");
  refused({"view", "--atlas", "a", "--metric", "slip"}, "--metric 'slip'");
  refused({"view", "--atlas", "a", "--slice", "lean.c1=0"}, "--slice 'lean.c1=0'");
  requireDisplay();
  // No CONFIG: the atlas's base, walking on; with --set cycles: that walk (3 cycles).
  CommandResult result = run({"view", "--atlas", "a", "--size", "800x480", "--exit-after", "0.3"});
  EXPECT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("walking on until you quit"), std::string::npos) << result.err;
  result = run(
      {"view", "--atlas", "a", "--set", "cycles=3", "--size", "800x480", "--exit-after", "0.3"});
  EXPECT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("3 cycles, 325 frames"), std::string::npos) << result.err;
}

TEST_F(ViewerCli, AnimationWritesAnOggTheoraVideoAtTheWalksFrameRate) {
  requireDisplay();
  // Frames 0, 3, …, 30 of a walk with dt = 0.01 s: 11 frames, shown 0.03 s apart.
  const CommandResult result = run({"render", "--animation", "walk.ogv", "--view", "skeleton",
                                    "--size", "160x120", "--frames", "0:30:3"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(listFiles(), std::vector<std::string>{"walk.ogv"}); // no temporary left
  const auto facts = readTheora(readText(file("walk.ogv")));
  ASSERT_TRUE(facts.has_value()) << "not an Ogg Theora file";
  EXPECT_EQ(facts->width, 160);
  EXPECT_EQ(facts->height, 120);
  EXPECT_EQ(facts->rateNumerator, 33u); // round(1 / (0.01 s × 3))
  EXPECT_EQ(facts->rateDenominator, 1u);
  EXPECT_EQ(facts->frames, 11);
  EXPECT_GE(facts->pages, 3); // identification, comment/setup, video
}

TEST_F(ViewerCli, AnimationWritesANumberedPngSequence) {
  requireDisplay();
  const CommandResult result = run({"render", "--animation", "seq/", "--view", "chart", "--size",
                                    "160x120", "--frames", "10:30:5"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(listFiles(), std::vector<std::string>{"seq"});
  for (int n = 0; n < 5; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, "seq/frame_%05d.png", n);
    ASSERT_TRUE(std::filesystem::exists(file(name))) << name;
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName(file(name).string().c_str());
    reader->Update();
    int size[3];
    reader->GetOutput()->GetDimensions(size);
    EXPECT_EQ(size[0], 160);
    EXPECT_EQ(size[1], 120);
  }
  EXPECT_FALSE(std::filesystem::exists(file("seq/frame_00005.png")));
}

TEST_F(ViewerCli, AnimationRejectsBadValuesWithoutWritingAnything) {
  expectUsageError({"render", "--animation", "walk.mp4"}, "--animation 'walk.mp4': expected");
  expectUsageError({"render", "--animation", "walk.ogv", "--out", "x.png"},
                   "cannot be combined with --out");
  expectUsageError({"render", "--animation", "walk.ogv", "--frame", "3"}, "--frames A:B:STEP");
  expectUsageError({"render", "--animation", "missing/walk.ogv"}, "'missing' does not exist");
  expectUsageError({"render", "--animation", "walk.ogv", "--frames", "0:999:1"}, "0..324");
  expectUsageError({"render", "--animation", "walk.ogv", "--view", "side"}, "--view 'side'");
  expectUsageError({"render"}, "--animation FILE.ogv|DIR/ is required");
  std::filesystem::create_directory(file("full"));
  writeText(file("full/keep.txt"), "mine");
  const CommandResult result = run({"render", "--animation", "full/"});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("not empty"), std::string::npos) << result.err;
  EXPECT_EQ(readText(file("full/keep.txt")), "mine");
}

TEST_F(ViewerCli, AnimationFolderIsReplacedWholeOnlyWithForce) {
  requireDisplay();
  std::filesystem::create_directory(file("full"));
  writeText(file("full/keep.txt"), "mine");
  const CommandResult result = run({"render", "--animation", "full/", "--view", "chart", "--size",
                                    "96x64", "--frames", "0:10:5", "--force"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_FALSE(std::filesystem::exists(file("full/keep.txt")));
  EXPECT_TRUE(std::filesystem::exists(file("full/frame_00002.png")));
  EXPECT_EQ(listFiles(), std::vector<std::string>{"full"});
}

TEST_F(ViewerCli, AVideoWriteFailureIsReportedThoughTheVideoWriterDoesNotCheckIt) {
  requireDisplay();
  // vtkOggTheoraWriter ignores its own fwrite errors: its bytes go through a checked pipe. A
  // full disk is a link to /dev/full (a device: written in place, every write fails with
  // ENOSPC). Not `ulimit -f`, which would fail the writes of every library in the process
  // (Mesa's shader cache...), not only the video's; a limited CSV and PNG keep the old file
  // (cli_output_test, views_render_cli_test) through the same OutputFile.
  std::filesystem::create_symlink("/dev/full", file("walk.ogv"));
  const CommandResult result = run({"render", "--animation", "walk.ogv", "--view", "chart",
                                    "--size", "160x120", "--frames", "0:60:1"});
  EXPECT_EQ(result.exitCode, 3) << result.err;
  EXPECT_NE(result.err.find("--animation 'walk.ogv': cannot write: No space left on device"),
            std::string::npos)
      << result.err;
  EXPECT_TRUE(std::filesystem::is_symlink(file("walk.ogv"))); // the link is kept
  EXPECT_EQ(std::filesystem::read_symlink(file("walk.ogv")), "/dev/full");
  EXPECT_EQ(listFiles(), std::vector<std::string>{"walk.ogv"}); // no temporary left
}

class AnimationSignal : public ViewerCli, public ::testing::WithParamInterface<int> {};

TEST_P(AnimationSignal, AnInterruptRemovesTheUnfinishedVideo) {
  requireDisplay();
  const int signal = GetParam();
  writeText(file("walk.ogv"), "old");
  const CommandResult result = runScript(
      "ulimit -c 0\n"
      "env --default-signal=INT,QUIT \"$GAITSCOPE\" render --animation walk.ogv --view chart "
      "--size 160x120 &\n"
      "pid=$!; n=0\n"
      "until ls -A | grep -q '^\\.walk\\.ogv\\.tmp-'; do\n"
      "  n=$((n+1)); [ $n -gt 6000 ] && break; sleep 0.01\n"
      "done\n"
      "kill -" +
      std::to_string(signal) + " $pid; wait $pid");
  EXPECT_EQ(result.exitCode, 128 + signal) << result.err;
  EXPECT_EQ(readText(file("walk.ogv")), "old");
  EXPECT_EQ(listFiles(), std::vector<std::string>{"walk.ogv"});
}

INSTANTIATE_TEST_SUITE_P(Signals, AnimationSignal,
                         ::testing::Values(SIGINT, SIGTERM, SIGHUP, SIGQUIT),
                         [](const auto& info) { return std::string(sigabbrev_np(info.param)); });

} // namespace
} // namespace gaitscope::testing
