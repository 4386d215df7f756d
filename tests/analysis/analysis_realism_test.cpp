// Sagittal scores: a hand-built walk whose resampled cycles are known in closed form, the
// model's walks (invariants: symmetry, periodicity, streaming = stored), and the declared
// outputs (scalar keys, normalised_cycle.csv).
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope/analysis/metrics.h"
#include "gaitscope/analysis/realism.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

using namespace gaitscope;

namespace {

const NormativeReference& shippedReference() {
  static const NormativeReference reference =
      loadNormativeReference(std::filesystem::path(GAITSCOPE_SOURCE_DIR) / "data" / "normative" /
                             std::string(kNormativeDataFileName));
  return reference;
}

double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

// Hand-built walk: 20-frame strides, right foot planted at frames 0–11 of each period, left
// 10 frames later (see core_gait_events_test.cpp); θ and ζ grow linearly with time.
constexpr double kStart = 0.5, kStep = 0.1, kStride = 2.0;
constexpr double kThighRate = 7.0, kThighAt0 = -20.0; // degrees per second, degrees
constexpr double kKneeRate = 3.0, kKneeAt0 = 1.0;

double thighDeg(double t) {
  return kThighAt0 + kThighRate * t;
}
double kneeDeg(double t) {
  return kKneeAt0 + kKneeRate * t;
}

std::vector<FrameData> handBuiltWalk(int frames) {
  std::vector<FrameData> walk;
  for (int f = 0; f < frames; ++f) {
    FrameData frame;
    frame.frame = f;
    frame.time = kStart + kStep * f;
    frame.state = 1;
    frame.legs[0].stance = f % 20 <= 11;
    frame.legs[1].stance = (f + 10) % 20 <= 11;
    for (auto& leg : frame.legs) {
      leg.hipAngle = radians(thighDeg(frame.time));
      leg.kneeFlexion = radians(kneeDeg(frame.time));
    }
    walk.push_back(frame);
  }
  return walk;
}

/// GVS of one stride starting at t0 against a reference mean, straight from the definition.
double strideGvs(double t0, double (*model)(double), const std::array<double, 51>& reference) {
  double sum = 0.0;
  for (int k = 0; k <= 50; ++k) {
    const double difference = model(t0 + kStride * k / 50.0) - reference[k];
    sum += difference * difference;
  }
  return std::sqrt(sum / 51.0);
}

RealismReport defaultWalkReport(int cycles, std::string_view referenceClass = {}) {
  GaitParameters parameters;
  parameters.cycles = cycles;
  const GaitModel model(parameters);
  RealismAccumulator accumulator(shippedReference());
  std::vector<FrameData> frames;
  simulateWalk(model, [&](const FrameData& frame) {
    accumulator.add(frame);
    frames.push_back(frame);
  });
  const double speed = computeMetrics(model, frames).speed;
  return accumulator.report(speed, model.legLength(), referenceClass);
}

void expectSameScores(const RealismReport& a, const RealismReport& b, double tolerance) {
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(a.scores.gvsThighDeg[s], b.scores.gvsThighDeg[s], tolerance);
    EXPECT_NEAR(a.scores.gvsKneeDeg[s], b.scores.gvsKneeDeg[s], tolerance);
    for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
      EXPECT_NEAR(a.cycle.thighDeg[s][k], b.cycle.thighDeg[s][k], tolerance);
      EXPECT_NEAR(a.cycle.kneeDeg[s][k], b.cycle.kneeDeg[s][k], tolerance);
    }
  }
  EXPECT_NEAR(a.scores.gpsDeg, b.scores.gpsDeg, tolerance);
  EXPECT_NEAR(a.footOffPercent(Side::Right), b.footOffPercent(Side::Right), tolerance);
  EXPECT_NEAR(a.kneePeakSwingDeg, b.kneePeakSwingDeg, tolerance);
  EXPECT_EQ(a.kneePeakSwingPercent, b.kneePeakSwingPercent);
}

} // namespace

TEST(Realism, HandBuiltWalkScoresEqualTheDefinitionStrideByStride) {
  // Strides: right 20–40 and 40–60, left 10–30 and 30–50 (66 frames).
  const auto frames = handBuiltWalk(66);
  const NormativeClass& slow = *shippedReference().find("slow");
  const double legLength = 0.9;
  const double speed = slow.dimensionlessSpeedMean * std::sqrt(9.81 * legLength);
  const RealismReport report = computeRealism(shippedReference(), frames, speed, legLength);
  EXPECT_EQ(report.referenceClass, "slow");
  EXPECT_FALSE(report.referenceClassByName);
  EXPECT_NEAR(report.dimensionlessSpeed, slow.dimensionlessSpeedMean, 1e-12);
  EXPECT_EQ(report.referenceFootOffPercent, 62.0);

  const auto thighReference = slow.thighAngleMeanDeg();
  const auto& kneeReference = slow.curve(NormativeQuantity::KneeFlexion).meanDeg;
  const double t = kStart; // time of frame 0
  const double rightStarts[] = {t + 2.0, t + 4.0};
  const double leftStarts[] = {t + 1.0, t + 3.0};
  double squares = 0.0;
  for (int s = 0; s < 2; ++s) {
    const double* starts = s == 0 ? rightStarts : leftStarts;
    // The mean of the per-stride RMS values (not the RMS of the mean curve).
    const double thigh = (strideGvs(starts[0], thighDeg, thighReference) +
                          strideGvs(starts[1], thighDeg, thighReference)) /
                         2.0;
    const double knee = (strideGvs(starts[0], kneeDeg, kneeReference) +
                         strideGvs(starts[1], kneeDeg, kneeReference)) /
                        2.0;
    EXPECT_NEAR(report.scores.gvsThighDeg[s], thigh, 1e-9) << s;
    EXPECT_NEAR(report.scores.gvsKneeDeg[s], knee, 1e-9) << s;
    squares += thigh * thigh + knee * knee;
    EXPECT_EQ(report.strides(s == 0 ? Side::Right : Side::Left), 2);
    // The averaged cycle: both strides' samples, mean start time.
    const double meanStart = (starts[0] + starts[1]) / 2.0;
    for (std::size_t p = 0; p <= 100; ++p) {
      EXPECT_NEAR(report.cycle.thighDeg[s][p], thighDeg(meanStart + kStride * p / 100.0), 1e-9);
      EXPECT_NEAR(report.cycle.kneeDeg[s][p], kneeDeg(meanStart + kStride * p / 100.0), 1e-9);
    }
  }
  EXPECT_NEAR(report.scores.gpsDeg, std::sqrt(squares / 4.0), 1e-9);
  EXPECT_NEAR(report.footOffPercent(Side::Right), 55.0, 1e-9);
  EXPECT_NEAR(report.footOffPercent(Side::Left), 55.0, 1e-9);
  EXPECT_NEAR(report.doubleSupportPercent(), 10.0, 1e-9);
  // ζ grows all the time: its swing peak is at the end of the cycle.
  EXPECT_EQ(report.kneePeakSwingPercent, 100.0);
  EXPECT_NEAR(report.kneePeakSwingDeg, kneeDeg(t + 3.0 + kStride), 1e-9);
  // The reference at 0, 1, …, 100 %.
  for (std::size_t p = 0; p <= 100; p += 2) {
    EXPECT_EQ(report.cycle.referenceThighMeanDeg[p], thighReference[p / 2]);
    EXPECT_EQ(report.cycle.referenceThighSdDeg[p], slow.thighAngleSdStandInDeg()[p / 2]);
    EXPECT_EQ(report.cycle.referenceKneeMeanDeg[p], kneeReference[p / 2]);
    EXPECT_EQ(report.cycle.referenceKneeSdDeg[p],
              slow.curve(NormativeQuantity::KneeFlexion).sdDeg[p / 2]);
  }
  EXPECT_EQ(report.cycle.referenceKneeMeanDeg[1], (kneeReference[0] + kneeReference[1]) / 2.0);
}

TEST(Realism, KneePeakIsSearchedOnlyAfterFootOff) {
  // Right knee: 10° at the strike, 60° at 15 % (stance), 0° at 50 %, a swing peak of 40° at
  // 80 %, 10° at the next strike; foot off at 55 %. Kinks at frames, so exact.
  auto frames = handBuiltWalk(66);
  for (auto& frame : frames) {
    const double phase = (frame.frame % 20) / 20.0;
    double knee = 0.0;
    if (phase <= 0.15) {
      knee = 10.0 + 50.0 / 0.15 * phase;
    } else if (phase <= 0.5) {
      knee = 60.0 - 60.0 / 0.35 * (phase - 0.15);
    } else if (phase <= 0.8) {
      knee = 40.0 / 0.3 * (phase - 0.5);
    } else {
      knee = 40.0 - 150.0 * (phase - 0.8);
    }
    frame.legs[0].kneeFlexion = radians(knee);
  }
  const RealismReport report = computeRealism(shippedReference(), frames, 1.0, 0.9);
  EXPECT_EQ(report.kneePeakSwingPercent, 80.0);
  EXPECT_NEAR(report.kneePeakSwingDeg, 40.0, 1e-9);
}

TEST(Realism, ReferenceClassByNameAndUnknownNames) {
  const auto frames = handBuiltWalk(66);
  const RealismReport byName = computeRealism(shippedReference(), frames, 0.1, 0.9, "very_fast");
  EXPECT_EQ(byName.referenceClass, "very_fast");
  EXPECT_TRUE(byName.referenceClassByName);
  EXPECT_NEAR(byName.dimensionlessSpeed, 0.1 / std::sqrt(9.81 * 0.9), 1e-15);
  EXPECT_THROW(computeRealism(shippedReference(), frames, 0.1, 0.9, "Free"),
               UnknownReferenceClassError);
}

TEST(Realism, NoCompleteStrideGivesNaNScoresButAClass) {
  const RealismReport report = defaultWalkReport(1); // one cycle: no foot strikes twice
  EXPECT_FALSE(report.complete());
  EXPECT_EQ(report.strides(Side::Right), 0);
  EXPECT_TRUE(std::isnan(report.scores.gvsThighDeg[0]));
  EXPECT_TRUE(std::isnan(report.scores.gpsDeg));
  EXPECT_TRUE(std::isnan(report.footOffPercent(Side::Left)));
  EXPECT_TRUE(std::isnan(report.doubleSupportPercent()));
  EXPECT_TRUE(std::isnan(report.kneePeakSwingDeg));
  EXPECT_TRUE(std::isnan(report.cycle.kneeDeg[0][50]));
  EXPECT_EQ(report.referenceClass, "free");
}

TEST(Realism, DefaultWalkIsSymmetricAndPeriodic) {
  const RealismReport three = defaultWalkReport(3);
  ASSERT_TRUE(three.complete());
  EXPECT_EQ(three.referenceClass, "free");
  EXPECT_EQ(three.strides(Side::Right), 2);
  EXPECT_EQ(three.strides(Side::Left), 2);
  // States 4–6 mirror States 1–3: the left leg's cycle is the right one's.
  EXPECT_NEAR(three.scores.gvsThighDeg[0], three.scores.gvsThighDeg[1], 1e-9);
  EXPECT_NEAR(three.scores.gvsKneeDeg[0], three.scores.gvsKneeDeg[1], 1e-9);
  // Periodic walk: forty cycles average to the same cycle as three.
  const RealismReport forty = defaultWalkReport(40);
  EXPECT_EQ(forty.strides(Side::Right), 39);
  expectSameScores(three, forty, 1e-9);
  EXPECT_NEAR(three.footOffPercent(Side::Right), 50.0, 1e-9);
  EXPECT_EQ(three.doubleSupportPercent(), 0.0);
  EXPECT_GE(three.kneePeakSwingPercent, three.footOffPercent(Side::Right));
  // Naming another class changes the scores, not the model's cycle.
  const RealismReport slow = defaultWalkReport(3, "slow");
  EXPECT_EQ(slow.referenceClass, "slow");
  EXPECT_NE(slow.scores.gvsKneeDeg[0], three.scores.gvsKneeDeg[0]);
  EXPECT_EQ(slow.cycle.kneeDeg, three.cycle.kneeDeg);
}

TEST(Realism, ReversedWalkScoresLikeTheStraightWalk) {
  GaitParameters parameters;
  parameters.cycles = 5;
  parameters.reverseAtCycle = 2;
  const auto frames = simulateWalk(GaitModel(parameters));
  const RealismReport reversed = computeRealism(shippedReference(), frames, 1.2, 0.91);
  const RealismReport straight = defaultWalkReport(3);
  EXPECT_GE(reversed.strides(Side::Right), 2);
  expectSameScores(reversed, straight, 1e-9);
}

TEST(RealismOutput, ScalarKeysAreUniqueAndCoverTheIssue) {
  std::set<std::string_view> keys;
  for (const auto& scalar : realismScalars()) {
    EXPECT_TRUE(keys.insert(scalar.key).second) << scalar.key;
    EXPECT_FALSE(scalar.description.empty());
  }
  for (const char* key :
       {"dimensionless_speed", "gvs_thigh_right_deg", "gvs_knee_right_deg", "gvs_thigh_left_deg",
        "gvs_knee_left_deg", "gps_sagittal_deg", "foot_off_percent_right", "foot_off_percent_left",
        "double_support_percent", "knee_peak_swing_deg", "knee_peak_swing_percent"}) {
    EXPECT_TRUE(keys.count(key)) << key;
  }
  const RealismReport report = defaultWalkReport(3);
  const auto value = [&](std::string_view key) {
    for (const auto& scalar : realismScalars()) {
      if (scalar.key == key) {
        return scalar.value(report);
      }
    }
    return std::nan("");
  };
  EXPECT_EQ(value("gvs_knee_left_deg"), report.scores.gvsKneeDeg[1]);
  EXPECT_EQ(value("gvs_thigh_right_deg"), report.scores.gvsThighDeg[0]);
  EXPECT_EQ(value("gps_sagittal_deg"), report.scores.gpsDeg);
  EXPECT_EQ(value("foot_off_percent_left"), report.footOffPercent(Side::Left));
  EXPECT_EQ(value("strides_right"), 2.0);
}

TEST(RealismOutput, NormalisedCycleCsvHasTheDocumentedColumnsAndRoundTrips) {
  const RealismReport report = defaultWalkReport(3);
  std::ostringstream out;
  writeNormalisedCycleCsv(out, report.cycle);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "cycle_percent,thigh_right_deg,knee_right_deg,thigh_left_deg,knee_left_deg,"
                  "reference_thigh_mean_deg,reference_thigh_sd_deg,reference_knee_mean_deg,"
                  "reference_knee_sd_deg");
  const std::array<const CycleCurve*, 8> curves = {
      &report.cycle.thighDeg[0],           &report.cycle.kneeDeg[0],
      &report.cycle.thighDeg[1],           &report.cycle.kneeDeg[1],
      &report.cycle.referenceThighMeanDeg, &report.cycle.referenceThighSdDeg,
      &report.cycle.referenceKneeMeanDeg,  &report.cycle.referenceKneeSdDeg};
  int rows = 0;
  for (; std::getline(in, line); ++rows) {
    std::istringstream row(line);
    std::vector<std::string> cells;
    for (std::string cell; std::getline(row, cell, ',');) {
      cells.push_back(cell);
    }
    ASSERT_EQ(cells.size(), 9u) << line;
    EXPECT_EQ(std::stoi(cells[0]), rows);
    for (std::size_t c = 0; c < 8; ++c) {
      EXPECT_EQ(std::stod(cells[c + 1]), (*curves[c])[rows]) << line;
    }
  }
  EXPECT_EQ(rows, 101);

  std::ostringstream empty;
  writeNormalisedCycleCsv(empty, defaultWalkReport(1).cycle);
  EXPECT_NE(empty.str().find("\n50,,,,,"), std::string::npos); // no stride: empty model cells
}

TEST(Realism, SharedOrLentReferenceScoresBitForBitLikeAnOwnedCopy) {
  // Four and five cycles: three and four strides per leg (means by division and by the
  // exact reciprocal of a power of two).
  for (const int cycles : {4, 5}) {
    GaitParameters parameters;
    parameters.cycles = cycles;
    const GaitModel model(parameters);
    const auto frames = simulateWalk(model);
    const double speed = computeMetrics(model, frames).speed;
    const auto shared = std::make_shared<const NormativeReference>(shippedReference());
    // A lent reference: a shared_ptr with an empty owner, as checkWalk passes its caller's.
    const std::shared_ptr<const NormativeReference> lent(std::shared_ptr<const void>(),
                                                         &shippedReference());
    RealismAccumulator owned(shippedReference()), sharing(shared), lending(lent);
    EXPECT_EQ(&sharing.reference(), shared.get());
    EXPECT_EQ(&lending.reference(), &shippedReference());
    for (const FrameData& frame : frames) {
      owned.add(frame);
      sharing.add(frame);
      lending.add(frame);
    }
    const RealismReport expected = owned.report(speed, model.legLength());
    ASSERT_EQ(expected.strides(Side::Right), cycles - 1);
    for (const RealismAccumulator* accumulator : {&sharing, &lending}) {
      const RealismReport report = accumulator->report(speed, model.legLength());
      EXPECT_EQ(report.referenceClass, expected.referenceClass);
      EXPECT_EQ(report.scores.gvsThighDeg, expected.scores.gvsThighDeg);
      EXPECT_EQ(report.scores.gvsKneeDeg, expected.scores.gvsKneeDeg);
      EXPECT_EQ(report.scores.gpsDeg, expected.scores.gpsDeg);
      EXPECT_EQ(report.gpsByClassDeg, expected.gpsByClassDeg);
      EXPECT_EQ(report.cycle.thighDeg, expected.cycle.thighDeg);
      EXPECT_EQ(report.cycle.kneeDeg, expected.cycle.kneeDeg);
      EXPECT_EQ(report.cycle.referenceThighMeanDeg, expected.cycle.referenceThighMeanDeg);
      EXPECT_EQ(report.kneePeakSwingDeg, expected.kneePeakSwingDeg);
    }
  }
  EXPECT_THROW(RealismAccumulator(std::shared_ptr<const NormativeReference>()),
               std::invalid_argument);
  EXPECT_THROW(RealismAccumulator(std::make_shared<const NormativeReference>()),
               std::invalid_argument);
}
