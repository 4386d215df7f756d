// open_in_paraview.py runs in ParaView's Python and produces a screenshot. ParaView is an
// optional tool: the test runs when GAITSCOPE_PARAVIEW_PYTHONPATH names a folder holding
// paraview/simple.py (e.g. an unpacked python3-paraview .deb, see docs/export.md) or when
// pvpython is on PATH, and is skipped with the reason otherwise.
#include <algorithm>
#include <cstdlib>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include "export_test_support.h"
#include "paraview_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace fs = std::filesystem;
using namespace gaitscope::exporttest;

using gaitscope::testing::paraviewDisplay;
using gaitscope::testing::paraviewPython;

TEST(ExportParaView, OpenInParaViewScriptRunsHeadlessAndSavesTheLayout) {
  std::string why;
  const std::string python = paraviewPython(why);
  if (python.empty()) {
    GTEST_SKIP() << why;
  }
  std::string display;
  if (!paraviewDisplay(display, why)) {
    GTEST_SKIP() << why;
  }
  const ExportedWalk& walk = exportedWalk();
  const fs::path screenshot = walk.folder.parent_path() / "paraview.png";
  // Run from another folder: the script must find its files next to itself.
  const CommandResult result = runShell("cd / && " + display + python + " " +
                                        shellQuote((walk.folder / "open_in_paraview.py").string()) +
                                        " --screenshot " + shellQuote(screenshot.string()));
  ASSERT_EQ(result.exitCode, 0) << result.out << result.err;
  EXPECT_NE(result.out.find(std::to_string(walk.frames.size()) + " time steps"), std::string::npos)
      << result.out;

  ASSERT_TRUE(fs::is_regular_file(screenshot));
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(screenshot.string().c_str());
  reader->Update();
  int dimensions[3];
  reader->GetOutput()->GetDimensions(dimensions);
  EXPECT_EQ(dimensions[0], 1200);
  EXPECT_EQ(dimensions[1], 700);
  // Not a blank image: the figure, the field and the chart make many distinct colours.
  auto* pixels =
      vtkUnsignedCharArray::SafeDownCast(reader->GetOutput()->GetPointData()->GetScalars());
  ASSERT_NE(pixels, nullptr);
  std::set<long> colours;
  const int components = pixels->GetNumberOfComponents();
  for (vtkIdType i = 0; i < pixels->GetNumberOfTuples() && colours.size() < 500; i += 7) {
    long colour = 0;
    for (int c = 0; c < std::min(components, 3); ++c) {
      colour = colour * 256 + pixels->GetValue(i * components + c);
    }
    colours.insert(colour);
  }
  EXPECT_GE(colours.size(), 100u);
}
