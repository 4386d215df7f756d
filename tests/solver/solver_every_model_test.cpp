// What every walking model guarantees on every frame (each word of params::kModelWords, so
// a new model is held to it by its registration): constant bones, knees that bend backward
// only with det J = u·L·sin ζ and the singular flag from the threshold, no foot below the
// ground, stance feet that stay where they landed, and a simulator copy that continues bit for bit
// through a stop and turn. Each model's own structure is tested in its own file (solver_walk_test,
// solver_extended_walk_test).
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace {

double distance(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::length(a - b);
}

GaitParameters parametersOf(std::string_view model, int cycles) {
  GaitParameters p;
  p.model = std::string(model);
  p.cycles = cycles;
  return p;
}

class EveryModelWalk : public ::testing::TestWithParam<std::string_view> {
protected:
  void SetUp() override {
    model_.emplace(parametersOf(GetParam(), 4));
    frames_ = simulateWalk(*model_);
    ASSERT_GT(frames_.size(), 100u);
  }
  const GaitParameters& p() const { return model_->parameters(); }
  std::optional<GaitModel> model_;
  std::vector<FrameData> frames_;
};

TEST_P(EveryModelWalk, BoneLengthsAreConstantEveryFrame) {
  const auto& b = p().body;
  for (const auto& f : frames_) {
    EXPECT_NEAR(distance(f.joint(Joint::HipR), f.joint(Joint::KneeR)), p().upperLegLength, 1e-12);
    EXPECT_NEAR(distance(f.joint(Joint::KneeR), f.joint(Joint::FootR)), p().lowerLegLength, 1e-12);
    EXPECT_NEAR(distance(f.joint(Joint::HipL), f.joint(Joint::KneeL)), p().upperLegLength, 1e-12);
    EXPECT_NEAR(distance(f.joint(Joint::KneeL), f.joint(Joint::FootL)), p().lowerLegLength, 1e-12);
    EXPECT_NEAR(distance(f.joint(Joint::HipR), f.joint(Joint::HipL)), b.hipWidth, 1e-12);
    EXPECT_NEAR(distance(f.joint(Joint::Pelvis), f.joint(Joint::Neck)), b.torsoLength, 1e-12);
    EXPECT_NEAR(distance(f.joint(Joint::ShoulderR), f.joint(Joint::HandR)), b.armLength, 1e-12);
    EXPECT_NEAR(distance(f.joint(Joint::ShoulderL), f.joint(Joint::HandL)), b.armLength, 1e-12);
    EXPECT_NEAR(distance(f.joint(Joint::Neck), f.joint(Joint::Head)), b.neckLength + b.headRadius,
                1e-12);
  }
}

TEST_P(EveryModelWalk, KneesBendBackwardOnlyAndDetJFollows) {
  for (const auto& f : frames_)
    for (const auto& leg : f.legs) {
      EXPECT_GE(leg.kneeFlexion, 0.0);
      EXPECT_NEAR(leg.detJ, p().upperLegLength * p().lowerLegLength * std::sin(leg.kneeFlexion),
                  1e-15);
      EXPECT_EQ(leg.singular, std::abs(std::sin(leg.kneeFlexion)) < p().singularThreshold);
    }
}

TEST_P(EveryModelWalk, NoFootGoesBelowTheGround) {
  for (const auto& f : frames_) {
    EXPECT_GE(f.joint(Joint::FootR).y, -1e-9) << "frame " << f.frame;
    EXPECT_GE(f.joint(Joint::FootL).y, -1e-9) << "frame " << f.frame;
  }
}

TEST_P(EveryModelWalk, StanceFeetStartOnTheGroundAndStayWhereTheyLanded) {
  for (int side = 0; side < 2; ++side) {
    const Joint foot = side == 0 ? Joint::FootR : Joint::FootL;
    glm::dvec3 planted{};
    bool inStance = false;
    for (const auto& f : frames_) {
      if (f.legs[side].stance) {
        if (!inStance) {
          planted = f.joint(foot);
          EXPECT_NEAR(planted.y, 0.0, 1e-12) << "a stance starts on the ground";
        }
        EXPECT_LE(distance(f.joint(foot), planted), 1e-9) << "frame " << f.frame;
      }
      inStance = f.legs[side].stance;
    }
  }
}

TEST_P(EveryModelWalk, ASimulatorCopyContinuesExactlyAsTheOriginal) {
  const GaitModel model(parametersOf(GetParam(), 2));
  WalkSimulator original(model);
  original.setEndless(true);
  for (int i = 0; i < 150; ++i)
    original.advance();
  original.requestReverse(); // pending: the copies must carry it too
  WalkSimulator copy(original);
  WalkSimulator assigned(model);
  assigned = original;
  // Through the stop, the turn and more walking: every frame the same, bit for bit.
  for (int i = 0; i < 500; ++i) {
    const FrameData a = original.advance();
    for (WalkSimulator* other : {&copy, &assigned}) {
      const FrameData& b = other->advance();
      ASSERT_EQ(a.frame, b.frame);
      ASSERT_EQ(a.state, b.state);
      ASSERT_EQ(a.heading, b.heading);
      for (std::size_t j = 0; j < kJointCount; ++j)
        ASSERT_EQ(a.joints[j], b.joints[j]) << "frame " << a.frame << " joint " << j;
      for (int s = 0; s < 2; ++s)
        ASSERT_EQ(a.legs[s].sigmaMin, b.legs[s].sigmaMin);
    }
  }
  EXPECT_EQ(copy.current().direction, -1); // it turned: the request was copied
  EXPECT_EQ(assigned.current().direction, -1);
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModelWalk, ::testing::ValuesIn(kModelWords),
                         [](const ::testing::TestParamInfo<std::string_view>& info) {
                           return std::string(info.param);
                         });

} // namespace
