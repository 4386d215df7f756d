// Validation of the extended model: its defaults are feasible, its keys are range-checked
// on every walk, and each infeasible plan is refused before any frame is solved, naming the
// key at fault (the one the user changed, whose default would make the check pass).
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "gaitscope/params/keys.h"
#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope/solver/model_variant.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace {

GaitParameters extendedWalk() {
  GaitParameters p;
  p.model = "extended";
  return p;
}

struct Refusal {
  const char* name;
  const char* key;  ///< the key the issue must name first
  const char* says; ///< a phrase of its reason
  void (*apply)(GaitParameters&);
};

std::ostream& operator<<(std::ostream& out, const Refusal& refusal) {
  return out << refusal.name;
}

} // namespace

TEST(ExtendedValidation, DefaultsAreFeasibleAndTheSeedIgnoresTheExtendedKeys) {
  EXPECT_TRUE(validateParameters(extendedWalk()).empty());
  // An extended key that would be infeasible changes nothing on a seed walk.
  GaitParameters seed;
  seed.extended.loadingKneeDeg = 0.0;
  EXPECT_TRUE(validateParameters(seed).empty());
  seed.model = "extended";
  EXPECT_FALSE(validateParameters(seed).empty());
}

TEST(ExtendedValidation, ExtendedKeysAreRangeCheckedOnEveryWalk) {
  GaitParameters seed;
  seed.extended.doubleSupportSpeedPercent = 20.0; // below the 30 % a pelvis must keep
  const auto issues = validateParameters(seed);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "extended.double_support_speed_percent");
  EXPECT_NE(issues[0].allowed.find("30"), std::string::npos);
}

TEST(ExtendedValidation, KeysBelongToTheirModel) {
  const ModelVariant& extended = *findVariant("extended");
  const auto owned = extended.ownedKeys();
  for (const ConfigKey& key : configKeys()) {
    const bool extendedKey = key.path.starts_with("extended.");
    EXPECT_EQ(key.model == "extended", extendedKey) << key.path;
    EXPECT_EQ(std::find(owned.begin(), owned.end(), key.path) != owned.end(), extendedKey)
        << key.path << ": the variant owns exactly the keys the table gives it";
    EXPECT_EQ(appliesTo(key, "extended"), key.model != "seed") << key.path;
    EXPECT_EQ(appliesTo(key, "seed"), key.model != "extended") << key.path;
  }
  EXPECT_EQ(findConfigKey("theta_max_deg")->model, "seed");
  EXPECT_EQ(modelOf(*findConfigKey("step_length")), "every model");
  EXPECT_EQ(modelOf(*findConfigKey("extended.loading_knee_deg")), "extended");
  EXPECT_EQ(findConfigKey("model")->choices, (std::vector<std::string_view>{"seed", "extended"}));
}

class ExtendedRefusal : public ::testing::TestWithParam<Refusal> {};

TEST_P(ExtendedRefusal, NamesTheKeyBeforeAnyFrameIsSolved) {
  GaitParameters parameters = extendedWalk();
  GetParam().apply(parameters);
  const auto issues = validateParameters(parameters);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, GetParam().key) << issues[0].message();
  EXPECT_NE(issues[0].reason.find(GetParam().says), std::string::npos) << issues[0].message();
  EXPECT_FALSE(issues[0].allowed.empty());
  EXPECT_THROW(GaitModel{parameters}, ParameterError);
}

INSTANTIATE_TEST_SUITE_P(
    EveryCheck, ExtendedRefusal,
    ::testing::Values(
        Refusal{"PaperSolver", "solver", "open-loop",
                [](GaitParameters& p) { p.solver = SolverMode::Paper; }},
        Refusal{"NoDoubleSupportFrame", "extended.double_support_percent", "rounds to 0",
                [](GaitParameters& p) { p.extended.doubleSupportPercent = 0.2; }},
        Refusal{"MidstanceInDoubleSupport", "extended.midstance_percent", "straightest",
                [](GaitParameters& p) { p.extended.midstancePercent = 5.0; }},
        Refusal{"SwingPeakBeforeFootOff", "extended.swing_knee_peak_percent", "peaks",
                [](GaitParameters& p) { p.extended.swingKneePeakPercent = 55.0; }},
        Refusal{"SwingThighBeforeFootOff", "extended.swing_thigh_percent", "landing angle",
                [](GaitParameters& p) { p.extended.swingThighPercent = 52.0; }},
        Refusal{"StepTooLongForTheKnees", "step_length", "cannot both reach",
                [](GaitParameters& p) { p.stepLength = 1.9; }},
        Refusal{"PelvisTooFastForTheLoading", "extended.double_support_speed_percent",
                "out of reach",
                [](GaitParameters& p) { p.extended.doubleSupportSpeedPercent = 90; }},
        Refusal{"TooLittleLoadingFlexion", "extended.loading_knee_deg", "out of reach",
                [](GaitParameters& p) { p.extended.loadingKneeDeg = 10.0; }},
        Refusal{"TooFewFramesForTheStart", "steps_per_state", "the start from rest",
                [](GaitParameters& p) { p.stepsPerState = 3; }},
        Refusal{"TooMuchLoadingForTheStop", "extended.loading_knee_deg", "in one frame",
                [](GaitParameters& p) { p.extended.loadingKneeDeg = 26.0; }},
        Refusal{"SwingFootScrapesTheGround", "extended.swing_knee_deg", "below the ground",
                [](GaitParameters& p) { p.extended.swingKneeDeg = 5.0; }},
        Refusal{"AStraightStrikeKneeSpoilsTheStart", "extended.strike_knee_deg",
                "the start from rest", [](GaitParameters& p) { p.extended.strikeKneeDeg = 0.0; }}),
    [](const ::testing::TestParamInfo<Refusal>& info) { return std::string(info.param.name); });

TEST(ExtendedValidation, TheWholeWalkMustNumberIntoAnInt) {
  GaitParameters parameters = extendedWalk();
  parameters.stepsPerState = 10000;
  parameters.cycles = 1000000;
  const auto issues = validateParameters(parameters);
  ASSERT_FALSE(issues.empty());
  EXPECT_EQ(issues[0].field, "cycles");
  EXPECT_NE(issues[0].allowed.find("with steps_per_state = 10000"), std::string::npos);
}
