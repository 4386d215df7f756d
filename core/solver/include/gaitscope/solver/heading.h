#pragma once
/// @file heading.h
/// The walker's heading (yaw about +y, radians; 0 faces +x) as world directions.

#include <glm/vec3.hpp>

namespace gaitscope::solver {

/// Unit vector the walker faces, in world coordinates (y up).
glm::dvec3 forwardOf(double heading);
/// Unit vector to the walker's right, in world coordinates.
glm::dvec3 rightOf(double heading);

} // namespace gaitscope::solver
