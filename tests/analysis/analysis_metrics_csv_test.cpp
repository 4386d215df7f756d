// Metrics against values derived by hand from the parameters, and the CSV contract.
#include <sstream>

#include <gtest/gtest.h>

#include "walk_support.h"
#include "gaitscope/analysis/metrics.h"
#include "gaitscope/io/csv.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

using namespace gaitscope;

TEST(Metrics, DefaultWalkMeetsTheLimitsWithHandDerivedTiming) {
  GaitParameters parameters;
  parameters.cycles = 3;
  const GaitModel model(parameters);
  const auto frames = simulateWalk(model);
  const GaitMetrics metrics = computeMetrics(model, frames);
  EXPECT_TRUE(metrics.meetsLimits());
  const double cycleSeconds = 6 * parameters.stepsPerState * parameters.timeStep;
  EXPECT_NEAR(metrics.cycleDuration, cycleSeconds, 1e-12);
  EXPECT_NEAR(metrics.cadence, 2 * 60.0 / cycleSeconds, 1e-9);
  EXPECT_NEAR(metrics.strideLength, 2 * parameters.stepLength, 1e-9);
  EXPECT_NEAR(metrics.speed, 2 * parameters.stepLength / cycleSeconds, 1e-9);
  EXPECT_EQ(metrics.cycles, 3);
  EXPECT_EQ(metrics.frames, static_cast<int>(frames.size()));
  for (const auto& leg : metrics.legs) {
    EXPECT_EQ(leg.landings, 3);
    EXPECT_GT(leg.singularEntriesPerCycle, 0.0);
    EXPECT_GT(leg.singularTimePerCycle, 0.0);
    EXPECT_LE(leg.maxStanceSlip, kMaxStanceSlip);
  }
}

TEST(Metrics, DetectsSlipPenetrationAndFloatInDoctoredFrames) {
  GaitParameters parameters;
  parameters.cycles = 1;
  const GaitModel model(parameters);
  auto frames = simulateWalk(model);
  // Push the left (stance) foot 2 mm forward in one State-1 frame: slip 4 mm (out and back).
  for (auto& frame : frames) {
    if (frame.state == 1 && frame.cyclePercent > 5.0) {
      frame.joints[index(Joint::FootL)].x += 0.002;
      break;
    }
  }
  // Land the right foot 3 mm high and sink the left one 1 mm once.
  test_support::lastFrameOf(frames, 1, 2);
  for (auto& frame : frames) {
    if (frame.state == 2 && frame.legs[0].stance) {
      frame.joints[index(Joint::FootR)].y = 0.003;
    }
    if (frame.state == 3 && frame.frame % 5 == 0) {
      frame.joints[index(Joint::FootL)].y = -0.001;
    }
  }
  const GaitMetrics metrics = computeMetrics(model, frames);
  EXPECT_NEAR(metrics.legs[1].maxStanceSlip, 0.004, 1e-9);
  EXPECT_NEAR(metrics.legs[0].maxLandingFloat, 0.003, 1e-12);
  EXPECT_NEAR(metrics.legs[1].maxPenetration, 0.001, 1e-12);
  EXPECT_FALSE(metrics.meetsLimits());
}

TEST(Csv, HeaderHasTheDocumentedColumnsInOrder) {
  const std::string header = csvHeader();
  EXPECT_EQ(
      header.rfind("frame,time,state,cycle_percent,direction,theta_r_deg,zeta_r_deg,theta_l_deg,"
                   "zeta_l_deg,detj_r,detj_l,singular_r,singular_l,branch_r,branch_l,pelvis_x,",
                   0),
      0u);
  // The singular values come after the joints, then the stance flags, so earlier columns keep
  // their places.
  EXPECT_NE(header.find(",hand_l_x,hand_l_y,hand_l_z,sigma_min_r,sigma_max_r,sigma_min_l,"
                        "sigma_max_l,stance_r,stance_l"),
            std::string::npos);
  EXPECT_EQ(header.substr(header.size() - 17), "stance_r,stance_l");
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 15 + 39 + 4 + 2 - 1);
}

TEST(Csv, RowsRoundTripTheFrameValues) {
  GaitParameters parameters;
  parameters.cycles = 1;
  const auto frames = simulateWalk(GaitModel(parameters));
  const FrameData& frame = frames[40];
  std::stringstream row(csvRow(frame));
  std::vector<std::string> cells;
  for (std::string cell; std::getline(row, cell, ',');) {
    cells.push_back(cell);
  }
  ASSERT_EQ(cells.size(), 60u);
  EXPECT_EQ(std::stoi(cells[58]), frame.leg(Side::Right).stance ? 1 : 0);
  EXPECT_EQ(std::stoi(cells[59]), frame.leg(Side::Left).stance ? 1 : 0);
  EXPECT_EQ(std::stoi(cells[0]), frame.frame);
  EXPECT_EQ(std::stod(cells[1]), frame.time);
  EXPECT_EQ(std::stoi(cells[2]), frame.state);
  EXPECT_EQ(std::stod(cells[3]), frame.cyclePercent);
  EXPECT_EQ(std::stoi(cells[4]), frame.direction);
  EXPECT_NEAR(std::stod(cells[6]), test_support::degrees(frame.leg(Side::Right).kneeFlexion),
              1e-12);
  EXPECT_EQ(std::stod(cells[9]), frame.leg(Side::Right).detJ);
  EXPECT_EQ(cells[11], frame.leg(Side::Right).singular ? "1" : "0");
  EXPECT_EQ(cells[13], toString(frame.leg(Side::Right).branch));
  for (std::size_t j = 0; j < kJointCount; ++j) {
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_EQ(std::stod(cells[15 + 3 * j + axis]), frame.joints[j][axis]); // exact round trip
    }
  }
  EXPECT_GT(frame.leg(Side::Right).sigmaMin, 0.0);
  EXPECT_EQ(std::stod(cells[54]), frame.leg(Side::Right).sigmaMin);
  EXPECT_EQ(std::stod(cells[55]), frame.leg(Side::Right).sigmaMax);
  EXPECT_EQ(std::stod(cells[56]), frame.leg(Side::Left).sigmaMin);
  EXPECT_EQ(std::stod(cells[57]), frame.leg(Side::Left).sigmaMax);
}
