// writeAtlas in process: every file read back with VTK's readers or parsed as text and
// compared with the core's evaluation of each cell; bytes independent of the thread count;
// the folder atomic; readAtlas round trip.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>

#include "atlas_test_support.h"
#include "gaitscope/io/output_target.h"
#include "gaitscope/sweep/atlas_cell.h"
#include "gaitscope_atlas/atlas.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

namespace fs = std::filesystem;
using namespace gaitscope;
using namespace gaitscope::atlastest;

namespace {

/// 4 × 3 cells over θmax and step length: the longest steps are infeasible.
AtlasGrid smallGrid() {
  const std::vector<std::string> sweeps = {"theta_max_deg=15:30:4", "step_length=0.6:0.8:3"};
  GaitParameters base;
  base.cycles = 1;
  return AtlasGrid(base, parseSweeps(sweeps));
}

class AtlasWrite : public ::testing::Test {
protected:
  void SetUp() override { parent_ = makeScratchFolder("write"); }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(parent_, ignored);
  }
  fs::path write(const std::string& name, const AtlasGrid& grid, int threads = 2) {
    views::AtlasOptions options;
    options.threads = threads;
    return views::writeAtlas(grid, parent_ / name, options).folder;
  }
  fs::path parent_;
};

/// The evaluation of every cell, straight from the core.
std::vector<std::vector<double>> expectedValues(const AtlasGrid& grid,
                                                std::vector<AtlasCellText>* texts = nullptr) {
  std::vector<std::vector<double>> values;
  for (std::int64_t cell = 0; cell < grid.cellCount(); ++cell) {
    values.emplace_back(atlasValueColumns().size());
    const AtlasCellText text = evaluateAtlasCell(grid.parametersOf(cell), values.back());
    if (texts)
      texts->push_back(text);
  }
  return values;
}

void expectSameArrays(vtkImageData* a, vtkImageData* b) {
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  ASSERT_EQ(a->GetPointData()->GetNumberOfArrays(), b->GetPointData()->GetNumberOfArrays());
  for (int i = 0; i < a->GetPointData()->GetNumberOfArrays(); ++i) {
    vtkDataArray* x = a->GetPointData()->GetArray(i);
    vtkDataArray* y = b->GetPointData()->GetArray(x->GetName());
    ASSERT_NE(y, nullptr) << x->GetName();
    EXPECT_EQ(x->GetDataType(), y->GetDataType()) << x->GetName();
    for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
      EXPECT_TRUE(sameNumber(x->GetTuple1(p), y->GetTuple1(p))) << x->GetName() << " at " << p;
  }
}

} // namespace

TEST_F(AtlasWrite, WritesTheDocumentedFiles) {
  const fs::path folder = write("atlas", smallGrid());
  EXPECT_EQ(folder, parent_ / "atlas");
  EXPECT_EQ(listFolder(parent_), std::vector<std::string>{"atlas"}); // no temporary left
  EXPECT_EQ(listFolder(folder),
            (std::vector<std::string>{"README.txt", "atlas", "atlas.csv", "atlas.pvti", "atlas.run",
                                      "atlas.vti", "open_in_paraview.py"}));
  EXPECT_EQ(listFolder(folder / "atlas"), std::vector<std::string>{"atlas_0.vti"});
}

TEST_F(AtlasWrite, TheVtiHoldsEveryCellOnTheGrid) {
  const AtlasGrid grid = smallGrid();
  const auto image = readImage(write("atlas", grid) / "atlas.vti");
  int dimensions[3];
  image->GetDimensions(dimensions);
  EXPECT_EQ(dimensions[0], 4);
  EXPECT_EQ(dimensions[1], 3);
  EXPECT_EQ(dimensions[2], 1);
  const double* origin = image->GetOrigin();
  const double* spacing = image->GetSpacing();
  EXPECT_EQ(origin[0], 15.0);
  EXPECT_EQ(origin[1], 0.6);
  EXPECT_EQ(origin[2], 0.0);
  EXPECT_EQ(spacing[0], 5.0);
  EXPECT_EQ(spacing[1], grid.axes()[1].step());
  EXPECT_EQ(spacing[2], 1.0);

  std::vector<AtlasCellText> texts;
  const auto expected = expectedValues(grid, &texts);
  const auto columns = atlasValueColumns();
  ASSERT_EQ(image->GetPointData()->GetNumberOfArrays(), static_cast<int>(columns.size()));
  int feasible = 0;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    vtkDataArray* array = image->GetPointData()->GetArray(columns[c].name.c_str());
    ASSERT_NE(array, nullptr) << columns[c].name;
    for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p) {
      // Point p of the image is cell p: x (first key) fastest, as in the CSV.
      int ijk[3];
      double fraction[3];
      image->ComputeStructuredCoordinates(image->GetPoint(p), ijk, fraction);
      if (fraction[0] > 0.5) // a point at the far edge of a cell: its upper corner
        ++ijk[0];
      if (fraction[1] > 0.5)
        ++ijk[1];
      ASSERT_EQ(grid.cellAt({ijk[0], ijk[1], ijk[2]}), p);
      EXPECT_TRUE(sameNumber(array->GetTuple1(p), expected[p][c]))
          << columns[c].name << " cell " << p << ": " << array->GetTuple1(p) << " vs "
          << expected[p][c];
    }
  }
  for (const auto& cell : expected)
    feasible += cell[kFeasibleColumn] == 1.0;
  EXPECT_GT(feasible, 0);
  EXPECT_LT(feasible, 12); // both sides of the reach boundary are in the grid

  vtkFieldData* field = image->GetFieldData();
  auto* keys = vtkStringArray::SafeDownCast(field->GetAbstractArray("atlas_keys"));
  ASSERT_NE(keys, nullptr);
  ASSERT_EQ(keys->GetNumberOfValues(), 2);
  EXPECT_EQ(keys->GetValue(0), "theta_max_deg");
  EXPECT_EQ(keys->GetValue(1), "step_length");
  auto* problems = vtkStringArray::SafeDownCast(field->GetAbstractArray("problem"));
  auto* problemKeys = vtkStringArray::SafeDownCast(field->GetAbstractArray("problem_key"));
  ASSERT_NE(problems, nullptr);
  ASSERT_NE(problemKeys, nullptr);
  for (std::size_t cell = 0; cell < texts.size(); ++cell) {
    EXPECT_EQ(problems->GetValue(static_cast<vtkIdType>(cell)), texts[cell].problem);
    EXPECT_EQ(problemKeys->GetValue(static_cast<vtkIdType>(cell)), texts[cell].problemKey);
  }
}

TEST_F(AtlasWrite, TheCsvHasOneRowPerCellWithTheVtiNumbers) {
  const AtlasGrid grid = smallGrid();
  const fs::path folder = write("atlas", grid);
  const CsvTable csv = parseCsv(readText(folder / "atlas.csv"));
  const auto image = readImage(folder / "atlas.vti");
  ASSERT_EQ(csv.rows.size(), 12u);
  std::vector<AtlasCellText> texts;
  expectedValues(grid, &texts);
  for (std::size_t cell = 0; cell < csv.rows.size(); ++cell) {
    const auto& row = csv.rows[cell];
    ASSERT_EQ(row.size(), csv.columns.size());
    const auto ijk = grid.indicesOf(static_cast<std::int64_t>(cell));
    EXPECT_EQ(std::strtod(row[csv.column("theta_max_deg")].c_str(), nullptr),
              grid.axes()[0].value(ijk[0]));
    EXPECT_EQ(std::strtod(row[csv.column("step_length")].c_str(), nullptr),
              grid.axes()[1].value(ijk[1]));
    EXPECT_EQ(row[csv.column("problem_key")], texts[cell].problemKey);
    EXPECT_EQ(row[csv.column("problem")], texts[cell].problem);
    for (const AtlasColumn& column : atlasValueColumns()) {
      const std::string& field = row[csv.column(column.name)];
      const double vti = image->GetPointData()
                             ->GetArray(column.name.c_str())
                             ->GetTuple1(static_cast<vtkIdType>(cell));
      if (std::isnan(vti)) {
        EXPECT_EQ(field, "") << column.name;
      } else {
        char* end = nullptr;
        EXPECT_EQ(std::strtod(field.c_str(), &end), vti) << column.name; // exact round trip
        EXPECT_EQ(*end, '\0') << field;
      }
    }
  }
}

TEST_F(AtlasWrite, ThePvtiReadsBackToTheArraysOfTheVti) {
  const fs::path folder = write("atlas", smallGrid());
  const auto whole = readImage(folder / "atlas.vti");
  const auto pieces = readImage(folder / "atlas.pvti");
  int a[6], b[6];
  whole->GetExtent(a);
  pieces->GetExtent(b);
  EXPECT_EQ(std::vector<int>(a, a + 6), std::vector<int>(b, b + 6));
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(whole->GetOrigin()[i], pieces->GetOrigin()[i]);
    EXPECT_EQ(whole->GetSpacing()[i], pieces->GetSpacing()[i]);
  }
  expectSameArrays(whole, pieces);
}

TEST_F(AtlasWrite, TheThreadCountDoesNotChangeAByte) {
  const AtlasGrid grid = smallGrid();
  const fs::path one = write("one", grid, 1);
  const fs::path many = write("many", grid, 5);
  for (const char* name : {"atlas.csv", "atlas.vti", "atlas.pvti", "atlas/atlas_0.vti",
                           "README.txt", "open_in_paraview.py"})
    EXPECT_EQ(readText(one / name), readText(many / name)) << name;
}

TEST_F(AtlasWrite, AThreeKeyAtlasHasItsThirdAxisInZ) {
  const std::vector<std::string> sweeps = {"theta_max_deg=20:30:2", "step_length=0.6:0.7:2",
                                           "steps_per_state=12:18:3"};
  GaitParameters base;
  base.cycles = 1;
  const AtlasGrid grid(base, parseSweeps(sweeps));
  const auto image = readImage(write("atlas", grid) / "atlas.vti");
  int dimensions[3];
  image->GetDimensions(dimensions);
  EXPECT_EQ(dimensions[2], 3);
  EXPECT_EQ(image->GetOrigin()[2], 12.0);
  EXPECT_EQ(image->GetSpacing()[2], 3.0);
  const auto expected = expectedValues(grid);
  vtkDataArray* frames = image->GetPointData()->GetArray("frames");
  ASSERT_NE(frames, nullptr);
  const auto column = static_cast<std::size_t>(kFirstMetricColumn); // "frames" comes first
  ASSERT_EQ(atlasValueColumns()[column].name, "frames");
  for (vtkIdType p = 0; p < 12; ++p)
    EXPECT_TRUE(sameNumber(frames->GetTuple1(p), expected[p][column])) << p;
}

TEST_F(AtlasWrite, ReadAtlasGivesBackTheTable) {
  const AtlasGrid grid = smallGrid();
  const AtlasTable table = views::readAtlas(write("atlas", grid));
  std::vector<AtlasCellText> texts;
  const auto expected = expectedValues(grid, &texts);
  ASSERT_EQ(table.grid.axes().size(), 2u);
  for (std::size_t a = 0; a < 2; ++a) {
    EXPECT_EQ(table.grid.axes()[a].key, grid.axes()[a].key);
    EXPECT_EQ(table.grid.axes()[a].minimum, grid.axes()[a].minimum);
    EXPECT_EQ(table.grid.axes()[a].maximum, grid.axes()[a].maximum);
    EXPECT_EQ(table.grid.axes()[a].count, grid.axes()[a].count);
    EXPECT_EQ(table.grid.axes()[a].unit, grid.axes()[a].unit);
  }
  EXPECT_EQ(configurationLines(table.grid.base()), configurationLines(grid.base()));
  ASSERT_EQ(table.columns.size(), atlasValueColumns().size());
  for (std::int64_t cell = 0; cell < grid.cellCount(); ++cell) {
    for (std::size_t c = 0; c < table.columns.size(); ++c)
      EXPECT_TRUE(sameNumber(table.value(cell, c), expected[cell][c]));
    EXPECT_EQ(table.texts[cell].problem, texts[cell].problem);
    EXPECT_EQ(table.texts[cell].problemKey, texts[cell].problemKey);
  }
}

TEST_F(AtlasWrite, ReadAtlasRejectsWhatIsNotAnAtlas) {
  const auto message = [](const fs::path& folder) {
    try {
      views::readAtlas(folder);
    } catch (const AtlasUsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(parent_ / "missing").rfind("atlas folder '", 0), 0u);
  EXPECT_NE(message(parent_ / "missing").find("': no such folder"), std::string::npos);
  // A file is not a folder; the library names no flag and no command (the app adds them).
  std::ofstream(parent_ / "plain.txt") << "x";
  EXPECT_EQ(message(parent_ / "plain.txt"), "atlas folder '" + (parent_ / "plain.txt").string() +
                                                "': is a file, not an atlas folder");
  EXPECT_EQ(message("/dev/null"), "atlas folder '/dev/null': is not a folder");
  EXPECT_EQ(message(parent_ / "missing").find("--"), std::string::npos);
  fs::create_directory(parent_ / "empty");
  EXPECT_NE(message(parent_ / "empty").find("has no atlas.vti"), std::string::npos);
  fs::create_directory(parent_ / "garbage");
  std::ofstream(parent_ / "garbage" / "atlas.vti") << "not xml";
  EXPECT_EQ(message(parent_ / "garbage").rfind("atlas folder '", 0), 0u);
}

TEST_F(AtlasWrite, AnAbortKeepsThePartialFolderForResumeAndAnExistingFolderNeedsForce) {
  views::AtlasOptions options;
  options.progress = [](std::int64_t done, std::int64_t) {
    if (done > 0)
      throw std::runtime_error("stop");
  };
  const std::vector<std::string> sweeps = {"theta_max_deg=10:40:40"};
  EXPECT_THROW(views::writeAtlas(AtlasGrid(GaitParameters{}, parseSweeps(sweeps)),
                                 parent_ / "aborted", options),
               std::runtime_error);
  // Not an atlas where the atlas goes; the cells computed so far wait in the partial folder.
  EXPECT_EQ(listFolder(parent_), std::vector<std::string>{".aborted.partial"});
  views::AtlasOptions resume;
  resume.resume = true;
  const views::AtlasSummary resumed = views::writeAtlas(
      AtlasGrid(GaitParameters{}, parseSweeps(sweeps)), parent_ / "aborted", resume);
  EXPECT_GT(resumed.resumed, 0);
  EXPECT_EQ(resumed.resumed + resumed.computed, 40);
  EXPECT_EQ(listFolder(parent_), std::vector<std::string>{"aborted"});
  fs::remove_all(parent_ / "aborted");

  const fs::path folder = write("atlas", smallGrid());
  std::ofstream(folder / "mine.txt") << "keep";
  EXPECT_THROW(write("atlas", smallGrid()), io::OutputTargetError);
  EXPECT_TRUE(fs::exists(folder / "mine.txt"));
  views::AtlasOptions force;
  force.force = true;
  views::writeAtlas(smallGrid(), folder, force);
  EXPECT_FALSE(fs::exists(folder / "mine.txt"));
  EXPECT_EQ(listFolder(parent_), std::vector<std::string>{"atlas"});
}

TEST_F(AtlasWrite, ResumeRefusalsNameNoFlagAndSayWhatDiffers) {
  // An interrupted run leaves a partial folder; a plain rerun is refused with the remedy as
  // data (the command line turns it into "--resume, or --force"), not as flag names.
  views::AtlasOptions stopping;
  stopping.progress = [](std::int64_t done, std::int64_t) {
    if (done > 0)
      throw std::runtime_error("stop");
  };
  const std::vector<std::string> sweeps = {"theta_max_deg=10:40:40"};
  const auto grid = [&] { return AtlasGrid(GaitParameters{}, parseSweeps(sweeps)); };
  EXPECT_THROW(views::writeAtlas(grid(), parent_ / "run", stopping), std::runtime_error);
  try {
    views::writeAtlas(grid(), parent_ / "run");
    ADD_FAILURE() << "a partial folder was overwritten without resume or force";
  } catch (const io::OutputTargetError& e) {
    EXPECT_EQ(e.remedy(), io::OutputTargetError::Remedy::ResumeOrReplace);
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
  }
  // Resuming with another sweep: what differs is named, the target and the flags are not.
  views::AtlasOptions resume;
  resume.resume = true;
  const std::vector<std::string> other = {"theta_max_deg=10:40:20"};
  try {
    views::writeAtlas(AtlasGrid(GaitParameters{}, parseSweeps(other)), parent_ / "run", resume);
    ADD_FAILURE() << "a partial folder of another command was resumed";
  } catch (const views::AtlasResumeMismatch& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("was made by another command ("), std::string::npos) << message;
    EXPECT_NE(message.find("theta_max_deg"), std::string::npos) << message;
    EXPECT_EQ(message.find("--"), std::string::npos) << message;
  }
  EXPECT_EQ(listFolder(parent_), std::vector<std::string>{".run.partial"});
}
