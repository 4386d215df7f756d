// open_in_paraview.py runs in ParaView's Python and produces a screenshot. ParaView is an
// optional tool: the test runs when GAITSCOPE_PARAVIEW_PYTHONPATH names a folder holding
// paraview/simple.py (e.g. an unpacked python3-paraview .deb, see docs/export.md) or when
// pvpython is on PATH, and is skipped with the reason otherwise.
#include <unistd.h>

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

namespace fs = std::filesystem;
using namespace gaitscope::exporttest;

namespace {

bool onPath(const std::string& program) {
  return runShell("command -v " + program).exitCode == 0;
}

/// The command prefix that runs a ParaView Python script, or "" with `why` set.
std::string paraviewPython(std::string& why) {
  if (const char* path = std::getenv("GAITSCOPE_PARAVIEW_PYTHONPATH"); path && *path) {
    if (!fs::is_regular_file(fs::path(path) / "paraview" / "simple.py")) {
      why = std::string("GAITSCOPE_PARAVIEW_PYTHONPATH=") + path + " has no paraview/simple.py";
      return {};
    }
    return "env PYTHONPATH=" + shellQuote(path) + " /usr/bin/python3";
  }
  if (onPath("pvpython")) {
    return "pvpython";
  }
  why = "no ParaView Python: set GAITSCOPE_PARAVIEW_PYTHONPATH to the dist-packages folder "
        "of python3-paraview, or put pvpython on PATH (see docs/export.md)";
  return {};
}

} // namespace

TEST(ExportParaView, OpenInParaViewScriptRunsHeadlessAndSavesTheLayout) {
  std::string why;
  const std::string python = paraviewPython(why);
  if (python.empty()) {
    GTEST_SKIP() << why;
  }
  std::string display;
  if (std::getenv("DISPLAY") == nullptr) {
    if (!onPath("xvfb-run")) {
      GTEST_SKIP() << "ParaView needs an X display: no DISPLAY and no xvfb-run";
    }
    // A start number of our own: concurrent `xvfb-run -a` calls all starting at :99 race.
    display = "xvfb-run -a -n " + std::to_string(100 + ::getpid() % 800) +
              " -s '-screen 0 1280x1024x24 -noreset' ";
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
