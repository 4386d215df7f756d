// Leg kinematics: every Jacobian against finite differences, the det J identity, the
// inverse-Jacobian branches against independent derivations, and the closed-loop solve.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gaitscope/solver/kinematics.h"

using namespace gaitscope::solver;

using namespace gaitscope;

namespace {

constexpr double kPi = std::numbers::pi;
const LegGeometry kLeg{0.46, 0.45};

std::vector<LegAngles> sampleConfigurations() {
  std::vector<LegAngles> samples;
  for (double theta = -1.2; theta <= 1.2; theta += 0.3) {
    for (double zeta = 0.0; zeta <= 2.0; zeta += 0.25) {
      samples.push_back({theta, zeta});
    }
  }
  return samples;
}

/// Central differences of any map (θ, ζ) → R².
template <typename F> glm::dmat2 finiteDifferenceJacobian(F map, const LegAngles& q) {
  const double h = 1e-6;
  const glm::dvec2 dTheta =
      (map({q.hipAngle + h, q.kneeFlexion}) - map({q.hipAngle - h, q.kneeFlexion})) / (2 * h);
  const glm::dvec2 dZeta =
      (map({q.hipAngle, q.kneeFlexion + h}) - map({q.hipAngle, q.kneeFlexion - h})) / (2 * h);
  return glm::dmat2(dTheta, dZeta);
}

void expectMatrixNear(const glm::dmat2& a, const glm::dmat2& b, double tolerance) {
  for (int c = 0; c < 2; ++c) {
    for (int r = 0; r < 2; ++r) {
      EXPECT_NEAR(a[c][r], b[c][r], tolerance) << "entry column " << c << " row " << r;
    }
  }
}

} // namespace

TEST(LegKinematics, ForwardKinematicsMatchesTheChainGeometry) {
  for (const auto& q : sampleConfigurations()) {
    const glm::dvec2 knee = kneeRelativeToHip(kLeg, q);
    const glm::dvec2 foot = footRelativeToHip(kLeg, q);
    EXPECT_NEAR(glm::length(knee), kLeg.upper, 1e-15);
    EXPECT_NEAR(glm::length(foot - knee), kLeg.lower, 1e-15);
    // The angle between thigh and shank is the knee flexion (law of cosines).
    const double cosKnee = glm::dot(knee, foot - knee) / (kLeg.upper * kLeg.lower);
    EXPECT_NEAR(cosKnee, std::cos(q.kneeFlexion), 1e-12);
  }
  // Straight and vertical: the foot is u + L below the hip.
  const glm::dvec2 straight = footRelativeToHip(kLeg, {0.0, 0.0});
  EXPECT_NEAR(straight.x, 0.0, 1e-15);
  EXPECT_NEAR(straight.y, -(kLeg.upper + kLeg.lower), 1e-15);
}

TEST(LegKinematics, FootJacobianMatchesFiniteDifferences) {
  for (const auto& q : sampleConfigurations()) {
    const auto fd =
        finiteDifferenceJacobian([](LegAngles a) { return footRelativeToHip(kLeg, a); }, q);
    expectMatrixNear(footJacobian(kLeg, q), fd, 1e-8);
  }
}

TEST(LegKinematics, State1FormEq3HasTheSameJacobian) {
  // Eq. 3: tip measured from the resting foot, y = (u + L) − u cos θ − L cos(θ − ζ).
  auto eq3 = [](LegAngles a) {
    return glm::dvec2(kLeg.upper * std::sin(a.hipAngle) +
                          kLeg.lower * std::sin(a.hipAngle - a.kneeFlexion),
                      (kLeg.upper + kLeg.lower) - kLeg.upper * std::cos(a.hipAngle) -
                          kLeg.lower * std::cos(a.hipAngle - a.kneeFlexion));
  };
  for (const auto& q : sampleConfigurations()) {
    expectMatrixNear(footJacobian(kLeg, q), finiteDifferenceJacobian(eq3, q), 1e-8);
  }
}

TEST(LegKinematics, State2FormCorrectedEq10HasTheSameJacobianForAnyLean) {
  for (double alpha : {kPi / 2, 1.3, 1.1}) {
    // Corrected eq. 10 (erratum 2): hip at ((u+L) cos α, (u+L) sin α) over the stance foot.
    auto eq10 = [alpha](LegAngles a) {
      const double leg = kLeg.upper + kLeg.lower;
      return glm::dvec2(leg * std::cos(alpha) + kLeg.upper * std::sin(a.hipAngle) +
                            kLeg.lower * std::sin(a.hipAngle - a.kneeFlexion),
                        leg * std::sin(alpha) - kLeg.upper * std::cos(a.hipAngle) -
                            kLeg.lower * std::cos(a.hipAngle - a.kneeFlexion));
    };
    for (const auto& q : sampleConfigurations()) {
      expectMatrixNear(footJacobian(kLeg, q), finiteDifferenceJacobian(eq10, q), 1e-8);
    }
  }
}

TEST(LegKinematics, State3FormCorrectedEq15IsMinusJ) {
  const glm::dvec2 pivot(0.65, 0.0);
  // Corrected eq. 15 (erratum 5): hip over the pivoting foot.
  auto eq15 = [&](LegAngles a) {
    return glm::dvec2(pivot.x - kLeg.lower * std::sin(a.hipAngle - a.kneeFlexion) -
                          kLeg.upper * std::sin(a.hipAngle),
                      pivot.y + kLeg.lower * std::cos(a.hipAngle - a.kneeFlexion) +
                          kLeg.upper * std::cos(a.hipAngle));
  };
  for (const auto& q : sampleConfigurations()) {
    expectMatrixNear(hipOverFootJacobian(kLeg, q), finiteDifferenceJacobian(eq15, q), 1e-8);
    expectMatrixNear(hipOverFootJacobian(kLeg, q), -footJacobian(kLeg, q), 0.0);
  }
}

TEST(LegKinematics, DeterminantIsULSinZetaForEveryChainForm) {
  for (const auto& q : sampleConfigurations()) {
    const double expected = kLeg.upper * kLeg.lower * std::sin(q.kneeFlexion);
    EXPECT_NEAR(glm::determinant(footJacobian(kLeg, q)), expected, 1e-14);
    EXPECT_NEAR(glm::determinant(hipOverFootJacobian(kLeg, q)), expected, 1e-14);
    EXPECT_DOUBLE_EQ(jacobianDeterminant(kLeg, q.kneeFlexion), expected);
  }
}

TEST(LegKinematics, ConditionNumberMatchesSingularValues) {
  const LegAngles q{0.3, 0.8};
  const glm::dmat2 j = footJacobian(kLeg, q);
  // Independent: eigenvalues of JᵀJ.
  const glm::dmat2 jtj = glm::transpose(j) * j;
  const double trace = jtj[0][0] + jtj[1][1];
  const double det = glm::determinant(jtj);
  const double root = std::sqrt(trace * trace / 4 - det);
  const double expected = std::sqrt((trace / 2 + root) / (trace / 2 - root));
  EXPECT_NEAR(jacobianConditionNumber(kLeg, q), expected, 1e-9);
  EXPECT_TRUE(std::isinf(jacobianConditionNumber(kLeg, {0.3, 0.0})));
}

TEST(InverseJacobianStep, RegularBranchInvertsJ) {
  for (const auto& q : sampleConfigurations()) {
    if (std::abs(std::sin(q.kneeFlexion)) < 0.1) {
      continue;
    }
    const glm::dvec2 tipDelta(0.003, -0.002);
    const IkStep step = inverseJacobianStep(kLeg, q, tipDelta, 0.1);
    EXPECT_EQ(step.branch, IkBranch::Regular);
    const glm::dvec2 reproduced =
        footJacobian(kLeg, q) * glm::dvec2(step.delta.hipAngle, step.delta.kneeFlexion);
    EXPECT_NEAR(reproduced.x, tipDelta.x, 1e-14);
    EXPECT_NEAR(reproduced.y, tipDelta.y, 1e-14);
    // Corrected eq. 12, both lines, exactly (erratum 3).
    const double s = q.hipAngle - q.kneeFlexion;
    EXPECT_NEAR(kLeg.upper * std::sin(q.kneeFlexion) * step.delta.hipAngle,
                -std::sin(s) * tipDelta.x + std::cos(s) * tipDelta.y, 1e-15);
    EXPECT_NEAR(kLeg.upper * kLeg.lower * std::sin(q.kneeFlexion) * step.delta.kneeFlexion,
                -(kLeg.upper * std::sin(q.hipAngle) + kLeg.lower * std::sin(s)) * tipDelta.x +
                    (kLeg.upper * std::cos(q.hipAngle) + kLeg.lower * std::cos(s)) * tipDelta.y,
                1e-15);
  }
}

TEST(InverseJacobianStep, SingularBranchMovesPerpendicularToTheStraightLeg) {
  for (double theta : {-0.5, 0.0, 0.4}) {
    const LegAngles q{theta, 0.02};
    const glm::dvec2 tipDelta(0.004, 0.003);
    const IkStep step = inverseJacobianStep(kLeg, q, tipDelta, 0.1);
    EXPECT_EQ(step.branch, IkBranch::Singular);
    // Eq. 13: the applied displacement is perpendicular to the thigh.
    EXPECT_NEAR(-std::sin(theta) * step.appliedTipDelta.x +
                    std::cos(theta) * step.appliedTipDelta.y,
                0.0, 1e-16);
    // Corrected eq. 14: Δθ = Δζ = (cos θ Δx + sin θ Δy)/u, with units of 1/length.
    const double expected =
        (std::cos(theta) * tipDelta.x + std::sin(theta) * tipDelta.y) / kLeg.upper;
    EXPECT_DOUBLE_EQ(step.delta.hipAngle, expected);
    EXPECT_DOUBLE_EQ(step.delta.kneeFlexion, expected);
    // Δθ = Δζ moves the tip exactly by J(Δθ, Δζ) = u·(cos θ, sin θ)·Δθ at any ζ.
    const glm::dvec2 moved = footJacobian(kLeg, q) * glm::dvec2(expected, expected);
    EXPECT_NEAR(moved.x, step.appliedTipDelta.x, 1e-15);
    EXPECT_NEAR(moved.y, step.appliedTipDelta.y, 1e-15);
  }
}

TEST(SolveFootTarget, ReachesReachableTargetsOnTheBackwardKneeBranch) {
  for (const auto& goal : sampleConfigurations()) {
    if (goal.kneeFlexion < 0.05) {
      continue;
    }
    const glm::dvec2 target = footRelativeToHip(kLeg, goal);
    // Start a few degrees away, as from the previous frame.
    const LegAngles start{goal.hipAngle - 0.05, goal.kneeFlexion + 0.04};
    const IkSolution solution = solveFootTarget(kLeg, start, target, 0.1);
    EXPECT_LT(solution.residual, 1e-12);
    EXPECT_GE(solution.angles.kneeFlexion, 0.0);
    EXPECT_NEAR(solution.angles.kneeFlexion, goal.kneeFlexion, 1e-9);
    EXPECT_NEAR(solution.angles.hipAngle, goal.hipAngle, 1e-9);
  }
}

TEST(SolveFootTarget, StraightensExactlyAtFullReach) {
  // Full reach is the singular configuration itself: Newton converges linearly there.
  const glm::dvec2 target = footRelativeToHip(kLeg, {0.1, 0.0});
  const IkSolution solution = solveFootTarget(kLeg, {0.12, 0.05}, target, 0.1);
  EXPECT_LT(solution.residual, 1e-10);
  EXPECT_GE(solution.angles.kneeFlexion, 0.0);
  EXPECT_LT(solution.angles.kneeFlexion, 1e-4);
}

TEST(SolveFootTarget, ReportsUnreachableTargetsThroughItsResidual) {
  const glm::dvec2 tooFar(0.0, -(kLeg.upper + kLeg.lower) - 0.05);
  const IkSolution solution = solveFootTarget(kLeg, {0.0, 0.3}, tooFar, 0.1);
  EXPECT_GT(solution.residual, 0.04);
  EXPECT_TRUE(std::isfinite(solution.angles.hipAngle));
}
