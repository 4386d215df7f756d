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
  bool stance = false; ///< the foot carries the body this frame
  /// The foot lands this frame after a swing and carries the body from here (a landing
  /// at the end of a step, or the foot put down when the walk stops). Not after the turn,
  /// whose feet pivot instead of swinging.
  bool footStrike = false;
  /// This is the foot's last planted frame before it lifts into a swing (as the walk goes
  /// on from here; not before the turn).
  bool footOff = false;
  double ikResidual = 0.0; ///< |FK − target| after solving, metres
};

/// Everything the solver says about one frame. Positions in metres, world coordinates:
/// y up, x the walking axis (+x to the right of a side view), z to the walker's right
/// when it faces +x.
///
/// What a frame is in the gait cycle is published as facts, the same for every walking
/// model (solver::ModelVariant): walking(), the phase number `state` (its name and place
/// from GaitModel::cycle()), cycleEnd, and per leg stance, footStrike and footOff. Code
/// outside a model variant reads these, never what a phase number means.
struct FrameData {
  int frame = 0;
  double time = 0.0; ///< seconds since the start
  /// The phase of the gait cycle, 1…K as the model numbers them (the seed: States 1–6 of
  /// the paper), or kNotWalking outside the cycle (rest, stop, turn).
  int state = 0;
  int cycle = 0; ///< 0 before the first step, then 1, 2, … (counted over the whole run)
  double cyclePercent = 0.0;    ///< progress through the current cycle, 0–100 (0 outside it)
  int direction = 1;            ///< +1 walking toward +x, −1 toward −x
  bool cycleEnd = false;        ///< this frame ends a gait cycle (cycle percent 100)
  double heading = 0.0;         ///< yaw about +y, radians; 0 faces +x, π faces −x
  std::array<LegFrame, 2> legs; ///< indexed by Side
  std::array<glm::dvec3, kJointCount> joints{};

  /// `state` of the frames outside the gait cycle: the rest at frame 0, a stop, the turn.
  static constexpr int kNotWalking = 0;
  /// True inside the gait cycle (a phase of the model), false at rest, stopping or turning.
  bool walking() const { return state != kNotWalking; }
  const LegFrame& leg(Side side) const { return legs[static_cast<int>(side)]; }
  const glm::dvec3& joint(Joint j) const { return joints[index(j)]; }
};

} // namespace gaitscope::solver
