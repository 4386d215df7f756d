#pragma once
/// @file gait_cycle.h
/// Time normalisation of a gait cycle: a curve sampled at the frames of one stride (foot
/// strike to the next foot strike, both included) resampled to evenly spaced percents of the
/// stride by linear interpolation.

#include <array>
#include <cstddef>
#include <span>

namespace gaitscope::analysis {

/// Samples for scores: 0, 2, …, 100 % (the normative data's grid).
inline constexpr std::size_t kScoreCycleSamples = 51;
/// Samples for output: 0, 1, …, 100 %.
inline constexpr std::size_t kOutputCycleSamples = 101;

/// Resamples `values` (taken at the strictly increasing `timesSeconds`, at least two) at
/// out.size() evenly spaced times from the first to the last time (both included), by
/// linear interpolation between the neighbouring samples. Throws std::invalid_argument on
/// mismatched sizes, fewer than two samples, fewer than two outputs, or times that do not
/// increase.
void resampleCycle(std::span<const double> timesSeconds, std::span<const double> values,
                   std::span<double> out);

/// A 0, 2, …, 100 % curve at 0, 1, …, 100 %: even percents as given, odd ones halfway
/// between their neighbours (linear interpolation).
std::array<double, kOutputCycleSamples>
toPercentSamples(const std::array<double, kScoreCycleSamples>& everySecondPercent);

} // namespace gaitscope::analysis
