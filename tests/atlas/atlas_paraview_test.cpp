// The atlas's open_in_paraview.py runs in ParaView's Python and saves a screenshot. ParaView
// is an optional tool (as for the export's script, docs/export.md): the test runs when
// GAITSCOPE_PARAVIEW_PYTHONPATH names a folder holding paraview/simple.py or pvpython is on
// PATH, and is skipped with the reason otherwise. Without ParaView, the script must still
// be valid Python (checked with the system python3).
#include <fstream>

#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include "atlas_test_support.h"
#include "gaitscope_atlas/atlas.h"
#include "paraview_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace fs = std::filesystem;
using namespace gaitscope;
using namespace gaitscope::atlastest;
using gaitscope::testing::onPath;
using gaitscope::testing::paraviewDisplay;
using gaitscope::testing::paraviewPython;

namespace {

class AtlasParaView : public ::testing::Test {
protected:
  void SetUp() override {
    parent_ = makeScratchFolder("paraview");
    const std::vector<std::string> sweeps = {"theta_max_deg=15:30:4", "step_length=0.6:0.8:3"};
    GaitParameters base;
    base.cycles = 1;
    folder_ = views::writeAtlas(AtlasGrid(base, parseSweeps(sweeps)), parent_ / "atlas").folder;
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(parent_, ignored);
  }
  fs::path parent_, folder_;
};

} // namespace

TEST_F(AtlasParaView, TheScriptIsValidPython) {
  if (!onPath("python3"))
    GTEST_SKIP() << "python3 is not installed";
  const CommandResult result = runShell(
      "python3 -c \"import ast, sys; ast.parse(open(sys.argv[1], encoding='utf-8').read())\" " +
      shellQuote((folder_ / "open_in_paraview.py").string()));
  EXPECT_EQ(result.exitCode, 0) << result.err;
  const std::string script = readText(folder_ / "open_in_paraview.py");
  EXPECT_NE(script.find("KEYS = [\"theta_max_deg\", \"step_length\"]"), std::string::npos);
  EXPECT_NE(script.find("\"legs.right.singular_time_per_cycle_s\": \"s\""), std::string::npos);
}

TEST_F(AtlasParaView, TheScriptRunsHeadlessAndSavesAScreenshot) {
  std::string why;
  const std::string python = paraviewPython(why);
  if (python.empty())
    GTEST_SKIP() << why;
  std::string display;
  if (!paraviewDisplay(display, why))
    GTEST_SKIP() << why;
  const fs::path screenshot = parent_ / "atlas.png";
  const CommandResult result = runShell("cd / && " + display + python + " " +
                                        shellQuote((folder_ / "open_in_paraview.py").string()) +
                                        " --screenshot " + shellQuote(screenshot.string()));
  ASSERT_EQ(result.exitCode, 0) << result.out << result.err;
  EXPECT_NE(result.out.find("12 cells over theta_max_deg x step_length"), std::string::npos)
      << result.out;
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(screenshot.c_str());
  reader->Update();
  int dimensions[3];
  reader->GetOutput()->GetDimensions(dimensions);
  EXPECT_EQ(dimensions[0], 1000);
  EXPECT_EQ(dimensions[1], 700);
}

// 4 to 6 keys: ParaView opens atlas.pvd as one data set whose time steps are the 4th key's
// values, each time step one multiblock of the 5th and 6th keys' blocks holding every cell of
// that 4th value; the script draws it.
TEST(AtlasParaViewBlocks, SixKeysOpenAsOneDataSetWithTheFourthKeyAsTime) {
  std::string why;
  const std::string python = paraviewPython(why);
  if (python.empty())
    GTEST_SKIP() << why;
  std::string display;
  if (!paraviewDisplay(display, why))
    GTEST_SKIP() << why;
  const fs::path parent = makeScratchFolder("paraview-blocks");
  GaitParameters base;
  base.cycles = 1;
  const std::vector<std::string> sweeps = {
      "theta_max_deg=15:30:3", "step_length=0.6:0.8:3",         "lean.c1=-60:0:2",
      "lean.c2=-800:-200:3",   "singular_threshold=0.05:0.3:2", "dt=0.01:0.02:2"};
  const AtlasGrid grid(base, parseSweeps(sweeps));
  const fs::path folder = views::writeAtlas(grid, parent / "atlas").folder;
  const fs::path check = parent / "check_pvd.py";
  std::ofstream(check) << R"PY(import inspect, sys
inspect.getargspec = getattr(inspect, "getargspec", inspect.getfullargspec)
from paraview.simple import OpenDataFile
from paraview import servermanager
reader = OpenDataFile(sys.argv[1])
for time in reader.TimestepValues:
    reader.UpdatePipeline(time)
    data = servermanager.Fetch(reader)
    print("time %r: %s of %d blocks, %d points" % (time, data.GetClassName(),
          data.GetNumberOfBlocks(), data.GetNumberOfPoints()))
)PY";
  const CommandResult opened =
      runShell("cd / && " + display + python + " " + shellQuote(check.string()) + " " +
               shellQuote((folder / "atlas.pvd").string()));
  ASSERT_EQ(opened.exitCode, 0) << opened.out << opened.err;
  // 3 x 3 x 2 points per block, 2 x 2 blocks (keys 5 and 6) per value of lean.c2.
  EXPECT_EQ(opened.out, "time -800.0: vtkMultiBlockDataSet of 4 blocks, 72 points\n"
                        "time -500.0: vtkMultiBlockDataSet of 4 blocks, 72 points\n"
                        "time -200.0: vtkMultiBlockDataSet of 4 blocks, 72 points\n")
      << opened.err;
  const fs::path screenshot = parent / "atlas.png";
  const CommandResult drawn = runShell("cd / && " + display + python + " " +
                                       shellQuote((folder / "open_in_paraview.py").string()) +
                                       " --screenshot " + shellQuote(screenshot.string()));
  ASSERT_EQ(drawn.exitCode, 0) << drawn.out << drawn.err;
  EXPECT_NE(drawn.out.find("216 cells over theta_max_deg x step_length x lean.c1 x lean.c2 x "
                           "singular_threshold x dt"),
            std::string::npos)
      << drawn.out;
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(screenshot.c_str());
  reader->Update();
  int dimensions[3];
  reader->GetOutput()->GetDimensions(dimensions);
  EXPECT_EQ(dimensions[0], 1000);
  EXPECT_EQ(dimensions[1], 700);
  std::error_code ignored;
  fs::remove_all(parent, ignored);
}
