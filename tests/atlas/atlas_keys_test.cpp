// Atlases of four to six keys: atlas.csv stays the one table (first key fastest), the VTK
// side is a collection of 3-D blocks (atlas.pvd: the 4th key as time, the 5th and 6th as
// parts), each block's arrays are the CSV's cells, readAtlas assembles them, and the heat
// map takes --slice for every key beyond the two it shows.
#include <cmath>
#include <regex>

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include "atlas_cli_fixture.h"
#include "gaitscope_atlas/atlas.h"

using namespace gaitscope;
using namespace gaitscope::sweep;
using namespace gaitscope::atlastest;
namespace fs = std::filesystem;

namespace {

constexpr const char* kFiveKeys =
    "--set cycles=1 --sweep theta_max_deg=25:30:2 --sweep step_length=0.6:0.9:2 "
    "--sweep lean.c1=-45:-40:2 --sweep lean.c2=-530:-520:3 --sweep singular_threshold=0.1:0.2:2";

double number(const std::string& text) {
  return text.empty() ? std::nan("") : std::stod(text);
}

} // namespace

TEST_F(AtlasCli, FourToSixKeysWriteACollectionOfBlocksWithTheFourthKeyAsTime) {
  const CommandResult made = atlas(std::string(kFiveKeys) + " --out a");
  ASSERT_EQ(made.exitCode, 0) << made.err;
  EXPECT_NE(made.err.find("48 cells"), std::string::npos) << made.err;
  EXPECT_FALSE(fs::exists(parent_ / "a" / "atlas.vti"));
  EXPECT_FALSE(fs::exists(parent_ / "a" / "atlas.pvti"));
  const CsvTable csv = parseCsv(readText(parent_ / "a" / "atlas.csv"));
  ASSERT_EQ(csv.rows.size(), 48u);
  // Rows in cell order, the first key fastest.
  EXPECT_EQ(csv.rows[0][csv.column("theta_max_deg")], "25");
  EXPECT_EQ(csv.rows[1][csv.column("theta_max_deg")], "30");
  EXPECT_EQ(csv.rows[8][csv.column("lean.c2")], "-525");
  EXPECT_EQ(csv.rows[24][csv.column("singular_threshold")], "0.2");

  // atlas.pvd: one data set per block, key 4 as the time step, key 5 as the part.
  const std::string pvd = readText(parent_ / "a" / "atlas.pvd");
  const std::regex dataSet(R"re(timestep="([^"]+)" group="" part="(\d+)" file="([^"]+)")re");
  int blocks = 0, feasible = 0;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), dataSet); it != std::sregex_iterator();
       ++it, ++blocks) {
    const int i4 = blocks % 3, i5 = blocks / 3;
    EXPECT_EQ(number((*it)[1]), -530 + 5 * i4) << (*it)[0];
    EXPECT_EQ(std::stoi((*it)[2]), i5) << (*it)[0];
    const auto image = readImage(parent_ / "a" / (*it)[3].str());
    ASSERT_NE(image, nullptr);
    int dims[3];
    image->GetDimensions(dims);
    EXPECT_EQ(dims[0] * dims[1] * dims[2], 8);
    // The block's points are the CSV's cells of that block, in order.
    for (const char* name : {"feasible", "passed", "speed_m_per_s", "frames"}) {
      vtkDataArray* array = image->GetPointData()->GetArray(name);
      ASSERT_NE(array, nullptr) << name;
      for (vtkIdType p = 0; p < 8; ++p) {
        const auto& row = csv.rows[static_cast<std::size_t>(blocks * 8 + p)];
        EXPECT_TRUE(sameNumber(array->GetTuple1(p), number(row[csv.column(name)])))
            << name << " block " << blocks << " point " << p;
        feasible += std::string(name) == "feasible" && array->GetTuple1(p) == 1.0;
      }
    }
  }
  EXPECT_EQ(blocks, 6);
  EXPECT_GT(feasible, 0) << "the test needs feasible cells";

  // readAtlas assembles the blocks into the whole table.
  const AtlasTable table = views::readAtlas(parent_ / "a");
  ASSERT_EQ(table.grid.axes().size(), 5u);
  ASSERT_EQ(table.grid.cellCount(), 48);
  for (std::int64_t cell = 0; cell < 48; ++cell) {
    const auto& row = csv.rows[static_cast<std::size_t>(cell)];
    EXPECT_EQ(table.feasible(cell), row[csv.column("feasible")] == "1") << cell;
    EXPECT_TRUE(sameNumber(table.value(cell, *table.column("stride_length_m")),
                           number(row[csv.column("stride_length_m")])))
        << cell;
    EXPECT_EQ(table.texts[static_cast<std::size_t>(cell)].problem, row[csv.column("problem")]);
  }
  // Threads do not change a byte.
  ASSERT_EQ(atlas(std::string(kFiveKeys) + " --threads 1 --out b -q").exitCode, 0);
  for (const char* name : {"atlas.csv", "atlas.pvd", "blocks/atlas_2_1.vti", "README.txt"})
    EXPECT_EQ(readText(parent_ / "a" / name), readText(parent_ / "b" / name)) << name;
}

TEST_F(AtlasCli, TheHeatMapTakesASliceForEveryKeyBeyondTheTwoShown) {
  ASSERT_EQ(atlas(std::string(kFiveKeys) + " --out a -q").exitCode, 0);
  const CommandResult drawn =
      gaitscope("render --view atlas --atlas a --slice lean.c2=-520 --slice lean.c1=-45 "
                "--slice singular_threshold=0.2 --size 400x300 --out map.png");
  ASSERT_EQ(drawn.exitCode, 0) << drawn.err;
  EXPECT_TRUE(fs::exists(parent_ / "map.png"));
  // Keys not given default to the configuration's values.
  const CommandResult partly =
      gaitscope("render --view atlas --atlas a --slice lean.c2=-525 --size 400x300 --out p.png");
  EXPECT_EQ(partly.exitCode, 0) << partly.err;
  const struct {
    const char* slices;
    const char* names;
  } bad[] = {
      {"--slice theta_max_deg=25", "--slice 'theta_max_deg=25'"},
      {"--slice lean.c2=-400", "--slice 'lean.c2=-400'"},
      {"--slice lean.c2=-520 --slice lean.c2=-525", "already given"},
  };
  for (const auto& b : bad) {
    const CommandResult result = gaitscope(std::string("render --view atlas --atlas a ") +
                                           b.slices + " --out bad.png");
    EXPECT_EQ(result.exitCode, 2) << b.slices << "\n" << result.err;
    EXPECT_NE(result.err.find(b.names), std::string::npos) << b.slices << "\n" << result.err;
    EXPECT_FALSE(fs::exists(parent_ / "bad.png"));
  }
}
