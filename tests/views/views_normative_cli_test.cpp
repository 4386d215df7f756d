// `gaitscope render --normative` as a user runs it: the chart's PNG is the looked-at
// NormativeChart baseline, the dashboard uses the normative chart, and bad combinations are
// exit-2 errors that write nothing. Needs an X display (xvfb-run, as scripts/test does).
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include "cli_support.h"
#include "gaitscope_views/offscreen.h"
#include "image_compare.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

namespace fs = std::filesystem;

vtkSmartPointer<vtkImageData> readPng(const fs::path& path) {
  vtkNew<vtkPNGReader> reader;
  EXPECT_TRUE(reader->CanReadFile(path.string().c_str())) << path;
  reader->SetFileName(path.string().c_str());
  reader->Update();
  vtkSmartPointer<vtkImageData> image = reader->GetOutput();
  return image;
}

class NormativeRenderCli : public CliTest {
protected:
  void SetUp() override {
    CliTest::SetUp();
    std::string why;
    ASSERT_TRUE(views::displayAvailable(&why))
        << "render tests need an X display (" << why
        << "); run under xvfb-run -a -s \"-screen 0 1280x1024x24\"";
  }
};

TEST_F(NormativeRenderCli, ChartIsTheBaselineEndToEnd) {
  const CommandResult result = run({"render", "--view", "chart", "--normative", "--cycle-percent",
                                    "55", "--size", "480x400", "--out", "normative.png"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_TRUE(matchesBaseline(readPng(file("normative.png")), "NormativeChart"));
  // Named explicitly, the class nearest by speed gives the same picture.
  const CommandResult named =
      run({"render", "--view", "chart", "--normative", "--reference", "free", "--cycle-percent",
           "55", "--size", "480x400", "--out", "free.png"});
  ASSERT_EQ(named.exitCode, 0) << named.err;
  EXPECT_TRUE(matchesBaseline(readPng(file("free.png")), "NormativeChart"));
}

TEST_F(NormativeRenderCli, DashboardUsesTheNormativeChartWhenAsked) {
  for (const char* name : {"plain.png", "normative.png"}) {
    std::vector<std::string> args = {"render",          "--view", "dashboard", "--size", "960x540",
                                     "--cycle-percent", "55",     "--out",     name};
    if (std::string(name) == "normative.png")
      args.push_back("--normative");
    const CommandResult result = run(args);
    ASSERT_EQ(result.exitCode, 0) << result.err;
  }
  // Only the chart's quarter (top right) differs.
  const auto plain = readPng(file("plain.png"));
  const auto normative = readPng(file("normative.png"));
  int changedTopRight = 0, changedElsewhere = 0;
  for (int y = 0; y < 540; y += 2)
    for (int x = 0; x < 960; x += 2) {
      bool differs = false;
      for (int c = 0; c < 3; ++c)
        differs = differs || plain->GetScalarComponentAsDouble(x, y, 0, c) !=
                                 normative->GetScalarComponentAsDouble(x, y, 0, c);
      if (!differs)
        continue;
      // The chart's viewport: x ≥ 0.5, 0.45 ≤ y ≤ 0.93 of the window (y up).
      (x >= 480 && y >= 243 && y <= 503 ? changedTopRight : changedElsewhere) += 1;
    }
  EXPECT_GT(changedTopRight, 1000);
  EXPECT_EQ(changedElsewhere, 0);
}

TEST_F(NormativeRenderCli, BadCombinationsAreUsageErrorsThatWriteNothing) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"render", "--view", "skeleton", "--normative", "--out", "a.png"},
       "--normative: only --view dashboard and --view chart have a normative mode (got --view "
       "'skeleton')"},
      {{"render", "--view", "chart", "--reference", "slow", "--out", "a.png"},
       "--reference 'slow': only used with --normative"},
      {{"render", "--view", "chart", "--normative", "--reference", "brisk", "--out", "a.png"},
       "unknown reference class 'brisk' (allowed: very_slow, slow, free, fast, very_fast)"},
  };
  for (const auto& [args, message] : cases) {
    const CommandResult result = run(args);
    EXPECT_EQ(result.exitCode, 2) << message;
    EXPECT_NE(result.err.find(message), std::string::npos) << result.err;
    EXPECT_EQ(listFiles(), std::vector<std::string>{}) << message;
  }
}

} // namespace
} // namespace gaitscope::testing
