#pragma once
// Whole-body joint positions from the two legs' sagittal state: the upper body is derived
// from the legs (never animated on its own), then placed in the world by the heading.

#include <array>

#include <glm/vec2.hpp>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/heading.h"
#include "gaitscope/solver/kinematics.h"
#include "leg_trig.h"

namespace gaitscope::solver::body {

/// Where the current walk sits in the world: its origin on the ground and the heading.
struct Placement {
  glm::dvec3 pelvisGround{0.0}; ///< world (x, 0, z) of the walk's origin (sagittal forward = 0)
  double heading = 0.0;         ///< yaw about +y, radians (0 faces +x); set with setHeading
  detail::SinCos yaw{0.0, 1.0}; ///< sin and cos of heading, kept in step
  void setHeading(double radians) {
    heading = radians;
    yaw = detail::sinCos(radians);
  }
};

/// World positions of every joint. `hip` is the hip joint (pelvis) in sagittal coordinates
/// (forward, up) and `legs` the angles of the right and left leg.
/// `trig` holds each leg's sines and cosines (the per-frame path has them already).
void jointPositions(const params::GaitParameters& p, glm::dvec2 hip,
                    const std::array<LegAngles, 2>& legs,
                    const std::array<detail::LegTrig, 2>& trig, const Placement& placement,
                    std::array<glm::dvec3, kJointCount>& joints);

} // namespace gaitscope::solver::body
