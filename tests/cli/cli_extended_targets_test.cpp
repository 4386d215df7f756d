// The extended model against the targets of issue 18, measured from `gaitscope simulate`'s
// CSV in plain code: strides from the stance columns' foot strikes (a stride with a frame
// outside the cycle, state 0, is not a gait cycle), foot off and double support from the
// contact, the knee's peaks on the stride's linearly resampled curve, the pelvis's forward
// speed frame by frame, and the sagittal GPS against the `free` class read from the data file
// by the definitions of Baker et al. 2009. Defaults and the fitted preset
// (data/presets/normal-walk.json, which must also pass `check`).
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"
#include "curve_support.h"
#include "gaitscope/io/data_paths.h"

using gaitscope::testing::CliTest;
using gaitscope::testing::readCsvColumns;
using gaitscope::testing::resample;
using gaitscope::testing::sourcePath;

namespace {

using Columns = std::map<std::string, std::vector<double>>;

/// What one stride of one leg measures.
struct StrideMeasures {
  double footOffPercent = 0.0, doubleSupportPercent = 0.0;
  double loadingKneeDeg = 0.0, loadingKneePercent = 0.0; ///< the knee's peak before 30 %
  double swingKneeDeg = 0.0, swingKneePercent = 0.0;     ///< its peak after foot off
  double slowestPelvisFraction = 0.0; ///< slowest forward pelvis step / the stride's mean step
  std::array<double, 51> thigh{}, knee{};
};

std::vector<StrideMeasures> measureStrides(Columns& csv, const std::string& side) {
  const std::string other = side == "r" ? "l" : "r";
  const auto& time = csv["time"];
  const auto& state = csv["state"];
  const auto& own = csv["stance_" + side];
  const auto& opposite = csv["stance_" + other];
  const auto& theta = csv["theta_" + side + "_deg"];
  const auto& zeta = csv["zeta_" + side + "_deg"];
  const auto& pelvisX = csv["pelvis_x"];
  std::vector<std::size_t> strikes;
  for (std::size_t i = 1; i < own.size(); ++i)
    if (own[i] == 1.0 && own[i - 1] == 0.0)
      strikes.push_back(i);
  std::vector<StrideMeasures> strides;
  for (std::size_t n = 0; n + 1 < strikes.size(); ++n) {
    const std::size_t a = strikes[n], b = strikes[n + 1];
    if (std::any_of(state.begin() + a, state.begin() + b + 1, [](double s) { return s == 0.0; }))
      continue;
    StrideMeasures m;
    const double duration = time[b] - time[a];
    std::size_t off = a;
    while (own[off + 1] == 1.0)
      ++off;
    m.footOffPercent = 100.0 * (time[off] - time[a]) / duration;
    double both = 0.0;
    for (std::size_t i = a + 1; i <= b; ++i)
      if (own[i] == 1.0 && opposite[i] == 1.0 && own[i - 1] == 1.0 && opposite[i - 1] == 1.0)
        both += time[i] - time[i - 1];
    m.doubleSupportPercent = 100.0 * both / duration;
    const std::vector<double> t(time.begin() + a, time.begin() + b + 1);
    const std::vector<double> th(theta.begin() + a, theta.begin() + b + 1);
    const std::vector<double> ze(zeta.begin() + a, zeta.begin() + b + 1);
    m.thigh = resample<51>(t, th);
    m.knee = resample<51>(t, ze);
    const auto knee101 = resample<101>(t, ze);
    const auto loading = std::max_element(knee101.begin(), knee101.begin() + 30);
    m.loadingKneeDeg = *loading;
    m.loadingKneePercent = static_cast<double>(loading - knee101.begin());
    const auto swing = std::max_element(
        knee101.begin() + static_cast<long>(std::ceil(m.footOffPercent)), knee101.end());
    m.swingKneeDeg = *swing;
    m.swingKneePercent = static_cast<double>(swing - knee101.begin());
    const double mean = (pelvisX[b] - pelvisX[a]) / static_cast<double>(b - a);
    double slowest = mean;
    for (std::size_t i = a + 1; i <= b; ++i)
      slowest = std::min(slowest, pelvisX[i] - pelvisX[i - 1]);
    m.slowestPelvisFraction = slowest / mean;
    strides.push_back(m);
  }
  return strides;
}

/// The `free` class's thigh (hip flexion − pelvic tilt) and knee means at 0, 2, …, 100 %.
std::array<std::array<double, 51>, 2> freeClassMeans() {
  Columns data = readCsvColumns(sourcePath("data/normative") /
                                std::string(gaitscope::io::kNormativeDataFileName));
  std::ifstream in(sourcePath("data/normative") /
                   std::string(gaitscope::io::kNormativeDataFileName));
  std::string line;
  std::getline(in, line);
  std::array<std::array<double, 51>, 2> means{};
  std::size_t row = 0, k = 0;
  while (std::getline(in, line)) {
    if (line.rfind("free,", 0) == 0 && k < 51) {
      means[0][k] = data["hip_flexion_mean_deg"][row] - data["pelvic_tilt_mean_deg"][row];
      means[1][k] = data["knee_flexion_mean_deg"][row];
      ++k;
    }
    ++row;
  }
  EXPECT_EQ(k, 51u) << "the data file's free class has 51 samples";
  return means;
}

/// Sagittal GPS (RMS of the four GVS), each GVS the mean over the leg's strides of the RMS
/// difference from the reference mean over the 51 samples.
double gpsAgainstFree(const std::vector<StrideMeasures>& right,
                      const std::vector<StrideMeasures>& left) {
  const auto means = freeClassMeans();
  const auto gvs = [&](const std::vector<StrideMeasures>& strides, int angle) {
    double sum = 0.0;
    for (const StrideMeasures& stride : strides) {
      const auto& curve = angle == 0 ? stride.thigh : stride.knee;
      double squares = 0.0;
      for (std::size_t k = 0; k < 51; ++k)
        squares += (curve[k] - means[angle][k]) * (curve[k] - means[angle][k]);
      sum += std::sqrt(squares / 51.0);
    }
    return sum / static_cast<double>(strides.size());
  };
  double squares = 0.0;
  for (const auto* leg : {&right, &left})
    for (int angle = 0; angle < 2; ++angle)
      squares += gvs(*leg, angle) * gvs(*leg, angle);
  return std::sqrt(squares / 4.0);
}

/// The targets one walk must meet (issue 18).
struct Targets {
  double footOff[2], doubleSupport[2], loadingKnee[2], loadingAt[2], swingKnee[2], swingAt[2];
  double maxGps;
};
constexpr double kSlowestPelvisFraction = 0.30;

class ExtendedTargets : public CliTest {
protected:
  void expectTargets(const std::vector<std::string>& config, const Targets& targets) {
    std::vector<std::string> args = {"simulate", "--csv", "walk.csv", "--set", "cycles=4"};
    args.insert(args.end(), config.begin(), config.end());
    const auto result = run(args);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    Columns csv = readCsvColumns(file("walk.csv"));
    const auto right = measureStrides(csv, "r");
    const auto left = measureStrides(csv, "l");
    ASSERT_GE(right.size(), 3u);
    ASSERT_GE(left.size(), 3u);
    const auto within = [](double value, const double(&range)[2]) {
      return value >= range[0] && value <= range[1];
    };
    for (const auto* leg : {&right, &left}) {
      for (const StrideMeasures& m : *leg) {
        EXPECT_TRUE(within(m.footOffPercent, targets.footOff)) << m.footOffPercent;
        EXPECT_TRUE(within(m.doubleSupportPercent, targets.doubleSupport))
            << m.doubleSupportPercent;
        EXPECT_TRUE(within(m.loadingKneeDeg, targets.loadingKnee)) << m.loadingKneeDeg;
        EXPECT_TRUE(within(m.loadingKneePercent, targets.loadingAt)) << m.loadingKneePercent;
        EXPECT_TRUE(within(m.swingKneeDeg, targets.swingKnee)) << m.swingKneeDeg;
        EXPECT_TRUE(within(m.swingKneePercent, targets.swingAt)) << m.swingKneePercent;
        // The fit may put the pelvis exactly at the bound: allow the rounding of the difference.
        EXPECT_GE(m.slowestPelvisFraction, kSlowestPelvisFraction - 1e-9);
      }
    }
    const double gps = gpsAgainstFree(right, left);
    EXPECT_LE(gps, targets.maxGps);
    // The same walk scored by core (`check`): the same GPS against the named class.
    std::vector<std::string> check = {"check", "--json", "--reference",
                                      "free",  "--set",  "cycles=4"};
    check.insert(check.end(), config.begin(), config.end());
    const auto checked = run(check);
    EXPECT_EQ(checked.exitCode, 0) << checked.err;
    const auto at = checked.out.find("\"gps_sagittal_deg\":");
    ASSERT_NE(at, std::string::npos) << checked.out;
    EXPECT_NEAR(std::stod(checked.out.substr(at + 19)), gps, 1e-9);
    const StrideMeasures& m = right.front();
    std::printf("[ extended ] GPS %.3f deg, foot off %.2f %%, double support %.2f %%, loading "
                "knee %.1f deg at %.0f %%, swing knee %.1f deg at %.0f %%, slowest pelvis %.3f "
                "of its mean\n",
                gps, m.footOffPercent, m.doubleSupportPercent, m.loadingKneeDeg,
                m.loadingKneePercent, m.swingKneeDeg, m.swingKneePercent, m.slowestPelvisFraction);
  }
};

} // namespace

TEST_F(ExtendedTargets, DefaultsWalkCloserToNormalThanATypicalHealthySubject) {
  expectTargets({"--set", "model=extended"},
                {{55, 64}, {12, 26}, {10, 25}, {5, 20}, {50, 68}, {64, 80}, 6.0});
}

// The preset is the fit's walk (fit --set model=extended --reference free, the default keys),
// its dt scaled afterwards so its dimensionless speed is the free class's mean (the scores
// do not depend on dt: the curves are normalised to the cycle).
TEST_F(ExtendedTargets, TheFittedPresetMeetsTheTighterTargets) {
  expectTargets({sourcePath("data/presets/normal-walk.json").string()},
                {{57, 62}, {15, 24}, {12, 25}, {6, 18}, {52, 66}, {66, 78}, 4.5});
  const auto checked =
      run({"check", "--json", sourcePath("data/presets/normal-walk.json").string()});
  ASSERT_EQ(checked.exitCode, 0) << checked.err;
  const auto at = checked.out.find("\"reference_class\": \"free\"");
  EXPECT_NE(at, std::string::npos) << "free is the class nearest its speed: " << checked.out;
}
