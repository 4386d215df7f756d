#include "gaitscope/solver/kinematics.h"

#include <cmath>
#include <limits>

#include "leg_trig.h"

namespace gaitscope::solver {
using detail::foot;
using detail::LegTrig;
using detail::SinCos;
namespace {

glm::dmat2 jacobian(const LegGeometry& leg, const LegTrig& t) {
  const glm::dvec2 dTheta(leg.upper * t.thigh.cos + leg.lower * t.shank.cos,
                          leg.upper * t.thigh.sin + leg.lower * t.shank.sin);
  const glm::dvec2 dZeta(-leg.lower * t.shank.cos, -leg.lower * t.shank.sin);
  return glm::dmat2(dTheta, dZeta); // columns
}

/// The regular inverse step, J⁻¹ = adj(J)/det J with −∂y/∂θ in the lower-left (erratum 1).
LegAngles regularStep(const glm::dmat2& j, double det, glm::dvec2 tipDelta) {
  const double dxdTheta = j[0][0], dydTheta = j[0][1], dxdZeta = j[1][0], dydZeta = j[1][1];
  return {(dydZeta * tipDelta.x - dxdZeta * tipDelta.y) / det,
          (-dydTheta * tipDelta.x + dxdTheta * tipDelta.y) / det};
}

/// The singular branch: eq. 13 projection, then corrected eq. 14.
IkStep singularStep(const LegGeometry& leg, const LegTrig& t, glm::dvec2 tipDelta) {
  IkStep step;
  // Eq. 13: keep only the component perpendicular to the (straight) thigh, the one direction
  // a straight leg can move its tip in.
  const glm::dvec2 perpendicular(t.thigh.cos, t.thigh.sin);
  const double along = glm::dot(perpendicular, tipDelta);
  step.appliedTipDelta = along * perpendicular;
  // Corrected eq. 14: Δθ = Δζ = (cos θ·Δx + sin θ·Δy)/u (the shank keeps its orientation).
  step.delta.hipAngle = along / leg.upper;
  step.delta.kneeFlexion = step.delta.hipAngle;
  step.branch = IkBranch::Singular;
  return step;
}

IkStep stepFrom(const LegGeometry& leg, const LegTrig& t, double sinKnee, glm::dvec2 tipDelta,
                double singularThreshold) {
  if (std::abs(sinKnee) >= singularThreshold) {
    IkStep step;
    step.delta = regularStep(jacobian(leg, t), leg.upper * leg.lower * sinKnee, tipDelta);
    step.branch = IkBranch::Regular;
    step.appliedTipDelta = tipDelta;
    return step;
  }
  return singularStep(leg, t, tipDelta);
}

/// σmax² and |det J| of J from ζ alone: |∂θ|² = u² + L² + 2uL cos ζ, |∂ζ|² = L²,
/// det = uL sin ζ, so σ² = (F ± √(F² − 4 det²))/2 with F the squared Frobenius norm.
struct KneeSingularValues {
  double sigmaMax2;
  double absDet;
};
KneeSingularValues singularValuesFromKnee(const LegGeometry& leg, detail::SinCos knee) {
  const double u = leg.upper, l = leg.lower;
  const double frobenius2 = u * u + 2.0 * l * l + 2.0 * u * l * knee.cos;
  const double det = std::abs(u * l * knee.sin);
  const double disc = std::sqrt(std::max(0.0, frobenius2 * frobenius2 - 4.0 * det * det));
  return {0.5 * (frobenius2 + disc), det};
}

/// 2-norm condition number σmax/σmin = σmax²/|det J| (σmin = |det J|/σmax keeps precision
/// when the two differ a lot); infinity for a straight or folded knee.
double conditionFrom(const KneeSingularValues& s) {
  return s.absDet == 0.0 ? std::numeric_limits<double>::infinity() : s.sigmaMax2 / s.absDet;
}

/// σmax's left singular vector: the eigenvector of J·Jᵀ = [[p, q], [q, r]] for σmax², from
/// the row whose diagonal lies farther below σmax² (no cancellation).
glm::dvec2 majorAxisOf(const glm::dmat2& j, double sigmaMax2) {
  const double p = j[0][0] * j[0][0] + j[1][0] * j[1][0]; // forward row · itself
  const double r = j[0][1] * j[0][1] + j[1][1] * j[1][1]; // up row · itself
  const double q = j[0][0] * j[0][1] + j[1][0] * j[1][1];
  const glm::dvec2 v = p >= r ? glm::dvec2(sigmaMax2 - r, q) : glm::dvec2(q, sigmaMax2 - p);
  const double length = std::sqrt(v.x * v.x + v.y * v.y);
  if (!(length > 0.0))
    return {1.0, 0.0}; // σmin = σmax: every direction is a singular vector
  return v * std::copysign(1.0 / length, v.x); // one division, and forward ≥ 0
}

} // namespace

glm::dvec2 kneeRelativeToHip(const LegGeometry& leg, const LegAngles& q) {
  const detail::SinCos thigh = detail::sinCos(q.hipAngle);
  return {leg.upper * thigh.sin, -leg.upper * thigh.cos};
}

glm::dvec2 footRelativeToHip(const LegGeometry& leg, const LegAngles& q) {
  return foot(leg, LegTrig(q));
}

glm::dmat2 footJacobian(const LegGeometry& leg, const LegAngles& q) {
  return jacobian(leg, LegTrig(q));
}

glm::dmat2 hipOverFootJacobian(const LegGeometry& leg, const LegAngles& q) {
  return -footJacobian(leg, q);
}

double jacobianDeterminant(const LegGeometry& leg, double kneeFlexion) {
  return leg.upper * leg.lower * std::sin(kneeFlexion);
}

double jacobianConditionNumber(const LegGeometry& leg, const LegAngles& q) {
  return conditionFrom(singularValuesFromKnee(leg, detail::sinCos(q.kneeFlexion)));
}

FootVelocityEllipse footVelocityEllipse(const LegGeometry& leg, const LegAngles& q) {
  const LegTrig trig(q);
  const LegFrame frame = detail::describeLeg(leg, q, trig, 0.0);
  const glm::dvec2 major = majorAxisOf(jacobian(leg, trig), frame.sigmaMax * frame.sigmaMax);
  return {frame.sigmaMin, frame.sigmaMax, major, {-major.y, major.x}};
}

IkStep inverseJacobianStep(const LegGeometry& leg, const LegAngles& q, glm::dvec2 tipDelta,
                           double singularThreshold) {
  const LegTrig trig(q);
  return stepFrom(leg, trig, trig.sinKnee(), tipDelta, singularThreshold);
}

IkSolution detail::solveFootTarget(const LegGeometry& leg, const LegAngles& start,
                                   const LegTrig& startTrig, glm::dvec2 footTarget,
                                   double singularThreshold, double tolerance, LegTrig& finalTrig) {
  IkSolution solution;
  solution.angles = start;
  // The paper's step: one inverse-Jacobian update toward the target.
  const IkStep first = stepFrom(leg, startTrig, startTrig.sinKnee(),
                                footTarget - foot(leg, startTrig), singularThreshold);
  solution.branch = first.branch;
  solution.angles.hipAngle += first.delta.hipAngle;
  solution.angles.kneeFlexion += first.delta.kneeFlexion;
  // Closed-loop correction: Newton iterations on the exact FK until the target is reached.
  // Near a straight knee Newton converges linearly (ζ halves each step), hence the cap.
  constexpr int kMaxIterations = 100;
  // Below this |sin ζ| the regular inverse is numerically undefined: use the singular branch.
  constexpr double kStraightKnee = 1e-12;
  for (int iteration = 0;; ++iteration) {
    finalTrig = LegTrig(solution.angles);
    const glm::dvec2 residual = footTarget - foot(leg, finalTrig);
    solution.residual = glm::length(residual);
    solution.iterations = iteration + 1;
    if (solution.residual <= tolerance || iteration == kMaxIterations) {
      break;
    }
    const LegAngles delta =
        stepFrom(leg, finalTrig, finalTrig.sinKnee(), residual, kStraightKnee).delta;
    solution.angles.hipAngle += delta.hipAngle;
    solution.angles.kneeFlexion += delta.kneeFlexion;
    if (solution.angles.kneeFlexion < 0.0) {
      // The knee bends backward only: mirror onto the ζ ≥ 0 branch, keeping the tip's
      // distance (set by |ζ|) and re-aiming the thigh so its direction is kept too.
      const glm::dvec2 tip = footRelativeToHip(leg, solution.angles);
      solution.angles.kneeFlexion = -solution.angles.kneeFlexion;
      const glm::dvec2 mirrored = footRelativeToHip(leg, solution.angles);
      solution.angles.hipAngle += std::atan2(tip.x, -tip.y) - std::atan2(mirrored.x, -mirrored.y);
    }
  }
  return solution;
}

IkSolution solveFootTarget(const LegGeometry& leg, const LegAngles& start, glm::dvec2 footTarget,
                           double singularThreshold, double tolerance) {
  LegTrig finalTrig;
  return detail::solveFootTarget(leg, start, LegTrig(start), footTarget, singularThreshold,
                                 tolerance, finalTrig);
}

LegFrame detail::describeLeg(const LegGeometry& leg, const LegAngles& q, const LegTrig& trig,
                             double singularThreshold) {
  const SinCos knee{trig.sinKnee(), trig.cosKnee()};
  LegFrame frame;
  frame.hipAngle = q.hipAngle;
  frame.kneeFlexion = q.kneeFlexion;
  frame.detJ = leg.upper * leg.lower * knee.sin;
  frame.absSinKnee = std::abs(knee.sin);
  const KneeSingularValues values = singularValuesFromKnee(leg, knee);
  frame.conditionNumber = conditionFrom(values);
  frame.sigmaMax = std::sqrt(values.sigmaMax2);
  frame.sigmaMin = frame.sigmaMax > 0.0 ? values.absDet / frame.sigmaMax : 0.0;
  frame.singular = frame.absSinKnee < singularThreshold;
  frame.branch = frame.singular ? IkBranch::Singular : IkBranch::Regular;
  return frame;
}

LegFrame describeLeg(const LegGeometry& leg, const LegAngles& q, double singularThreshold) {
  return detail::describeLeg(leg, q, LegTrig(q), singularThreshold);
}

const char* toString(IkBranch branch) {
  return branch == IkBranch::Singular ? "singular" : "regular";
}

} // namespace gaitscope::solver
