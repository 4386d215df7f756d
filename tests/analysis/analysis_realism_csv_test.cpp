// The sagittal scores of core against an independent computation from `gaitscope simulate`'s
// CSV: foot contact from the foot height, strides from it, linear resampling, the reference
// read from the data file, and GVS/GPS by their definitions, in plain code.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"
#include "curve_support.h"
#include "gaitscope/analysis/metrics.h"
#include "gaitscope/analysis/realism.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

using namespace gaitscope;
using gaitscope::testing::CliTest;
using gaitscope::testing::readCsvColumns;
using gaitscope::testing::resample;

namespace {

struct IndependentLeg {
  std::vector<std::array<double, 51>> thigh, knee; ///< per stride, at 0, 2, …, 100 %
  std::array<double, 101> thighMean{}, kneeMean{};
  double footOffPercent = 0.0;      ///< mean over strides
  std::vector<std::size_t> strikes; ///< rows of the foot strikes
};

IndependentLeg analyseLeg(std::map<std::string, std::vector<double>>& csv, const std::string& s) {
  const auto& time = csv["time"];
  const auto& footY = csv["foot_" + s + "_y"];
  const auto& theta = csv["theta_" + s + "_deg"];
  const auto& zeta = csv["zeta_" + s + "_deg"];
  std::vector<bool> contact;
  for (double y : footY) {
    contact.push_back(std::abs(y) < 1e-9);
  }
  std::vector<std::size_t> strikes;
  for (std::size_t i = 1; i < contact.size(); ++i) {
    if (contact[i] && !contact[i - 1]) {
      strikes.push_back(i);
    }
  }
  IndependentLeg leg;
  leg.strikes = strikes;
  const std::size_t strides = strikes.size() - 1;
  for (std::size_t n = 0; n < strides; ++n) {
    const std::size_t a = strikes[n], b = strikes[n + 1];
    std::vector<double> t(time.begin() + a, time.begin() + b + 1);
    std::vector<double> th(theta.begin() + a, theta.begin() + b + 1);
    std::vector<double> ze(zeta.begin() + a, zeta.begin() + b + 1);
    leg.thigh.push_back(resample<51>(t, th));
    leg.knee.push_back(resample<51>(t, ze));
    const auto thigh101 = resample<101>(t, th);
    const auto knee101 = resample<101>(t, ze);
    for (std::size_t k = 0; k < 101; ++k) {
      leg.thighMean[k] += thigh101[k] / strides;
      leg.kneeMean[k] += knee101[k] / strides;
    }
    std::size_t off = a;
    while (contact[off + 1]) {
      ++off;
    }
    leg.footOffPercent += 100.0 * (time[off] - time[a]) / (time[b] - time[a]) / strides;
  }
  return leg;
}

double gvs(const std::vector<std::array<double, 51>>& strides, const std::vector<double>& ref) {
  double sum = 0.0;
  for (const auto& stride : strides) {
    double squares = 0.0;
    for (std::size_t k = 0; k < 51; ++k) {
      squares += (stride[k] - ref[k]) * (stride[k] - ref[k]);
    }
    sum += std::sqrt(squares / 51.0);
  }
  return sum / strides.size();
}

class RealismFromCsv : public CliTest {
protected:
  /// Runs `simulate` with the `--set` overrides and core in-process with `parameters` (the
  /// same walk), then compares every score.
  void compare(const std::vector<std::string>& sets, const GaitParameters& parameters,
               const std::string& expectedClass) {
    std::vector<std::string> args = {"simulate", "--csv", "walk.csv"};
    for (const auto& set : sets) {
      args.insert(args.end(), {"--set", set});
    }
    const auto result = run(args);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    auto csv = readCsvColumns(file("walk.csv"));
    auto reference = readCsvColumns(gaitscope::testing::sourcePath("data/normative") /
                                    std::string(kNormativeDataFileName));

    // Leg length from the first frame's joints; speed from the right foot's first and last
    // strikes.
    const auto distance = [&](const std::string& a, const std::string& b) {
      return std::hypot(csv[a + "_x"][0] - csv[b + "_x"][0], csv[a + "_y"][0] - csv[b + "_y"][0],
                        csv[a + "_z"][0] - csv[b + "_z"][0]);
    };
    const double legLength = distance("hip_r", "knee_r") + distance("knee_r", "foot_r");
    IndependentLeg right = analyseLeg(csv, "r");
    IndependentLeg left = analyseLeg(csv, "l");

    // Reference class: nearest mean dimensionless speed; the class rows of the data file.
    const std::size_t a = right.strikes.front(), b = right.strikes.back();
    const double speed =
        std::abs(csv["foot_r_x"][b] - csv["foot_r_x"][a]) / (csv["time"][b] - csv["time"][a]);
    const double froude = speed / std::sqrt(9.81 * legLength);
    std::size_t first = 0;
    double nearest = 1e9;
    const auto& speeds = reference["dimensionless_speed_mean"];
    for (std::size_t row = 0; row < speeds.size(); row += 51) {
      if (std::abs(speeds[row] - froude) < nearest) {
        nearest = std::abs(speeds[row] - froude);
        first = row;
      }
    }
    std::vector<double> thighRef, kneeRef;
    for (std::size_t k = 0; k < 51; ++k) {
      thighRef.push_back(reference["hip_flexion_mean_deg"][first + k] -
                         reference["pelvic_tilt_mean_deg"][first + k]);
      kneeRef.push_back(reference["knee_flexion_mean_deg"][first + k]);
    }
    const double gvsValues[] = {gvs(right.thigh, thighRef), gvs(right.knee, kneeRef),
                                gvs(left.thigh, thighRef), gvs(left.knee, kneeRef)};
    double squares = 0.0;
    for (double value : gvsValues) {
      squares += value * value;
    }

    // Core, streaming, on the same walk.
    const GaitModel model(parameters);
    RealismAccumulator accumulator(loadDefaultNormativeReference());
    std::vector<FrameData> frames;
    simulateWalk(model, [&](const FrameData& frame) {
      accumulator.add(frame);
      frames.push_back(frame);
    });
    const RealismReport report =
        accumulator.report(computeMetrics(model, frames).speed, model.legLength());

    EXPECT_EQ(report.referenceClass, expectedClass);
    EXPECT_NEAR(report.dimensionlessSpeed, froude, 1e-9);
    EXPECT_EQ(report.strides(Side::Right), static_cast<int>(right.thigh.size()));
    EXPECT_EQ(report.strides(Side::Left), static_cast<int>(left.thigh.size()));
    EXPECT_NEAR(report.scores.gvsThighDeg[0], gvsValues[0], 1e-9);
    EXPECT_NEAR(report.scores.gvsKneeDeg[0], gvsValues[1], 1e-9);
    EXPECT_NEAR(report.scores.gvsThighDeg[1], gvsValues[2], 1e-9);
    EXPECT_NEAR(report.scores.gvsKneeDeg[1], gvsValues[3], 1e-9);
    EXPECT_NEAR(report.scores.gpsDeg, std::sqrt(squares / 4.0), 1e-9);
    EXPECT_NEAR(report.footOffPercent(Side::Right), right.footOffPercent, 1e-9);
    EXPECT_NEAR(report.footOffPercent(Side::Left), left.footOffPercent, 1e-9);
    for (std::size_t k = 0; k < 101; ++k) {
      EXPECT_NEAR(report.cycle.thighDeg[0][k], right.thighMean[k], 1e-9);
      EXPECT_NEAR(report.cycle.kneeDeg[1][k], left.kneeMean[k], 1e-9);
    }
    // The right knee's swing peak: the largest averaged sample from foot off on.
    const auto begin = right.kneeMean.begin() + static_cast<long>(std::ceil(right.footOffPercent));
    const auto peak = std::max_element(begin, right.kneeMean.end());
    EXPECT_NEAR(report.kneePeakSwingDeg, *peak, 1e-9);
    EXPECT_EQ(report.kneePeakSwingPercent, static_cast<double>(peak - right.kneeMean.begin()));
    std::printf("[ realism  ] class %s, GVS thigh %.3f/%.3f, knee %.3f/%.3f deg, GPS %.3f deg, "
                "foot off %.2f %%, double support %.2f %%, knee peak %.2f deg at %.0f %%\n",
                report.referenceClass.c_str(), gvsValues[0], gvsValues[2], gvsValues[1],
                gvsValues[3], report.scores.gpsDeg, right.footOffPercent,
                report.doubleSupportPercent(), report.kneePeakSwingDeg,
                report.kneePeakSwingPercent);
  }
};

} // namespace

TEST_F(RealismFromCsv, DefaultWalkScoresMatchAnIndependentComputation) {
  compare({}, GaitParameters{}, "free");
}

TEST_F(RealismFromCsv, SlowerLongerWalkScoresMatchAnIndependentComputation) {
  GaitParameters parameters;
  parameters.stepLength = 0.5;
  parameters.thetaMaxDeg = 25.0;
  parameters.stepsPerState = 24;
  parameters.lean.c2DegPerS2 = -250.0;
  parameters.cycles = 5;
  compare({"step_length=0.5", "theta_max_deg=25", "steps_per_state=24", "lean.c2=-250", "cycles=5"},
          parameters, "slow");
}
