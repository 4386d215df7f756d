// normalised_cycle.csv and the README's gait events of an export, read back: the cycle
// equals the core's realism analysis of the same walk digit for digit, its 0 % and 100 % rows
// are the angles.csv angles at the README's strike frames, the events are the core's, and a
// walk without a complete stride leaves the model's cells empty.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "export_test_support.h"
#include "gaitscope/analysis/gait_events.h"
#include "gaitscope/analysis/metrics.h"
#include "gaitscope/analysis/realism.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope_export/export.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

namespace fs = std::filesystem;
using namespace gaitscope;
using namespace gaitscope::exporttest;

namespace {

/// A three-cycle export (two complete strides per leg), written once.
struct RealismExport {
  fs::path folder;
  std::vector<FrameData> frames;
  RealismReport report;
};

const RealismExport& threeCycleExport() {
  static const RealismExport walk = [] {
    RealismExport result;
    GaitParameters parameters;
    parameters.cycles = 3;
    const GaitModel model(parameters);
    result.frames = simulateWalk(model);
    result.report = computeRealism(loadDefaultNormativeReference(), result.frames,
                                   computeMetrics(model, result.frames).speed, model.legLength());
    result.folder = makeScratchFolder("realism") / "export";
    views::exportWalk(model, result.folder);
    return result;
  }();
  return walk;
}

/// The README lines after `heading` up to the next empty line, without the column header.
std::vector<std::vector<std::string>> readmeTable(const std::string& readme,
                                                  const std::string& heading) {
  std::vector<std::vector<std::string>> rows;
  const std::vector<std::string> lines = splitLines(readme);
  std::size_t i = 0;
  while (i < lines.size() && lines[i].rfind(heading, 0) != 0)
    ++i;
  EXPECT_LT(i, lines.size()) << "no section " << heading;
  for (i += 2; i < lines.size() && !lines[i].empty(); ++i) {
    std::vector<std::string> cells;
    std::string cell;
    for (const char c : lines[i] + " ") {
      if (c == ' ') {
        if (!cell.empty())
          cells.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    rows.push_back(cells);
  }
  return rows;
}

} // namespace

TEST(ExportRealism, NormalisedCycleRoundTripsTheCoreAnalysis) {
  const RealismExport& walk = threeCycleExport();
  const Table table = parseCsv(readText(walk.folder / "normalised_cycle.csv"));
  std::vector<std::string> columns;
  for (const std::string_view name : normalisedCycleColumns())
    columns.emplace_back(name);
  EXPECT_EQ(table.columns, columns);
  EXPECT_EQ(columns.size(), 9u);
  ASSERT_EQ(table.rows.size(), 101u);
  const NormalisedCycle& cycle = walk.report.cycle;
  for (std::size_t k = 0; k < 101; ++k) {
    const auto& row = table.rows[k];
    EXPECT_EQ(row[table.column("cycle_percent")], static_cast<double>(k));
    EXPECT_EQ(row[table.column("thigh_right_deg")], cycle.thighDeg[0][k]) << k;
    EXPECT_EQ(row[table.column("knee_right_deg")], cycle.kneeDeg[0][k]) << k;
    EXPECT_EQ(row[table.column("thigh_left_deg")], cycle.thighDeg[1][k]) << k;
    EXPECT_EQ(row[table.column("knee_left_deg")], cycle.kneeDeg[1][k]) << k;
    EXPECT_EQ(row[table.column("reference_thigh_mean_deg")], cycle.referenceThighMeanDeg[k]);
    EXPECT_EQ(row[table.column("reference_knee_sd_deg")], cycle.referenceKneeSdDeg[k]);
    if (k % 2 == 1) { // odd percents: the mean of the data's neighbours
      const std::size_t c = table.column("reference_knee_mean_deg");
      EXPECT_NEAR(row[c], 0.5 * (table.rows[k - 1][c] + table.rows[k + 1][c]), 1e-12);
    }
  }
  // The free class of the shipped data at its own samples (0, 2, ..., 100 %).
  const NormativeReference reference = loadDefaultNormativeReference();
  const NormativeClass& free = *reference.find("free");
  for (std::size_t j = 0; j < kNormativeSamples; ++j) {
    EXPECT_EQ(table.rows[2 * j][table.column("reference_knee_mean_deg")],
              free.curve(NormativeQuantity::KneeFlexion).meanDeg[j]);
    EXPECT_NEAR(table.rows[2 * j][table.column("reference_thigh_mean_deg")],
                free.curve(NormativeQuantity::HipFlexion).meanDeg[j] -
                    free.curve(NormativeQuantity::PelvicTilt).meanDeg[j],
                1e-12);
  }
}

TEST(ExportRealism, ReadmeListsTheCoresEventsAndStrides) {
  const RealismExport& walk = threeCycleExport();
  const std::string readme = readText(walk.folder / "README.txt");
  const GaitEventLog log = detectGaitEvents(walk.frames);
  const auto events = readmeTable(readme, "Events (");
  ASSERT_EQ(events.size(), log.events.size());
  EXPECT_NE(readme.find("Events (" + std::to_string(log.events.size()) + ")"), std::string::npos);
  for (std::size_t i = 0; i < events.size(); ++i) {
    ASSERT_EQ(events[i].size(), 4u);
    EXPECT_EQ(events[i][0], toString(log.events[i].type));
    EXPECT_EQ(events[i][1], log.events[i].side == Side::Right ? "right" : "left");
    EXPECT_EQ(events[i][2], std::to_string(log.events[i].frame));
    EXPECT_EQ(parseNumber(events[i][3]), log.events[i].timeSeconds);
  }
  const auto strides = readmeTable(readme, "Strides (");
  ASSERT_EQ(strides.size(), log.strides.size());
  ASSERT_EQ(strides.size(), 4u);
  for (std::size_t i = 0; i < strides.size(); ++i) {
    EXPECT_EQ(strides[i][1], std::to_string(log.strides[i].strikeFrame));
    EXPECT_EQ(strides[i][2], std::to_string(log.strides[i].footOffFrame));
    EXPECT_EQ(strides[i][3], std::to_string(log.strides[i].nextStrikeFrame));
    EXPECT_NEAR(parseNumber(strides[i][4]), log.strides[i].footOffPercent, 0.005);
  }
  EXPECT_NE(readme.find("sagittal GPS 10.11 deg"), std::string::npos) << readme;
  EXPECT_NE(readme.find("against the \"free\" class"), std::string::npos);
  EXPECT_NE(readme.find("normalised_cycle.csv"), std::string::npos);
}

// The cycle's ends are the angles at the strikes: independent of the resampling, from
// angles.csv and the README's strike frames.
TEST(ExportRealism, CycleStartsAndEndsAtTheStrikeFramesOfAnglesCsv) {
  const RealismExport& walk = threeCycleExport();
  const Table angles = parseCsv(readText(walk.folder / "angles.csv"));
  const Table cycle = parseCsv(readText(walk.folder / "normalised_cycle.csv"));
  const auto strides = readmeTable(readText(walk.folder / "README.txt"), "Strides (");
  for (const auto& [leg, thetaColumn, thighColumn] :
       {std::tuple{"right", "theta_r_deg", "thigh_right_deg"},
        std::tuple{"left", "theta_l_deg", "thigh_left_deg"}}) {
    double start = 0.0, end = 0.0;
    int count = 0;
    for (const auto& stride : strides) {
      if (stride[0] != leg)
        continue;
      start += angles.rows[std::stoul(stride[1])][angles.column(thetaColumn)];
      end += angles.rows[std::stoul(stride[3])][angles.column(thetaColumn)];
      ++count;
    }
    ASSERT_EQ(count, 2) << leg;
    EXPECT_NEAR(cycle.rows.front()[cycle.column(thighColumn)], start / count, 1e-9) << leg;
    EXPECT_NEAR(cycle.rows.back()[cycle.column(thighColumn)], end / count, 1e-9) << leg;
  }
}

TEST(ExportRealism, AWalkWithoutACompleteStrideLeavesTheModelCellsEmpty) {
  const ExportedWalk& walk = exportedWalk(); // one cycle
  const std::vector<std::string> lines = splitLines(readText(walk.folder / "normalised_cycle.csv"));
  ASSERT_EQ(lines.size(), 102u);
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::vector<std::string> cells = split(lines[k], ',');
    ASSERT_EQ(cells.size(), 9u);
    EXPECT_EQ(parseNumber(cells[0]), static_cast<double>(k - 1));
    for (std::size_t c = 1; c <= 4; ++c)
      EXPECT_EQ(cells[c], "") << "line " << k + 1;
    for (std::size_t c = 5; c <= 8; ++c)
      EXPECT_TRUE(std::isfinite(parseNumber(cells[c]))) << "line " << k + 1;
  }
  const std::string readme = readText(walk.folder / "README.txt");
  EXPECT_NE(readme.find("right: 0 complete strides"), std::string::npos) << readme;
  EXPECT_NE(readme.find("sagittal GPS n/a"), std::string::npos);
}
