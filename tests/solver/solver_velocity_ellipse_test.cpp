// The foot velocity ellipse (singular values and left singular vectors of the foot
// Jacobian) against an independent SVD of the finite-difference Jacobian, the identity
// σmin·σmax = |det J|, and the values the walk publishes in every frame.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "gaitscope/solver/kinematics.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

using namespace gaitscope;

namespace {

const LegGeometry kLeg{0.46, 0.45};

/// Central differences of the forward kinematics: nothing shared with footJacobian.
glm::dmat2 finiteDifferenceJacobian(const LegGeometry& leg, const LegAngles& q) {
  const double h = 1e-6;
  auto foot = [&](double theta, double zeta) { return footRelativeToHip(leg, {theta, zeta}); };
  const glm::dvec2 dTheta =
      (foot(q.hipAngle + h, q.kneeFlexion) - foot(q.hipAngle - h, q.kneeFlexion)) / (2 * h);
  const glm::dvec2 dZeta =
      (foot(q.hipAngle, q.kneeFlexion + h) - foot(q.hipAngle, q.kneeFlexion - h)) / (2 * h);
  return glm::dmat2(dTheta, dZeta);
}

/// An independent 2×2 SVD: M = [[a, b], [c, d]] (rows) is a rotation times a diagonal
/// times a rotation; with E = (a+d)/2, F = (a−d)/2, G = (c+b)/2, H = (c−b)/2 the singular
/// values are √(E²+H²) ± √(F²+G²) and the left rotation is (atan2(G, F) + atan2(H, E))/2.
struct ReferenceSvd {
  double sigmaMax, sigmaMin;
  glm::dvec2 majorAxis;
};
ReferenceSvd referenceSvd(const glm::dmat2& m) {
  const double a = m[0][0], b = m[1][0], c = m[0][1], d = m[1][1]; // glm: m[column][row]
  const double e = 0.5 * (a + d), f = 0.5 * (a - d), g = 0.5 * (c + b), h = 0.5 * (c - b);
  const double q = std::hypot(e, h), r = std::hypot(f, g);
  const double angle = 0.5 * (std::atan2(g, f) + std::atan2(h, e));
  return {q + r, std::abs(q - r), {std::cos(angle), std::sin(angle)}};
}

} // namespace

TEST(FootVelocityEllipse, MatchesAnIndependentSvdOfTheFiniteDifferenceJacobian) {
  std::mt19937 random(20240612);
  std::uniform_real_distribution<double> theta(-1.4, 1.4), zeta(0.0, std::numbers::pi);
  for (int sample = 0; sample < 500; ++sample) {
    const LegAngles q{theta(random), zeta(random)};
    const glm::dmat2 j = finiteDifferenceJacobian(kLeg, q);
    const ReferenceSvd reference = referenceSvd(j);
    const FootVelocityEllipse ellipse = footVelocityEllipse(kLeg, q);
    SCOPED_TRACE(testing::Message() << "theta " << q.hipAngle << " zeta " << q.kneeFlexion);
    EXPECT_NEAR(ellipse.sigmaMax, reference.sigmaMax, 1e-8);
    EXPECT_NEAR(ellipse.sigmaMin, reference.sigmaMin, 1e-8);
    EXPECT_LE(ellipse.sigmaMin, ellipse.sigmaMax);
    EXPECT_NEAR(glm::length(ellipse.majorAxis), 1.0, 1e-14);
    EXPECT_NEAR(glm::dot(ellipse.majorAxis, ellipse.minorAxis), 0.0, 1e-14);
    EXPECT_GE(ellipse.majorAxis.x, 0.0);
    // The direction is defined where the two singular values differ.
    if (reference.sigmaMax - reference.sigmaMin > 1e-3) {
      EXPECT_NEAR(std::abs(glm::dot(ellipse.majorAxis, reference.majorAxis)), 1.0, 1e-9);
    }
    // Left singular vectors: |Jᵀ u| is the singular value.
    const glm::dmat2 exact = footJacobian(kLeg, q);
    EXPECT_NEAR(glm::length(glm::transpose(exact) * ellipse.majorAxis), ellipse.sigmaMax, 1e-12);
    EXPECT_NEAR(glm::length(glm::transpose(exact) * ellipse.minorAxis), ellipse.sigmaMin, 1e-12);
  }
}

TEST(FootVelocityEllipse, ProductOfTheSingularValuesIsTheDeterminant) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> theta(-1.4, 1.4), zeta(0.0, std::numbers::pi);
  for (int sample = 0; sample < 500; ++sample) {
    const LegAngles q{theta(random), zeta(random)};
    const FootVelocityEllipse ellipse = footVelocityEllipse(kLeg, q);
    const double absDet = std::abs(jacobianDeterminant(kLeg, q.kneeFlexion));
    EXPECT_NEAR(ellipse.sigmaMin * ellipse.sigmaMax, absDet, 1e-15);
    EXPECT_NEAR(ellipse.sigmaMax / ellipse.sigmaMin, jacobianConditionNumber(kLeg, q),
                1e-9 * jacobianConditionNumber(kLeg, q));
  }
  // Straight: the ellipse is a segment (σmin = 0) of half-length √((u + L)² + L²), the
  // Frobenius norm of J, perpendicular to the leg (θ = 0: forward).
  const FootVelocityEllipse straight = footVelocityEllipse(kLeg, {0.0, 0.0});
  EXPECT_EQ(straight.sigmaMin, 0.0);
  const glm::dmat2 j = footJacobian(kLeg, {0.0, 0.0});
  EXPECT_NEAR(straight.sigmaMax, std::sqrt(glm::dot(j[0], j[0]) + glm::dot(j[1], j[1])), 1e-15);
  EXPECT_NEAR(straight.majorAxis.x, 1.0, 1e-15);
  EXPECT_NEAR(straight.majorAxis.y, 0.0, 1e-15);
}

TEST(FootVelocityEllipse, EveryFrameOfBothSolversCarriesItsLegsSingularValues) {
  for (SolverMode solver : {SolverMode::Corrected, SolverMode::Paper}) {
    GaitParameters parameters;
    parameters.cycles = 2;
    parameters.solver = solver;
    const GaitModel model(parameters);
    const LegGeometry leg{model.upperLeg(), model.lowerLeg()};
    for (const FrameData& frame : simulateWalk(model))
      for (const LegFrame& l : frame.legs) {
        const FootVelocityEllipse expected = footVelocityEllipse(leg, {l.hipAngle, l.kneeFlexion});
        EXPECT_NEAR(l.sigmaMax, expected.sigmaMax, 1e-12) << "frame " << frame.frame;
        EXPECT_NEAR(l.sigmaMin, expected.sigmaMin, 1e-12) << "frame " << frame.frame;
        EXPECT_NEAR(l.sigmaMin * l.sigmaMax, std::abs(l.detJ), 1e-15);
      }
  }
}
