#pragma once
/// @file kinematics.h
/// Two-link leg kinematics: forward kinematics, the Jacobians of the paper's three chain
/// forms, and one inverse-Jacobian step (regular and singular branch). Free functions on
/// plain data; angles in radians, lengths in metres, 2D sagittal coordinates (forward, up).

#include <glm/mat2x2.hpp>
#include <glm/vec2.hpp>

#include "gaitscope/solver/frame.h"

namespace gaitscope::solver {

/// Thigh and shank lengths of one leg.
struct LegGeometry {
  double upper = 0.0; ///< u, metres
  double lower = 0.0; ///< L, metres
};

/// Joint angles of one leg.
struct LegAngles {
  double hipAngle = 0.0;    ///< θ from the downward vertical
  double kneeFlexion = 0.0; ///< ζ ≥ 0
};

/// Knee relative to the hip: u·(sin θ, −cos θ).
glm::dvec2 kneeRelativeToHip(const LegGeometry& leg, const LegAngles& q);
/// Foot (leg tip) relative to the hip: (u sin θ + L sin(θ−ζ), −u cos θ − L cos(θ−ζ)).
glm::dvec2 footRelativeToHip(const LegGeometry& leg, const LegAngles& q);

/// ∂(foot − hip)/∂(θ, ζ); columns are ∂/∂θ and ∂/∂ζ (glm is column-major). Also the
/// Jacobian of the paper's eq. 3 (State 1) and eq. 10 (State 2: α is time-driven).
glm::dmat2 footJacobian(const LegGeometry& leg, const LegAngles& q);
/// ∂(hip − foot)/∂(θ, ζ) for the pivoting stance leg of State 3 (eq. 15): exactly −footJacobian.
glm::dmat2 hipOverFootJacobian(const LegGeometry& leg, const LegAngles& q);

/// det J = u·L·sin ζ (eq. 6), the same for all three chain forms up to sign convention.
double jacobianDeterminant(const LegGeometry& leg, double kneeFlexion);
/// 2-norm condition number of footJacobian (infinity at ζ = 0 or π).
double jacobianConditionNumber(const LegGeometry& leg, const LegAngles& q);

/// The foot velocity ellipse of one configuration: footJacobian's singular values (metres
/// per radian, the same as describeLeg's) and left singular vectors (unit, sagittal
/// (forward, up)), from the closed-form 2×2 SVD. The image of the unit joint-velocity circle
/// is the ellipse with semi-axes sigmaMax·majorAxis and sigmaMin·minorAxis;
/// sigmaMin·sigmaMax = |det J|.
struct FootVelocityEllipse {
  double sigmaMin = 0.0;
  double sigmaMax = 0.0;
  glm::dvec2 majorAxis{1.0, 0.0}; ///< sign chosen with forward ≥ 0
  glm::dvec2 minorAxis{0.0, 1.0}; ///< majorAxis turned by +90°
};
FootVelocityEllipse footVelocityEllipse(const LegGeometry& leg, const LegAngles& q);

/// Result of one inverse-Jacobian step.
struct IkStep {
  LegAngles delta; ///< (Δθ, Δζ)
  IkBranch branch = IkBranch::Regular;
  glm::dvec2 appliedTipDelta; ///< the tip displacement actually asked for (after eq. 13 projection)
};

/// One step toward a foot displacement `tipDelta` (relative to the hip), as in the paper
/// with its errata corrected: the regular inverse J⁻¹ (erratum 1) when |sin ζ| ≥ threshold,
/// otherwise the singular branch: project the displacement onto the direction perpendicular
/// to the thigh (eq. 13) and use Δθ = Δζ = (cos θ·Δx + sin θ·Δy)/u (corrected eq. 14).
IkStep inverseJacobianStep(const LegGeometry& leg, const LegAngles& q, glm::dvec2 tipDelta,
                           double singularThreshold);

/// Closed-loop solve: starts from `start`, takes the paper's step toward `footTarget`
/// (relative to the hip), then corrects with Newton iterations on the exact forward
/// kinematics until the residual is below `tolerance` (metres). Keeps ζ ≥ 0.
struct IkSolution {
  LegAngles angles;
  IkBranch branch = IkBranch::Regular; ///< branch of the first (paper) step
  double residual = 0.0;               ///< |FK − target|, metres
  int iterations = 0;
};
IkSolution solveFootTarget(const LegGeometry& leg, const LegAngles& start, glm::dvec2 footTarget,
                           double singularThreshold, double tolerance = 1e-12);

/// Per-leg readouts (det J, |sin ζ|, condition number, singular values, singular flag) for a
/// configuration.
LegFrame describeLeg(const LegGeometry& leg, const LegAngles& q, double singularThreshold);

} // namespace gaitscope::solver
