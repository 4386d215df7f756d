#pragma once
/// @file units.h
/// Angle conversions: radians inside every computation, degrees at the user's edge (keys,
/// CSV columns, messages).

#include <numbers>

namespace gaitscope::params {

/// Radians to degrees.
constexpr double degrees(double radians) {
  return radians * 180.0 / std::numbers::pi;
}
/// Degrees to radians.
constexpr double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

} // namespace gaitscope::params
