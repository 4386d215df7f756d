// Long walks in ParaView: `export --every N` (every N-th frame in the time series, every
// frame in the tables), and each frame file's field arrays carrying their own RangeMin /
// RangeMax (ParaView shows those ranges).
#include <cmath>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <vtkPolyData.h>

#include "export_test_support.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace fs = std::filesystem;
using namespace gaitscope;
using namespace gaitscope::exporttest;

namespace {

/// (Name, RangeMin, RangeMax) of every field-data array with a range in a .vtp's XML header.
struct FieldRange {
  std::string name;
  double min = 0.0, max = 0.0;
};
std::vector<FieldRange> fieldRanges(const fs::path& path) {
  std::string text = readText(path);
  text = text.substr(0, text.find("<AppendedData")); // the header, before the raw bytes
  const auto begin = text.find("<FieldData>");
  const auto end = text.find("</FieldData>");
  EXPECT_NE(begin, std::string::npos) << path;
  if (begin == std::string::npos || end == std::string::npos)
    return {};
  const std::string fields = text.substr(begin, end - begin);
  static const std::regex array("<DataArray[^>]*Name=\"([^\"]+)\"[^>]*RangeMin=\"([^\"]+)\"[^>]*"
                                "RangeMax=\"([^\"]+)\"");
  std::vector<FieldRange> ranges;
  for (auto it = std::sregex_iterator(fields.begin(), fields.end(), array);
       it != std::sregex_iterator(); ++it)
    ranges.push_back({(*it)[1], parseNumber((*it)[2]), parseNumber((*it)[3])});
  return ranges;
}

bool close(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

} // namespace

TEST(ExportFieldRanges, EveryFileCarriesItsOwnRangesNotFrameZeros) {
  const ExportedWalk& walk = exportedWalk();
  int timeValuesAwayFromZero = 0;
  for (const char* part : {"frames", "body"}) {
    for (const FrameData& frame : walk.frames) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06d.vtp", frame.frame);
      const fs::path path = walk.folder / part / name;
      SCOPED_TRACE(path.string());
      const auto data = readPolyData(path);
      const std::vector<FieldRange> ranges = fieldRanges(path);
      ASSERT_GE(ranges.size(), 19u); // TimeValue, frame, state, ... stance_l
      for (const FieldRange& range : ranges) {
        const double value = fieldValue(data, range.name.c_str());
        EXPECT_TRUE(close(range.min, value) && close(range.max, value))
            << range.name << " = " << value << " tagged " << range.min << ".." << range.max;
      }
      for (const FieldRange& range : ranges)
        if (range.name == "TimeValue" && range.min > 0.0)
          ++timeValuesAwayFromZero;
    }
  }
  EXPECT_EQ(timeValuesAwayFromZero, 2 * (static_cast<int>(walk.frames.size()) - 1));
}

class ExportEvery : public ::testing::Test {
protected:
  void SetUp() override { parent_ = makeScratchFolder("every"); }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(parent_, ignored);
  }
  CommandResult exportWith(const std::string& arguments) const {
    return runShell("cd " + shellQuote(parent_.string()) + " && " + gaitscopeCommand() +
                    " export --set cycles=1 --out walk " + arguments);
  }
  fs::path parent_;
};

TEST_F(ExportEvery, TheTimeSeriesHoldsEveryNthFrameAndTheTablesEveryFrame) {
  const CommandResult result = exportWith("--every 10");
  ASSERT_EQ(result.exitCode, 0) << result.err;
  GaitParameters parameters;
  parameters.cycles = 1;
  const std::vector<FrameData> frames = simulateWalk(GaitModel(parameters));
  ASSERT_EQ(frames.size(), 109u);
  const std::size_t steps = 11; // frames 0, 10, ..., 100
  EXPECT_NE(result.err.find("wrote 109 frames"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("11 time steps"), std::string::npos) << result.err;

  const fs::path folder = parent_ / "walk";
  const std::vector<PvdEntry> entries = parsePvd(folder / "gait.pvd");
  ASSERT_EQ(entries.size(), 2 * steps);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int k = 10 * static_cast<int>(i / 2);
    char name[64];
    std::snprintf(name, sizeof name, "%s/frame_%06d.vtp", i % 2 == 0 ? "frames" : "body", k);
    EXPECT_EQ(entries[i].file, name);
    EXPECT_EQ(entries[i].part, static_cast<int>(i % 2));
    EXPECT_EQ(entries[i].timestep, frames[static_cast<std::size_t>(k)].time);
    const auto data = readPolyData(folder / entries[i].file);
    EXPECT_EQ(fieldValue(data, "frame"), k);
    EXPECT_EQ(fieldValue(data, "TimeValue"), entries[i].timestep);
  }
  EXPECT_EQ(listFolder(folder / "frames").size(), steps);
  EXPECT_EQ(listFolder(folder / "body").size(), steps);

  // The tables keep every frame.
  EXPECT_EQ(parseCsv(readText(folder / "angles.csv")).rows.size(), frames.size());
  const std::string mot = readText(folder / "gait.mot");
  EXPECT_NE(mot.find("nRows=109\n"), std::string::npos);
  const std::string readme = readText(folder / "README.txt");
  EXPECT_NE(readme.find("--every 10"), std::string::npos) << readme;
  EXPECT_NE(readme.find("11 of the 109 frames"), std::string::npos) << readme;
}

TEST_F(ExportEvery, ABadStepIsAUsageErrorThatWritesNothing) {
  for (const std::string every : {"0", "-3", "abc", "2.5", "''", "99999999999"}) {
    SCOPED_TRACE(every);
    const CommandResult result = exportWith("--every " + every);
    EXPECT_EQ(result.exitCode, 2) << result.err;
    EXPECT_NE(result.err.find("--every"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find(">= 1"), std::string::npos) << result.err;
    EXPECT_TRUE(listFolder(parent_).empty());
  }
}
