#pragma once
// The extended model's designed targets, in closed form (docs/model.md, "The extended
// model"): computed once per model from the keys, checked by validation before any frame is
// solved, and tracked by the stepper. Private to the solver library. Sagittal coordinates of the
// current walk (forward, up), metres; angles radians; times in frames.
//
// One half cycle, from a foot strike of the leading foot (at the origin) to the strike of
// the other foot, is D frames of double support and S frames of single support:
// - double support: the pelvis moves forward at a constant speed; the leading leg's squared
//   length ρL² eases from its strike value to its loading value (the knee flexes to
//   extended.loading_knee_deg, the pelvis dips), the hip is where both legs reach:
//   x = x0 + Δx·τ, y = √(ρL² − x²), and the trailing leg's length follows,
//   ρT² = ρL² + 2 s x + s² (both feet planted, s apart);
// - single support: the stance leg's thigh and knee follow cubic Hermite curves from the
//   end of double support to the trailing pose of the next strike (matching both ends'
//   angular rates, so the pelvis's velocity is continuous), the hip rides on it; the swing
//   leg's thigh and knee follow Hermite curves from foot off to the landing pose, its knee
//   through extended.swing_knee_deg.

#include <vector>

#include <glm/vec2.hpp>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/kinematics.h"
#include "leg_trig.h"

namespace gaitscope::solver::extended {

/// The pelvis never moves forward slower than this fraction of its mean speed (the range of
/// extended.double_support_speed_percent starts here; single support is checked against it).
inline constexpr double kMinPelvisSpeedFraction = 0.30;
/// The swing knee starts flexing at this multiple of its mean rate to the peak (a push-off
/// that decelerates into the peak; 1.5 is the fastest start without an overshoot).
inline constexpr double kSwingKneeLaunch = 1.5;
/// The swings of the start from rest and of the stop leave and reach a standing pose: their
/// knee and thigh start at their mean rates (there is nothing to catch up).
inline constexpr double kStartStopLaunch = 1.0;
/// No planned joint angle moves faster than this, degrees per percent of the cycle (the
/// fastest normal knee, in swing, is about 3°/%; faster is a pop).
inline constexpr double kMaxJointRateDegPerPercent = 8.0;

/// A leg configuration with its sines and cosines.
struct PlannedPose {
  LegAngles angles;
  detail::LegTrig trig;
};

/// Frames of the extended model's phases.
struct Timing {
  int cycle = 0;              ///< F = 6 N
  int half = 0;               ///< H = 3 N, from one foot strike to the other's
  int doubleSupport = 0;      ///< D, rounded from extended.double_support_percent
  int singleSupport = 0;      ///< S = H − D (also the start from rest and the stop)
  double midstance = 0.0;     ///< frames from a foot strike to the straightest stance knee
  double swingKneePeak = 0.0; ///< frames from foot off to the swing knee's peak
  double swingThigh = 0.0;    ///< frames from foot off to the swing thigh's landing angle
};
Timing timingOf(const params::GaitParameters& p);

/// One leg on the ground and the other in the air, frame by frame (j = 0 … S): the stance
/// leg's planned pose and the hip over the stance foot; the swing leg's planned angles and
/// its foot relative to the hip.
struct SupportPlan {
  std::vector<PlannedPose> stance;
  std::vector<glm::dvec2> hip;
  std::vector<LegAngles> swingAngles;
  std::vector<glm::dvec2> swingFoot;
};

/// Everything the walk tracks, and what validation checks. Indices are frames: k = 0 … D of
/// double support (0 = the strike), j = 0 … S of single support (0 = the end of double
/// support = foot off of the trailing foot; S = the next strike).
struct ExtendedPlan {
  LegGeometry leg;
  double step = 0.0;               ///< s, metres
  double meanTravelPerFrame = 0.0; ///< the pelvis's mean forward travel, 2 s / F, metres
  Timing timing;

  // The strike (k = 0): the hip relative to the leading foot.
  double strikeHipX = 0.0;  ///< x0 (negative: the hip is behind the leading foot)
  double strikeHipY2 = 0.0; ///< its height squared (not positive: no hip reaches both feet)

  /// Double support: the hip relative to the leading foot (k = 0 … D) and the squared
  /// lengths of both legs (for validation).
  std::vector<glm::dvec2> doubleSupportHip;
  std::vector<double> leadLength2, trailLength2;
  /// The angles both legs are solved to in double support (analytic, for validation and
  /// the rates at its ends).
  std::vector<LegAngles> leadAngles, trailAngles;

  SupportPlan single; ///< single support
  /// The start from rest: the left leg stands and the hip rides on it from the standing pose
  /// to the trailing pose of a strike; the right foot swings to the strike.
  SupportPlan start;
  /// The stop after a strike: the leading leg straightens under the hip, the trailing foot
  /// swings to beside it.
  SupportPlan stop;

  /// False when the geometry has no solution (the tables are then incomplete):
  /// validation reports why.
  bool complete = false;
};

/// The plan of a parameter set, in closed form (nothing is solved iteratively).
ExtendedPlan makePlan(const params::GaitParameters& p);

/// Cubic Hermite interpolation between (t0, p0) with slope m0 and (t1, p1) with slope m1.
double hermite(double t, double t0, double t1, double p0, double p1, double m0, double m1);

} // namespace gaitscope::solver::extended
