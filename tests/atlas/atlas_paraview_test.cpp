// The atlas's open_in_paraview.py runs in ParaView's Python and saves a screenshot whose
// pixels are the atlas: a heat map filling the frame, each cell in its place (infeasible
// cells grey, the others in colours that order as their values), value labels under and left
// of the map, a title and a colour bar; for 1-, 2- and 3-key atlases, with --serial, --metric
// and --slice; a 6-key atlas opens as one data set (atlas.pvd) with its 4th key as time.
// ParaView is an optional tool (as for the export's script, docs/export.md):
// the test runs when GAITSCOPE_PARAVIEW_PYTHONPATH names a folder holding paraview/simple.py
// or pvpython is on PATH, and is skipped with the reason otherwise. Without ParaView, the
// script must still be valid Python (checked with the system python3).
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <utility>
#include <vector>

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

constexpr int kWidth = 1000, kHeight = 700; // the script's screenshot

/// An RGB screenshot, origin at the bottom left (as vtkPNGReader gives it).
struct Picture {
  int width = 0, height = 0;
  std::vector<std::array<int, 3>> pixels;
  const std::array<int, 3>& at(int x, int y) const {
    return pixels[static_cast<std::size_t>(y) * width + x];
  }
};

Picture readPicture(const fs::path& path) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  Picture picture;
  int dimensions[3];
  image->GetDimensions(dimensions);
  picture.width = dimensions[0];
  picture.height = dimensions[1];
  const int components = image->GetNumberOfScalarComponents();
  const auto* data = static_cast<const unsigned char*>(image->GetScalarPointer());
  const int green = std::min(1, components - 1), blue = std::min(2, components - 1);
  for (int i = 0; i < picture.width * picture.height; ++i)
    picture.pixels.push_back(
        {data[i * components], data[i * components + green], data[i * components + blue]});
  return picture;
}

bool white(const std::array<int, 3>& c) {
  return c[0] > 245 && c[1] > 245 && c[2] > 245;
}
/// Text, ticks and lines: black or a dark grey (viridis's darkest purple is not).
bool ink(const std::array<int, 3>& c) {
  const int most = std::max({c[0], c[1], c[2]}), least = std::min({c[0], c[1], c[2]});
  return most < 90 && most - least < 30;
}
bool grey(const std::array<int, 3>& c, int level) {
  return std::abs(c[0] - level) <= 8 && std::abs(c[1] - level) <= 8 && std::abs(c[2] - level) <= 12;
}
double luma(const std::array<int, 3>& c) {
  return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
}

/// The heat map's box: the widest run of columns mostly made of cell colours (the colour
/// bar, also coloured, is a narrow run right of it), then the rows it fills.
struct Box {
  int x0 = 0, x1 = 0, y0 = 0, y1 = 0; // [x0, x1) × [y0, y1)
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

Box findMap(const Picture& p) {
  const auto coloured = [&](int x, int y) { return !white(p.at(x, y)) && !ink(p.at(x, y)); };
  std::vector<int> columns(static_cast<std::size_t>(p.width), 0);
  for (int x = 0; x < p.width; ++x)
    for (int y = 0; y < p.height; ++y)
      columns[static_cast<std::size_t>(x)] += coloured(x, y);
  Box best;
  for (int x = 0; x < p.width;) {
    if (columns[static_cast<std::size_t>(x)] < 60) {
      ++x;
      continue;
    }
    int end = x;
    while (end < p.width && columns[static_cast<std::size_t>(end)] >= 60)
      ++end;
    if (end - x > best.width())
      best.x0 = x, best.x1 = end;
    x = end;
  }
  std::vector<int> rows;
  for (int y = 0; y < p.height; ++y) {
    int filled = 0;
    for (int x = best.x0; x < best.x1; ++x)
      filled += coloured(x, y);
    if (2 * filled > best.width() && best.width() > 0)
      rows.push_back(y);
  }
  if (!rows.empty())
    best.y0 = rows.front(), best.y1 = rows.back() + 1;
  return best;
}

int inkIn(const Picture& p, int x0, int x1, int y0, int y1) {
  int count = 0;
  for (int y = std::max(0, y0); y < std::min(p.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(p.width, x1); ++x)
      count += ink(p.at(x, y));
  return count;
}

class AtlasParaView : public ::testing::Test {
protected:
  void SetUp() override { parent_ = makeScratchFolder("paraview"); }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(parent_, ignored);
  }
  fs::path makeAtlas(const std::string& name, const std::vector<std::string>& sweeps) {
    GaitParameters base;
    base.cycles = 1;
    return views::writeAtlas(AtlasGrid(base, parseSweeps(sweeps)), parent_ / name).folder;
  }
  /// Runs the script with `options`; returns the screenshot, or fails/skips.
  void runScript(const fs::path& folder, const std::string& options, Picture& picture,
                 std::string& out) {
    std::string why;
    const std::string python = paraviewPython(why);
    if (python.empty())
      GTEST_SKIP() << why;
    std::string display;
    if (!paraviewDisplay(display, why))
      GTEST_SKIP() << why;
    const fs::path screenshot = folder.parent_path() / (folder.filename().string() + ".png");
    // From another folder: the script finds its files next to itself.
    const CommandResult result =
        runShell("cd / && " + display + python + " " +
                 shellQuote((folder / "open_in_paraview.py").string()) + " --screenshot " +
                 shellQuote(screenshot.string()) + " " + options);
    ASSERT_EQ(result.exitCode, 0) << result.out << result.err;
    EXPECT_EQ(result.err.find("ERR|"), std::string::npos) << "ParaView errors: " << result.err;
    out = result.out;
    picture = readPicture(screenshot);
    ASSERT_EQ(picture.width, kWidth);
    ASSERT_EQ(picture.height, kHeight);
  }
  /// Everything the pictures of every atlas must show; `slice` is the third key's index.
  void expectTheAtlas(const fs::path& folder, const Picture& picture, const std::string& metric,
                      int slice) {
    const AtlasTable atlas = views::readAtlas(folder);
    const AtlasMetric shown = findAtlasMetric(atlas, metric);
    const auto d = atlas.grid.dimensions();
    const Box map = findMap(picture);
    // The heat map fills the frame: a strip most of its width, a map most of its area.
    if (atlas.grid.axes().size() == 1) {
      EXPECT_GT(map.width(), 0.7 * kWidth) << map.x0 << ".." << map.x1;
      EXPECT_GT(map.height(), 60);
    } else {
      EXPECT_GT(map.width() * map.height(), 0.4 * kWidth * kHeight)
          << map.x0 << ".." << map.x1 << " x " << map.y0 << ".." << map.y1;
    }
    // Every cell where it belongs: x the first key, y the second (upwards); infeasible
    // cells light grey, completed walks in colours that order as their values.
    std::vector<std::pair<double, double>> valueAndLuma;
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const std::int64_t cell = atlas.grid.cellAt({i, j, slice});
        const int x = map.x0 + static_cast<int>((i + 0.5) * map.width() / d[0]);
        const int y = map.y0 + static_cast<int>((j + 0.5) * map.height() / d[1]);
        const auto& colour = picture.at(x, y);
        if (!atlas.feasible(cell)) {
          EXPECT_TRUE(grey(colour, 204)) << "infeasible cell " << i << "," << j;
        } else if (!atlas.completed(cell)) {
          EXPECT_TRUE(grey(colour, 115)) << "stopped walk " << i << "," << j;
        } else {
          EXPECT_FALSE(grey(colour, colour[0])) << "viridis has no grey: " << i << "," << j;
          valueAndLuma.emplace_back(shown.value(atlas, cell), luma(colour));
        }
      }
    ASSERT_GE(valueAndLuma.size(), 2u) << "too few coloured cells to compare";
    double low = INFINITY, high = -INFINITY;
    for (const auto& [value, ignored] : valueAndLuma)
      low = std::min(low, value), high = std::max(high, value);
    for (const auto& [a, lumaA] : valueAndLuma)
      for (const auto& [b, lumaB] : valueAndLuma) {
        if (b - a > 0.1 * (high - low)) {
          EXPECT_LT(lumaA, lumaB) << "viridis brightens with the value: " << a << " vs " << b;
        }
      }
    // Value labels and key names under the map (and left of it), a title above it, a colour
    // bar with its labels right of it.
    EXPECT_GT(inkIn(picture, map.x0, map.x1, map.y0 - 60, map.y0 - 2), 100) << "x labels";
    if (atlas.grid.axes().size() > 1) {
      EXPECT_GT(inkIn(picture, 0, map.x0 - 2, map.y0, map.y1), 50) << "y labels";
    }
    EXPECT_GT(inkIn(picture, 0, kWidth, map.y1 + 2, kHeight), 300) << "title";
    int yellow = 0, purple = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = map.x1 + 10; x < kWidth; ++x) {
        const auto& c = picture.at(x, y);
        yellow += c[0] > 200 && c[1] > 180 && c[2] < 100;
        purple += c[0] < 100 && c[1] < 40 && c[2] > 60;
      }
    EXPECT_GT(yellow, 100) << "the colour bar's top";
    EXPECT_GT(purple, 100) << "the colour bar's bottom";
    EXPECT_GT(inkIn(picture, map.x1 + 10, kWidth, 0, kHeight), 150) << "the colour bar's labels";
  }
  fs::path parent_;
};

} // namespace

TEST_F(AtlasParaView, TheScriptIsValidPythonWithTheAtlasConstants) {
  if (!onPath("python3"))
    GTEST_SKIP() << "python3 is not installed";
  const fs::path folder =
      makeAtlas("atlas", {"theta_max_deg=15:30:4", "step_length=0.6:0.8:3", "lean.c2=-700:-400:3"});
  const CommandResult result = runShell(
      "python3 -c \"import ast, sys; ast.parse(open(sys.argv[1], encoding='utf-8').read())\" " +
      shellQuote((folder / "open_in_paraview.py").string()));
  EXPECT_EQ(result.exitCode, 0) << result.err;
  const std::string script = readText(folder / "open_in_paraview.py");
  EXPECT_NE(script.find("KEYS = [\"theta_max_deg\", \"step_length\", \"lean.c2\"]"),
            std::string::npos);
  EXPECT_NE(script.find("COUNTS = [4, 3, 3]"), std::string::npos);
  EXPECT_NE(script.find("TICKS = [[15, 20, 25, 30], [0.6, 0.7, 0.8], [-700, -550, -400]]"),
            std::string::npos);
  // The base configuration's lean.c2 (-520) is nearest -550: the middle slice.
  EXPECT_NE(script.find("SLICE = 1\n"), std::string::npos);
  EXPECT_NE(script.find("\"legs.max.singular_time_per_cycle_s\": (\"singular-band time per "
                        "cycle, max of both legs\", \"s\", "),
            std::string::npos);
}

TEST_F(AtlasParaView, AOneKeyAtlasIsAStripAcrossTheFrame) {
  const fs::path folder = makeAtlas("strip", {"theta_max_deg=10:40:7"});
  Picture picture;
  std::string out;
  runScript(folder, "", picture, out);
  if (IsSkipped() || HasFatalFailure())
    return;
  EXPECT_NE(out.find("7 cells over theta_max_deg"), std::string::npos) << out;
  expectTheAtlas(folder, picture, std::string(kDefaultAtlasMetric), 0);
}

TEST_F(AtlasParaView, ATwoKeyAtlasFillsTheFrameFromItsSingleFile) {
  const fs::path folder = makeAtlas("map", {"theta_max_deg=10:60:6", "step_length=0.3:1:8"});
  Picture picture;
  std::string out;
  runScript(folder, "--serial", picture, out);
  if (IsSkipped() || HasFatalFailure())
    return;
  EXPECT_NE(out.find("48 cells over theta_max_deg x step_length"), std::string::npos) << out;
  expectTheAtlas(folder, picture, std::string(kDefaultAtlasMetric), 0);
}

TEST_F(AtlasParaView, AThreeKeyAtlasShowsTheSliceAndMetricAskedFor) {
  const fs::path folder =
      makeAtlas("cube", {"theta_max_deg=15:35:5", "step_length=0.5:0.8:4", "lean.c2=-700:-400:3"});
  Picture picture;
  std::string out;
  runScript(folder, "--metric speed_m_per_s --slice -430", picture, out);
  if (IsSkipped() || HasFatalFailure())
    return;
  EXPECT_NE(out.find("coloured by speed_m_per_s, slice 3 of 3"), std::string::npos) << out;
  expectTheAtlas(folder, picture, "speed_m_per_s", 2);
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
