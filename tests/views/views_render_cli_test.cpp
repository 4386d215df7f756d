// `gaitscope render` as a user runs it: PNGs of the requested size (read back with
// vtkPNGReader), numbered sequences, and clear exit-2 errors that leave no file behind.
// Rendering cases need an X display (run under xvfb-run, as scripts/test does).
#include <sys/wait.h>

#include <algorithm>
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
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(file("seq")))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  // The default walk has 325 frames (0..324): three-digit numbers.
  EXPECT_EQ(names, (std::vector<std::string>{"frame_000.png", "frame_010.png", "frame_020.png"}));
  for (const auto& name : names)
    EXPECT_EQ(pngSize(file("seq") / name), std::make_pair(160, 120));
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

} // namespace
} // namespace gaitscope::testing
