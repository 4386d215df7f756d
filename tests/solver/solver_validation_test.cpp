// Validation: every range check and every feasibility check names its key, the value and
// what is allowed, before any frame is solved.
#include <algorithm>

#include <gtest/gtest.h>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

using namespace gaitscope;

namespace {

/// Whether `issue` names `field`, first or among the other keys involved.
bool involves(const ParameterIssue& issue, const std::string& field) {
  return issue.field == field ||
         std::any_of(issue.alsoInvolved.begin(), issue.alsoInvolved.end(),
                     [&](const KeySetting& key) { return key.field == field; });
}

/// The first issue that names `field`, or nullptr.
const ParameterIssue* findIssue(const std::vector<ParameterIssue>& issues,
                                const std::string& field) {
  auto it = std::find_if(issues.begin(), issues.end(),
                         [&](const ParameterIssue& issue) { return involves(issue, field); });
  return it == issues.end() ? nullptr : &*it;
}

struct RangeCase {
  const char* field;
  void (*apply)(GaitParameters&);
};

} // namespace

TEST(Validation, DefaultsAreFeasible) {
  EXPECT_TRUE(validateParameters(GaitParameters{}).empty());
}

class RangeRejection : public ::testing::TestWithParam<RangeCase> {};

TEST_P(RangeRejection, NamesTheFieldTheValueAndTheAllowedRange) {
  GaitParameters parameters;
  GetParam().apply(parameters);
  const auto issues = validateParameters(parameters);
  const ParameterIssue* issue = findIssue(issues, GetParam().field);
  ASSERT_NE(issue, nullptr) << "no issue names " << GetParam().field;
  EXPECT_FALSE(issue->value.empty());
  EXPECT_FALSE(issue->allowed.empty());
  EXPECT_NE(issue->message().find(GetParam().field), std::string::npos);
  EXPECT_THROW(GaitModel{parameters}, ParameterError);
}

INSTANTIATE_TEST_SUITE_P(
    EveryRange, RangeRejection,
    ::testing::Values(
        RangeCase{"upper_leg_length", [](GaitParameters& p) { p.upperLegLength = 0.0; }},
        RangeCase{"upper_leg_length", [](GaitParameters& p) { p.upperLegLength = -0.4; }},
        RangeCase{"lower_leg_length", [](GaitParameters& p) { p.lowerLegLength = 0.0; }},
        RangeCase{"theta_max_deg", [](GaitParameters& p) { p.thetaMaxDeg = 0.0; }},
        RangeCase{"theta_max_deg", [](GaitParameters& p) { p.thetaMaxDeg = 95.0; }},
        RangeCase{"step_length", [](GaitParameters& p) { p.stepLength = -0.1; }},
        RangeCase{"lean.c0_deg", [](GaitParameters& p) { p.lean.c0Deg = 80.0; }},
        RangeCase{"lean.c1", [](GaitParameters& p) { p.lean.c1DegPerS = std::nan(""); }},
        RangeCase{"dt", [](GaitParameters& p) { p.timeStep = 0.0; }},
        RangeCase{"steps_per_state", [](GaitParameters& p) { p.stepsPerState = 1; }},
        RangeCase{"singular_threshold", [](GaitParameters& p) { p.singularThreshold = 0.0; }},
        RangeCase{"singular_threshold", [](GaitParameters& p) { p.singularThreshold = 0.9; }},
        RangeCase{"swing_dzeta_deg", [](GaitParameters& p) { p.swingDzetaDeg = -1.0; }},
        RangeCase{"swing_dtheta_deg", [](GaitParameters& p) { p.swingDthetaDeg = 30.0; }},
        RangeCase{"cycles", [](GaitParameters& p) { p.cycles = 0; }},
        RangeCase{"reverse_at_cycle", [](GaitParameters& p) { p.reverseAtCycle = 3; }},
        RangeCase{"reverse_at_cycle", [](GaitParameters& p) { p.reverseAtCycle = 0; }},
        RangeCase{"turn_frames", [](GaitParameters& p) { p.turnFrames = 0; }},
        RangeCase{"body.hip_width", [](GaitParameters& p) { p.body.hipWidth = -0.1; }},
        RangeCase{"body.torso_length", [](GaitParameters& p) { p.body.torsoLength = 0.0; }},
        RangeCase{"body.torso_width", [](GaitParameters& p) { p.body.torsoWidth = 0.0; }},
        RangeCase{"body.torso_depth", [](GaitParameters& p) { p.body.torsoDepth = 0.0; }},
        RangeCase{"body.shoulder_width", [](GaitParameters& p) { p.body.shoulderWidth = -1.0; }},
        RangeCase{"body.arm_length", [](GaitParameters& p) { p.body.armLength = 0.0; }},
        RangeCase{"body.neck_length", [](GaitParameters& p) { p.body.neckLength = -0.01; }},
        RangeCase{"body.head_radius", [](GaitParameters& p) { p.body.headRadius = 0.0; }},
        RangeCase{"body.arm_swing", [](GaitParameters& p) { p.body.armSwingGain = -1.0; }}));

TEST(Validation, RejectsAStepTheLegCannotReach) {
  GaitParameters parameters;
  parameters.stepLength = 1.2; // more than the leaning leg can span
  const auto issues = validateParameters(parameters);
  const ParameterIssue* issue = findIssue(issues, "step_length");
  ASSERT_NE(issue, nullptr);
  EXPECT_NE(issue->reason.find("cannot reach"), std::string::npos);
  EXPECT_EQ(issue->value, "1.2");
}

TEST(Validation, TheLongestStepItSuggestsIsFeasibleAndTheNextMillimetresAreNot) {
  GaitParameters parameters;
  parameters.stepLength = 1.5;
  const auto issues = validateParameters(parameters);
  const ParameterIssue* issue = findIssue(issues, "step_length");
  ASSERT_NE(issue, nullptr);
  const std::string prefix = "step_length at most ";
  ASSERT_EQ(issue->allowed.rfind(prefix, 0), 0u) << issue->allowed;
  const double longest = std::stod(issue->allowed.substr(prefix.size()));
  parameters.stepLength = longest;
  EXPECT_TRUE(validateParameters(parameters).empty()) << "suggested " << longest;
  parameters.stepLength = longest + 0.002;
  EXPECT_NE(findIssue(validateParameters(parameters), "step_length"), nullptr);
}

TEST(Validation, RejectsALeanThatMakesTheTargetUnreachable) {
  GaitParameters parameters;
  parameters.lean.c1DegPerS = 0.0;
  parameters.lean.c2DegPerS2 = -50.0; // barely leans: the hip stays behind, the foot can't reach
  EXPECT_NE(findIssue(validateParameters(parameters), "step_length"), nullptr);
}

TEST(Validation, RejectsALeanThatFallsOrLeansBackward) {
  GaitParameters backward;
  backward.lean.c1DegPerS = 100.0;
  backward.lean.c2DegPerS2 = 0.0;
  EXPECT_NE(findIssue(validateParameters(backward), "lean.c2"), nullptr);
  GaitParameters falling;
  falling.lean.c2DegPerS2 = -9000.0;
  EXPECT_NE(findIssue(validateParameters(falling), "lean.c2"), nullptr);
}

TEST(Validation, RejectsASwingThatScrapesTheGround) {
  GaitParameters parameters;
  parameters.swingDzetaDeg = 0.0; // pulled forward straight: the foot digs in
  parameters.swingDthetaDeg = 2.0;
  const auto issues = validateParameters(parameters);
  const ParameterIssue* issue = findIssue(issues, "swing_dzeta_deg");
  ASSERT_NE(issue, nullptr);
  EXPECT_NE(issue->reason.find("below the ground"), std::string::npos);
}

TEST(Validation, RejectsALiftThatCannotBeReached) {
  GaitParameters parameters;
  parameters.thetaMaxDeg = 75.0; // u·sin θmax = 0.44 m: past a 0.4 m step target
  parameters.stepLength = 0.4;
  EXPECT_NE(findIssue(validateParameters(parameters), "theta_max_deg"), nullptr);
  EXPECT_THROW(GaitModel{parameters}, ParameterError);
}

TEST(Validation, ErrorCarriesEveryIssue) {
  GaitParameters parameters;
  parameters.upperLegLength = -1.0;
  parameters.cycles = 0;
  try {
    GaitModel model(parameters);
    FAIL() << "expected ParameterError";
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.issues().size(), 2u);
    EXPECT_NE(std::string(error.what()).find("upper_leg_length = -1"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("cycles = 0"), std::string::npos);
  }
}

// A feasibility issue names first the key whose default would make the walk feasible, with
// the other keys involved after it, and prints every value exactly.
TEST(Validation, BlamesTheKeyThatMakesTheLeanFallNotTheOneLeftAtItsDefault) {
  GaitParameters parameters;
  parameters.lean.c1DegPerS = -100000.0;
  const auto issues = validateParameters(parameters);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "lean.c1");
  EXPECT_EQ(issues[0].value, "-100000");
  ASSERT_EQ(issues[0].alsoInvolved.size(), 1u); // the check's own key, at its default
  EXPECT_EQ(issues[0].alsoInvolved[0].field, "lean.c2");
  EXPECT_EQ(issues[0].message().rfind("lean.c1 = -100000 (with lean.c2 = -520): α reaches", 0), 0u)
      << issues[0].message();
}

TEST(Validation, TooFewStepsPerStateIsBlamedForTheUnreachableStep) {
  // N = 2 frames of 0.01 s: the lean ends at 88.99°, the hip has not moved forward.
  GaitParameters parameters;
  parameters.stepsPerState = 2;
  const auto issues = validateParameters(parameters);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "steps_per_state");
  EXPECT_EQ(issues[0].value, "2");
  EXPECT_TRUE(involves(issues[0], "step_length"));
  EXPECT_NE(issues[0].reason.find("after 0.02 s"), std::string::npos) << issues[0].reason;
  // The same walk is feasible with the default N: the blamed key really is the cause.
  parameters.stepsPerState = GaitParameters{}.stepsPerState;
  EXPECT_TRUE(validateParameters(parameters).empty());
}

TEST(Validation, AChangedKeyThatAloneDoesNotFixItComesAfterOneThatDoes) {
  GaitParameters parameters;
  parameters.stepLength = 1.0;  // unreachable with the default lean
  parameters.timeStep = 0.0105; // changed too, but the step stays unreachable with dt reset
  const auto issues = validateParameters(parameters);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "step_length");
  ASSERT_FALSE(issues[0].alsoInvolved.empty());
  EXPECT_EQ(issues[0].alsoInvolved[0].field, "dt");
  EXPECT_EQ(issues[0].alsoInvolved[0].value, "0.0105");
}

TEST(Validation, PreferKeysPutsTheKeysTheUserSetFirst) {
  ParameterIssue issue{"step_length", "0.65", "…", "…", {{"lean.c1", "-30"}, {"dt", "0.02"}}};
  issue.preferKeys({"dt"});
  EXPECT_EQ(issue.field, "dt");
  EXPECT_EQ(issue.value, "0.02");
  ASSERT_EQ(issue.alsoInvolved.size(), 2u);
  EXPECT_EQ(issue.alsoInvolved[0].field, "step_length");
  EXPECT_EQ(issue.alsoInvolved[1].field, "lean.c1");
  issue.preferKeys({"nothing.involved"});
  EXPECT_EQ(issue.field, "dt");
  issue.preferKeys({"lean.c1", "no.such.key", "step_length"});
  EXPECT_EQ(issue.message(), "lean.c1 = -30 (with step_length = 0.65, dt = 0.02): … (allowed: …)");
  issue.preferKeys({"dt"}); // the others keep their order
  EXPECT_EQ(issue.message(), "dt = 0.02 (with lean.c1 = -30, step_length = 0.65): … (allowed: …)");
}

TEST(Validation, IntegersArePrintedExactly) {
  GaitParameters parameters;
  parameters.cycles = 1000001;
  parameters.turnFrames = 2147483647;
  const auto issues = validateParameters(parameters);
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].message(), "cycles = 1000001: out of range (allowed: integer 1 … 1000000)");
  EXPECT_EQ(issues[1].message(),
            "turn_frames = 2147483647: out of range (allowed: integer 1 … 100000)");
}

TEST(Validation, AReversalWithoutACycleLeftNamesBothKeys) {
  GaitParameters parameters;
  parameters.reverseAtCycle = 3; // of 3 cycles: nothing left to walk back
  const auto issues = validateParameters(parameters);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "reverse_at_cycle");
  EXPECT_TRUE(involves(issues[0], "cycles"));
  EXPECT_NE(issues[0].allowed.find("integer 1 … 2"), std::string::npos) << issues[0].allowed;
}

TEST(Validation, AWalkWithMoreFramesThanFrameNumbersCanCountIsRefused) {
  GaitParameters parameters;
  parameters.stepsPerState = 10000; // 60 000 frames a cycle
  parameters.cycles = 35791;        // 1 + 35791 · 60000 = 2 147 460 001 frames: fits
  // (10 000 frames a state make the default lean fall: other issues, but none on the count.)
  const auto countIssues = [](const std::vector<ParameterIssue>& all) {
    std::vector<ParameterIssue> found;
    for (const ParameterIssue& issue : all)
      if (issue.field == "cycles")
        found.push_back(issue);
    return found;
  };
  EXPECT_TRUE(countIssues(validateParameters(parameters)).empty());
  parameters.cycles = 35792; // 2 147 520 001 frames: one cycle too many
  const auto issues = countIssues(validateParameters(parameters));
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_TRUE(involves(issues[0], "steps_per_state"));
  EXPECT_NE(issues[0].allowed.find("integer 1 … 35791"), std::string::npos) << issues[0].allowed;
  EXPECT_NE(issues[0].reason.find("2147520001 frames"), std::string::npos) << issues[0].reason;
}
