// The streaming MetricsAccumulator (what `check` runs) against the batch reference it
// replaced (core_metrics_reference.cpp): the same numbers, bit for bit, on the shipped presets
// (both solvers), reversing walks in both directions, doctored frames and walks that stop.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "analysis_metrics_reference.h"
#include "gaitscope/analysis/check.h"
#include "gaitscope/analysis/metrics.h"
#include "gaitscope/params/keys.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

using namespace gaitscope;

namespace {

/// Bitwise equality: "the same numbers" includes the sign of zero and NaN payloads.
::testing::AssertionResult sameBits(const char* expression, double streamed, double reference) {
  if (std::memcmp(&streamed, &reference, sizeof(double)) == 0)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << expression << ": streamed " << streamed << ", reference "
                                       << reference << " (bits differ)";
}

void expectSameMetrics(const GaitMetrics& streamed, const GaitMetrics& reference,
                       const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(streamed.frames, reference.frames);
  EXPECT_EQ(streamed.cycles, reference.cycles);
  EXPECT_TRUE(sameBits("maxIkResidual", streamed.maxIkResidual, reference.maxIkResidual));
  EXPECT_TRUE(sameBits("strideLength", streamed.strideLength, reference.strideLength));
  EXPECT_TRUE(sameBits("cadence", streamed.cadence, reference.cadence));
  EXPECT_TRUE(sameBits("speed", streamed.speed, reference.speed));
  EXPECT_TRUE(sameBits("cycleDuration", streamed.cycleDuration, reference.cycleDuration));
  for (int side = 0; side < 2; ++side) {
    SCOPED_TRACE(side == 0 ? "right leg" : "left leg");
    const LegMetrics& s = streamed.legs[side];
    const LegMetrics& r = reference.legs[side];
    EXPECT_TRUE(sameBits("maxStanceSlip", s.maxStanceSlip, r.maxStanceSlip));
    EXPECT_TRUE(sameBits("maxPenetration", s.maxPenetration, r.maxPenetration));
    EXPECT_TRUE(sameBits("maxLandingFloat", s.maxLandingFloat, r.maxLandingFloat));
    EXPECT_TRUE(sameBits("maxLandingError", s.maxLandingError, r.maxLandingError));
    EXPECT_TRUE(sameBits("maxKneeStepInBandDeg", s.maxKneeStepInBandDeg, r.maxKneeStepInBandDeg));
    EXPECT_TRUE(
        sameBits("maxKneeStepOutBandDeg", s.maxKneeStepOutBandDeg, r.maxKneeStepOutBandDeg));
    EXPECT_TRUE(
        sameBits("singularEntriesPerCycle", s.singularEntriesPerCycle, r.singularEntriesPerCycle));
    EXPECT_TRUE(sameBits("singularTimePerCycle", s.singularTimePerCycle, r.singularTimePerCycle));
    EXPECT_EQ(s.stances, r.stances);
    EXPECT_EQ(s.landings, r.landings);
  }
}

/// The frames of a walk up to where it stops (all of them when it completes).
std::vector<FrameData> framesUntilStop(const GaitModel& model) {
  std::vector<FrameData> frames;
  try {
    simulateWalk(model, [&](const FrameData& frame) { frames.push_back(frame); });
  } catch (const ReachLostError&) {
  }
  return frames;
}

/// A shipped preset onto GaitParameters through core's key table (the JSON parsing itself,
/// with its messages, lives in the app). A key the table does not know fails the test.
GaitParameters presetParameters(const std::filesystem::path& path) {
  using Json = nlohmann::json;
  const auto valueOf = [](const ConfigKey& key, const Json& v) -> KeyValue {
    switch (key.kind) {
    case KeyKind::Number:
      return v.get<double>();
    case KeyKind::Integer:
      return v.get<int>();
    case KeyKind::Word:
      return v.get<std::string>();
    case KeyKind::NullableInteger:
      return v.is_null() ? std::optional<int>() : std::optional<int>(v.get<int>());
    }
    return {};
  };
  GaitParameters parameters;
  std::ifstream in(path);
  const Json document = Json::parse(in);
  std::function<void(const Json&, const std::string&)> apply = [&](const Json& object,
                                                                   const std::string& prefix) {
    for (const auto& [key, value] : object.items()) {
      const std::string name = prefix + key;
      if (value.is_object()) {
        apply(value, name + ".");
        continue;
      }
      const ConfigKey* configKey = findConfigKey(name);
      if (!configKey) {
        ADD_FAILURE() << path << ": key " << name << " is not a configuration key";
        continue;
      }
      configKey->set(parameters, valueOf(*configKey, value));
    }
  };
  apply(document, "");
  return parameters;
}

struct NamedWalk {
  std::string name;
  GaitParameters parameters;
};

std::vector<NamedWalk> walksToCompare() {
  std::vector<NamedWalk> walks{{"default", GaitParameters{}}};
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(GAITSCOPE_SOURCE_DIR) / "data/presets")) {
    // The batch reference knows the seed's states; the extended model's metrics are checked
    // against the frames in solver_extended_walk_test.
    GaitParameters parameters = presetParameters(entry.path());
    if (parameters.model == "seed")
      walks.push_back({entry.path().stem().string(), parameters});
  }
  GaitParameters reversing;
  reversing.cycles = 4;
  reversing.reverseAtCycle = 2;
  walks.push_back({"reversing, corrected", reversing});
  GaitParameters paperLeft = reversing;
  paperLeft.solver = SolverMode::Paper;
  paperLeft.direction = WalkDirection::Left;
  paperLeft.reverseAtCycle = 1;
  walks.push_back({"reversing, paper, walking left", paperLeft});
  return walks;
}

} // namespace

TEST(MetricsAccumulator, ReproducesTheBatchReferenceOnPresetsAndReversingWalks) {
  const std::vector<NamedWalk> walks = walksToCompare();
  ASSERT_GE(walks.size(), 7u); // default, four presets, two reversing walks
  int paperWalks = 0;
  for (const NamedWalk& walk : walks) {
    const GaitModel model(walk.parameters);
    const std::vector<FrameData> frames = framesUntilStop(model);
    ASSERT_FALSE(frames.empty()) << walk.name;
    const GaitMetrics reference = test_support::referenceMetrics(model, frames);
    MetricsAccumulator accumulator(model);
    for (const FrameData& frame : frames)
      accumulator.add(frame);
    expectSameMetrics(accumulator.result(), reference, walk.name);
    expectSameMetrics(computeMetrics(model, frames), reference, walk.name + " (computeMetrics)");
    paperWalks += walk.parameters.solver == SolverMode::Paper;
  }
  EXPECT_GE(paperWalks, 2) << "the paper solver's slips and float must be among the compared";
}

// The comparison above covers the general (std::hypot) case of the horizontal distance, not
// only displacements along an axis: walking left (heading pi, sin pi != 0) the pelvis and the
// paper solver's slipping stance foot move with both horizontal components non-zero.
TEST(MetricsAccumulator, ComparedWalksMoveOffAxis) {
  const std::vector<NamedWalk> walks = walksToCompare();
  const NamedWalk& paperLeft = walks.back();
  ASSERT_EQ(paperLeft.parameters.direction, WalkDirection::Left);
  const std::vector<FrameData> frames = framesUntilStop(GaitModel(paperLeft.parameters));
  int pelvisOffAxis = 0, stanceFootOffAxis = 0;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const auto offAxis = [&](Joint joint) {
      const glm::dvec3 d = frames[i].joint(joint) - frames[i - 1].joint(joint);
      return d.x != 0.0 && d.z != 0.0;
    };
    pelvisOffAxis += frames[i].state != 0 && offAxis(Joint::Pelvis);
    for (const auto& [side, foot] :
         {std::pair{Side::Right, Joint::FootR}, {Side::Left, Joint::FootL}})
      stanceFootOffAxis +=
          frames[i].leg(side).stance && frames[i - 1].leg(side).stance && offAxis(foot);
  }
  EXPECT_GT(pelvisOffAxis, 100);
  EXPECT_GT(stanceFootOffAxis, 10);
}

TEST(MetricsAccumulator, ReproducesTheReferenceOnDoctoredFrames) {
  GaitParameters parameters;
  parameters.cycles = 2;
  const GaitModel model(parameters);
  std::vector<FrameData> frames = simulateWalk(model);
  // Off-axis slips, a landing high, a sunk foot, a large IK residual, a knee jump in band.
  for (FrameData& frame : frames) {
    if (frame.state == 1 && frame.frame % 7 == 0)
      frame.joints[index(Joint::FootL)] += glm::dvec3(0.001, 0.0, 0.0007);
    if (frame.state == 2 && frame.legs[0].stance)
      frame.joints[index(Joint::FootR)].y = 0.003;
    if (frame.state == 3 && frame.frame % 5 == 0)
      frame.joints[index(Joint::FootL)].y = -0.001;
    if (frame.frame == 100)
      frame.legs[1].ikResidual = 0.25;
    if (frame.frame % 11 == 0)
      frame.joints[index(Joint::Pelvis)].z += 1e-4;
  }
  const GaitMetrics reference = test_support::referenceMetrics(model, frames);
  expectSameMetrics(computeMetrics(model, frames), reference, "doctored");
  EXPECT_FALSE(reference.meetsLimits());
}

TEST(MetricsAccumulator, ResultMidwayEqualsTheMetricsOfThePrefix) {
  GaitParameters parameters;
  parameters.cycles = 3;
  const GaitModel model(parameters);
  const std::vector<FrameData> frames = simulateWalk(model);
  MetricsAccumulator accumulator(model);
  EXPECT_EQ(accumulator.result().frames, 0);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    accumulator.add(frames[i]);
    if (i % 37 == 0 || i + 1 == frames.size())
      expectSameMetrics(
          accumulator.result(),
          test_support::referenceMetrics(model, std::span<const FrameData>(frames.data(), i + 1)),
          "prefix of " + std::to_string(i + 1) + " frames");
  }
}

TEST(CheckWalk, StreamsTheWholeWalkAndStopsWhereTheWalkStops) {
  int stopped = 0;
  for (const NamedWalk& walk : walksToCompare()) {
    const GaitModel model(walk.parameters);
    const std::vector<FrameData> frames = framesUntilStop(model);
    const CheckResult result = checkWalk(model);
    expectSameMetrics(result.metrics, test_support::referenceMetrics(model, frames), walk.name);
    EXPECT_EQ(result.singularThreshold, walk.parameters.singularThreshold);
    const bool complete = static_cast<int>(frames.size()) == expectedFrameCount(model);
    EXPECT_EQ(result.completed(), complete) << walk.name;
    EXPECT_EQ(result.passed(), complete && result.metrics.meetsLimits()) << walk.name;
    if (!complete) {
      ++stopped;
      EXPECT_NE(result.stopReason->find("frame"), std::string::npos) << *result.stopReason;
    }
  }
  EXPECT_GE(stopped, 1) << "paper-cannot-walk stops early";
}
