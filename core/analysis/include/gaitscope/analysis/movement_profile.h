#pragma once
/// @file movement_profile.h
/// The Movement Analysis Profile (Baker et al. 2009) of the sagittal scores: one bar per
/// variable and leg (its GVS) and one for the GPS, each beside the score of a typical healthy
/// subject (the RMS of the reference SD over the cycle, what a subject one SD from the mean
/// everywhere would score) and the smallest clinically important difference.

#include <array>
#include <string_view>

#include "gaitscope/analysis/realism.h"
#include "gaitscope/solver/frame.h"

namespace gaitscope::analysis {

/// The minimal clinically important difference of the GPS, degrees (Baker et al. 2012).
inline constexpr double kGpsMcidDeg = 1.6;

/// One bar of the profile.
struct ProfileBar {
  std::string_view variable; ///< "thigh", "knee" or "gps"
  std::string_view label;    ///< "Thigh (θ)", "Knee (ζ)", "GPS"
  bool hasSide = true;       ///< false for the GPS (both legs)
  solver::Side side = solver::Side::Right;
  double scoreDeg = kNotAvailable;   ///< the walk's GVS (or GPS); NaN without a stride
  double typicalDeg = kNotAvailable; ///< the typical healthy subject's score
  std::string_view jsonKey; ///< its key in check --json's realism object ("gvs_knee_left_deg")
};

/// The profile's bars in drawing order: thigh right, thigh left, knee right, knee left, GPS.
struct MovementProfile {
  std::array<ProfileBar, 5> bars;
};

/// The RMS over the reference's 51 samples (0, 2, …, 100 %) of the SD: the typical healthy
/// subject's GVS for that curve, degrees (NaN when the curve is NaN).
double typicalScoreDeg(const CycleCurve& sdDeg);

/// The profile of `report` (its scores, and its reference curves for the typical scores; the
/// typical GPS is the RMS of the four typical GVS).
MovementProfile movementProfile(const RealismReport& report);

} // namespace gaitscope::analysis
