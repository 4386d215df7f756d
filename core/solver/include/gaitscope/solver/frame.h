#pragma once
/// @file frame.h
/// The per-frame output of the solver: a stable, documented plain struct.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace gaitscope::solver {

/// Joints in output order (CSV columns, VTK point order).
enum class Joint : int {
  Pelvis,
  HipR,
  KneeR,
  FootR,
  HipL,
  KneeL,
  FootL,
  Neck,
  Head,
  ShoulderR,
  HandR,
  ShoulderL,
  HandL
};
inline constexpr std::size_t kJointCount = 13;
inline constexpr std::array<std::string_view, kJointCount> kJointNames = {
    "pelvis", "hip_r", "knee_r",     "foot_r", "hip_l",      "knee_l", "foot_l",
    "neck",   "head",  "shoulder_r", "hand_r", "shoulder_l", "hand_l"};

/// Bones as pairs of joints (VTK lines, in this order).
inline constexpr std::size_t kBoneCount = 12;
inline constexpr std::array<std::array<Joint, 2>, kBoneCount> kBones = {{
    {Joint::Pelvis, Joint::HipR},
    {Joint::HipR, Joint::KneeR},
    {Joint::KneeR, Joint::FootR},
    {Joint::Pelvis, Joint::HipL},
    {Joint::HipL, Joint::KneeL},
    {Joint::KneeL, Joint::FootL},
    {Joint::Pelvis, Joint::Neck},
    {Joint::Neck, Joint::Head},
    {Joint::Neck, Joint::ShoulderR},
    {Joint::ShoulderR, Joint::HandR},
    {Joint::Neck, Joint::ShoulderL},
    {Joint::ShoulderL, Joint::HandL},
}};
inline constexpr std::array<std::string_view, kBoneCount> kBoneNames = {
    "pelvis_hip_r", "thigh_r", "shank_r",    "pelvis_hip_l", "thigh_l",    "shank_l",
    "spine",        "neck",    "clavicle_r", "arm_r",        "clavicle_l", "arm_l"};

constexpr std::size_t index(Joint joint) {
  return static_cast<std::size_t>(joint);
}

enum class Side : int { Right = 0, Left = 1 };

/// The leg a joint belongs to (hip, knee, foot), or nullopt for the upper body.
constexpr std::optional<Side> legOf(Joint joint) {
  switch (joint) {
  case Joint::HipR:
  case Joint::KneeR:
  case Joint::FootR:
    return Side::Right;
  case Joint::HipL:
  case Joint::KneeL:
  case Joint::FootL:
    return Side::Left;
  default:
    return std::nullopt;
  }
}
enum class IkBranch { Regular, Singular }; ///< Which inverse-Jacobian formula a leg used.
const char* toString(IkBranch branch);

/// One leg in one frame. Angles in radians.
struct LegFrame {
  double hipAngle = 0.0;    ///< θ: thigh from the downward vertical, + when the knee is in front
  double kneeFlexion = 0.0; ///< ζ ≥ 0: angle between thigh and shank
  double detJ = 0.0;        ///< u·L·sin ζ, m²
  double absSinKnee = 0.0;  ///< |sin ζ|
  double conditionNumber = 0.0; ///< 2-norm condition number of J, σmax/σmin (∞ when straight)
  /// Singular values of the foot Jacobian J = ∂(foot − hip)/∂(θ, ζ), metres per radian:
  /// J maps the unit circle of joint velocities (θ̇, ζ̇) onto the foot velocity ellipse with
  /// these semi-axes (its axes, the left singular vectors: footVelocityEllipse() in
  /// kinematics.h, computed for the frames that are drawn, not for every solved frame).
  /// σmin·σmax = |det J|, so σmin → 0 (the ellipse flattens into a segment) as the knee
  /// straightens.
  double sigmaMin = 0.0;
  double sigmaMax = 0.0;
  bool singular = false; ///< |sin ζ| < threshold
  IkBranch branch = IkBranch::Regular;
  bool stance = false;     ///< the foot carries the body this frame
  double ikResidual = 0.0; ///< |FK − target| after solving, metres
};

/// Everything the solver says about one frame. Positions in metres, world coordinates:
/// y up, x the walking axis (+x to the right of a side view), z to the walker's right
/// when it faces +x.
struct FrameData {
  int frame = 0;
  double time = 0.0; ///< seconds since the start
  int state = 0;     ///< 0 rest/turn, 1–6 as in the paper
  int cycle = 0;     ///< 0 before the first step, then 1, 2, … (counted over the whole run)
  double cyclePercent = 0.0;    ///< progress through States 1–6 of the current cycle, 0–100
  int direction = 1;            ///< +1 walking toward +x, −1 toward −x
  double heading = 0.0;         ///< yaw about +y, radians; 0 faces +x, π faces −x
  std::array<LegFrame, 2> legs; ///< indexed by Side
  std::array<glm::dvec3, kJointCount> joints{};

  const LegFrame& leg(Side side) const { return legs[static_cast<int>(side)]; }
  const glm::dvec3& joint(Joint j) const { return joints[index(j)]; }
};

/// Cycle percent at which a state starts (state 1–6; state 7 gives 100).
constexpr double cyclePercentAtStateStart(int state) {
  return (state - 1) * 100.0 / 6.0;
}

} // namespace gaitscope::solver
