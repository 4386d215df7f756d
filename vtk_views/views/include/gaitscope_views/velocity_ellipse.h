#pragma once
/// @file velocity_ellipse.h
/// The foot velocity ellipse as the skeleton view and the workspace map draw it: the image
/// of the unit circle of joint velocities (θ̇, ζ̇) under the leg's Jacobian J, centred on
/// the foot, with semi-axes σmax and σmin along J's left singular vectors
/// (gaitscope::solver::footVelocityEllipse), coloured like the leg's |sin ζ|.

#include <array>

#include <glm/vec3.hpp>

namespace gaitscope::views {

/// Drawing scale: a foot velocity of 1 m/s is drawn this many metres long. The ellipse then
/// shows where the foot gets in 0.2 s at a joint speed of 1 rad/s; both views draw a
/// "1 m/s" scale bar of this length.
inline constexpr double kEllipseMetresPerMetrePerSecond = 0.2;

/// An ellipse as drawn, in the view's world coordinates (metres).
struct DrawnEllipse {
  glm::dvec3 centre{0.0};
  glm::dvec3 major{0.0}; ///< semi-axis: σmax · scale along the major direction
  glm::dvec3 minor{0.0}; ///< semi-axis: σmin · scale along the minor direction
  std::array<double, 3> colour{0.0, 0.0, 0.0};
};

} // namespace gaitscope::views
