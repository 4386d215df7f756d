#include "gaitscope/kinematics.h"

#include <cmath>
#include <limits>

namespace gaitscope {

glm::dvec2 kneeRelativeToHip(const LegGeometry& leg, const LegAngles& q) {
  return {leg.upper * std::sin(q.hipAngle), -leg.upper * std::cos(q.hipAngle)};
}

glm::dvec2 footRelativeToHip(const LegGeometry& leg, const LegAngles& q) {
  const double shank = q.hipAngle - q.kneeFlexion; // shank angle from the vertical
  return kneeRelativeToHip(leg, q) +
         glm::dvec2(leg.lower * std::sin(shank), -leg.lower * std::cos(shank));
}

glm::dmat2 footJacobian(const LegGeometry& leg, const LegAngles& q) {
  const double shank = q.hipAngle - q.kneeFlexion;
  const glm::dvec2 dTheta(leg.upper * std::cos(q.hipAngle) + leg.lower * std::cos(shank),
                          leg.upper * std::sin(q.hipAngle) + leg.lower * std::sin(shank));
  const glm::dvec2 dZeta(-leg.lower * std::cos(shank), -leg.lower * std::sin(shank));
  return glm::dmat2(dTheta, dZeta); // columns
}

glm::dmat2 hipOverFootJacobian(const LegGeometry& leg, const LegAngles& q) {
  return -footJacobian(leg, q);
}

double jacobianDeterminant(const LegGeometry& leg, double kneeFlexion) {
  return leg.upper * leg.lower * std::sin(kneeFlexion);
}

double jacobianConditionNumber(const LegGeometry& leg, const LegAngles& q) {
  const glm::dmat2 j = footJacobian(leg, q);
  // Singular values of a 2×2 matrix from the trace and determinant of JᵀJ.
  const double a = j[0][0], c = j[0][1], b = j[1][0], d = j[1][1];
  const double frobenius2 = a * a + b * b + c * c + d * d;
  const double det = std::abs(a * d - b * c);
  const double disc = std::sqrt(std::max(0.0, frobenius2 * frobenius2 - 4.0 * det * det));
  const double sigmaMax2 = 0.5 * (frobenius2 + disc);
  const double sigmaMin2 = 0.5 * (frobenius2 - disc);
  if (sigmaMin2 <= 0.0 || det == 0.0) {
    return std::numeric_limits<double>::infinity();
  }
  // σmin² computed as det²/σmax² keeps precision when the two differ a lot.
  return std::sqrt(sigmaMax2 / (det * det / sigmaMax2));
}

IkStep inverseJacobianStep(const LegGeometry& leg, const LegAngles& q, glm::dvec2 tipDelta,
                           double singularThreshold) {
  IkStep step;
  const double sinKnee = std::sin(q.kneeFlexion);
  if (std::abs(sinKnee) >= singularThreshold) {
    // Erratum 1: J⁻¹ = adj(J)/det J with −∂y/∂θ in the lower-left entry.
    const glm::dmat2 j = footJacobian(leg, q);
    const double dxdTheta = j[0][0], dydTheta = j[0][1], dxdZeta = j[1][0], dydZeta = j[1][1];
    const double det = jacobianDeterminant(leg, q.kneeFlexion);
    step.delta.hipAngle = (dydZeta * tipDelta.x - dxdZeta * tipDelta.y) / det;
    step.delta.kneeFlexion = (-dydTheta * tipDelta.x + dxdTheta * tipDelta.y) / det;
    step.branch = IkBranch::Regular;
    step.appliedTipDelta = tipDelta;
    return step;
  }
  // Singular branch. Eq. 13: keep only the component perpendicular to the (straight)
  // thigh, the one direction a straight leg can move its tip in.
  const glm::dvec2 perpendicular(std::cos(q.hipAngle), std::sin(q.hipAngle));
  const double along = glm::dot(perpendicular, tipDelta);
  step.appliedTipDelta = along * perpendicular;
  // Corrected eq. 14: Δθ = Δζ = (cos θ·Δx + sin θ·Δy)/u (the shank keeps its orientation).
  step.delta.hipAngle = along / leg.upper;
  step.delta.kneeFlexion = step.delta.hipAngle;
  step.branch = IkBranch::Singular;
  return step;
}

namespace {
/// Newton step on the exact forward kinematics; falls back to the singular branch only
/// when the knee is numerically straight (det J ≈ 0), where the regular inverse is undefined.
LegAngles newtonStep(const LegGeometry& leg, const LegAngles& q, glm::dvec2 residual) {
  constexpr double kStraightKnee = 1e-12;
  return inverseJacobianStep(leg, q, residual, kStraightKnee).delta;
}
} // namespace

IkSolution solveFootTarget(const LegGeometry& leg, const LegAngles& start, glm::dvec2 footTarget,
                           double singularThreshold, double tolerance) {
  IkSolution solution;
  solution.angles = start;
  // The paper's step: one inverse-Jacobian update toward the target.
  const IkStep first = inverseJacobianStep(leg, start, footTarget - footRelativeToHip(leg, start),
                                           singularThreshold);
  solution.branch = first.branch;
  solution.angles.hipAngle += first.delta.hipAngle;
  solution.angles.kneeFlexion += first.delta.kneeFlexion;
  // Closed-loop correction: Newton iterations on the exact FK until the target is reached.
  // Near a straight knee Newton converges linearly (ζ halves each step), hence the cap.
  constexpr int kMaxIterations = 100;
  glm::dvec2 residual = footTarget - footRelativeToHip(leg, solution.angles);
  int iterations = 0;
  while (glm::length(residual) > tolerance && iterations < kMaxIterations) {
    const LegAngles delta = newtonStep(leg, solution.angles, residual);
    solution.angles.hipAngle += delta.hipAngle;
    solution.angles.kneeFlexion += delta.kneeFlexion;
    if (solution.angles.kneeFlexion < 0.0) {
      // The knee bends backward only: mirror onto the ζ ≥ 0 branch (same tip distance).
      const glm::dvec2 tip = footRelativeToHip(leg, solution.angles);
      solution.angles.kneeFlexion = -solution.angles.kneeFlexion;
      // Re-aim the thigh so the tip direction is kept.
      const glm::dvec2 mirrored = footRelativeToHip(leg, solution.angles);
      solution.angles.hipAngle += std::atan2(tip.x, -tip.y) - std::atan2(mirrored.x, -mirrored.y);
    }
    residual = footTarget - footRelativeToHip(leg, solution.angles);
    ++iterations;
  }
  solution.iterations = iterations + 1;
  solution.residual = glm::length(residual);
  return solution;
}

LegFrame describeLeg(const LegGeometry& leg, const LegAngles& q, double singularThreshold) {
  LegFrame frame;
  frame.hipAngle = q.hipAngle;
  frame.kneeFlexion = q.kneeFlexion;
  frame.detJ = jacobianDeterminant(leg, q.kneeFlexion);
  frame.absSinKnee = std::abs(std::sin(q.kneeFlexion));
  frame.conditionNumber = jacobianConditionNumber(leg, q);
  frame.singular = frame.absSinKnee < singularThreshold;
  frame.branch = frame.singular ? IkBranch::Singular : IkBranch::Regular;
  return frame;
}

const char* toString(IkBranch branch) {
  return branch == IkBranch::Singular ? "singular" : "regular";
}

} // namespace gaitscope
