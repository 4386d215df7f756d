#include "gaitscope/analysis/metrics.h"

#include <algorithm>
#include <cmath>

#include "gaitscope/params/units.h"
#include "gaitscope/solver/heading.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace gaitscope::analysis {

bool GaitMetrics::meetsLimits() const {
  return std::all_of(legs.begin(), legs.end(), [](const LegMetrics& leg) {
    return leg.maxStanceSlip <= kMaxStanceSlip && leg.maxPenetration <= kMaxGroundPenetration &&
           leg.maxLandingFloat <= kMaxLandingFloat;
  });
}

namespace {

constexpr std::array<Joint, 2> kFeet = {Joint::FootR, Joint::FootL};

/// Length of a horizontal displacement, equal to std::hypot(dx, dz) bit for bit. Most
/// displacements have an exactly zero component (the walk stays on its axis, the stance
/// foot does not move), and hypot(x, ±0) = |x| by definition (C Annex F), so the costly
/// general case is rare.
double horizontalLength(double dx, double dz) {
  if (dz == 0.0) {
    return std::abs(dx);
  }
  if (dx == 0.0) {
    return std::abs(dz);
  }
  return std::hypot(dx, dz);
}

} // namespace

MetricsAccumulator::MetricsAccumulator(const GaitModel& model)
    : timeStep_(model.parameters().timeStep), stepLength_(model.parameters().stepLength),
      framesPerCycle_(model.framesPerCycle()) {}

void MetricsAccumulator::add(const FrameData& frame) {
  const bool first = metrics_.frames == 0;
  const bool walking = frame.walking();
  for (int side = 0; side < 2; ++side) {
    const LegFrame& legFrame = frame.legs[side];
    const glm::dvec3& foot = frame.joints[index(kFeet[side])];
    LegMetrics& leg = metrics_.legs[side];
    LegTrack& track = tracks_[side];
    leg.maxPenetration = std::max(leg.maxPenetration, -foot.y);
    metrics_.maxIkResidual = std::max(metrics_.maxIkResidual, legFrame.ikResidual);
    track.bandFrames += walking & legFrame.singular;
    if (!first) {
      if (legFrame.stance == track.stance) {
        // Stance slip: the horizontal path of the foot over consecutive stance frames.
        if (legFrame.stance) {
          track.slip += horizontalLength(foot.x - track.footX, foot.z - track.footZ);
        }
      } else {
        addContactChange(side, frame); // a few frames per step
      }
      // Knee speed inside vs outside the singular band (skip the turn: angles are prescribed).
      // Radians here, degrees in result(): the conversion is monotonic, so it commutes with
      // the maximum bit for bit, and it costs a division.
      const double kneeStep = std::abs(legFrame.kneeFlexion - track.kneeFlexion);
      double& maxKneeStep =
          legFrame.singular || track.singular ? track.maxKneeStepInBand : track.maxKneeStepOutBand;
      maxKneeStep = std::max(maxKneeStep, kneeStep);
      track.bandEntries += walking & legFrame.singular & !track.singular;
    }
    track.footX = foot.x;
    track.footZ = foot.z;
    track.kneeFlexion = legFrame.kneeFlexion;
    track.stance = legFrame.stance;
    track.singular = legFrame.singular;
  }
  // Walking distance and cycles: the pelvis path over walking frames.
  const glm::dvec3& pelvis = frame.joints[index(Joint::Pelvis)];
  if (!first && walking) {
    ++walkingFrames_;
    walkedDistance_ += horizontalLength(pelvis.x - pelvisX_, pelvis.z - pelvisZ_);
    metrics_.cycles += frame.cycleEnd;
  }
  pelvisX_ = pelvis.x;
  pelvisZ_ = pelvis.z;
  ++metrics_.frames;
}

void MetricsAccumulator::addContactChange(int side, const FrameData& frame) {
  const glm::dvec3& foot = frame.joints[index(kFeet[side])];
  LegMetrics& leg = metrics_.legs[side];
  LegTrack& track = tracks_[side];
  if (!frame.legs[side].stance) {
    // The end of a stance.
    leg.maxStanceSlip = std::max(leg.maxStanceSlip, track.slip);
    ++leg.stances;
    track.slip = 0.0;
  } else if (frame.legs[side].footStrike && frame.walking()) {
    // Landing: the foot strike that ends a step of the cycle (not the foot put down to stop).
    ++leg.landings;
    leg.maxLandingFloat = std::max(leg.maxLandingFloat, std::abs(foot.y));
    // The target is s ahead of the stance foot along the heading (feet are apart laterally).
    const double ahead =
        glm::dot(foot - frame.joints[index(kFeet[1 - side])], forwardOf(frame.heading));
    leg.maxLandingError = std::max(leg.maxLandingError, std::abs(ahead - stepLength_));
  }
}

GaitMetrics MetricsAccumulator::result() const {
  GaitMetrics metrics = metrics_;
  metrics.cycleDuration = framesPerCycle_ * timeStep_;
  const double perCycle = metrics.cycles > 0 ? 1.0 / metrics.cycles : 0.0;
  for (int side = 0; side < 2; ++side) {
    LegMetrics& leg = metrics.legs[side];
    const LegTrack& track = tracks_[side];
    if (metrics.frames > 0 && track.stance) {
      leg.maxStanceSlip = std::max(leg.maxStanceSlip, track.slip); // the stance still going
    }
    leg.singularEntriesPerCycle = static_cast<double>(track.bandEntries) * perCycle;
    leg.singularTimePerCycle = static_cast<double>(track.bandFrames) * timeStep_ * perCycle;
    leg.maxKneeStepInBandDeg = degrees(track.maxKneeStepInBand);
    leg.maxKneeStepOutBandDeg = degrees(track.maxKneeStepOutBand);
  }
  const double walkingTime = static_cast<double>(walkingFrames_) * timeStep_;
  metrics.speed = walkingTime > 0.0 ? walkedDistance_ / walkingTime : 0.0;
  metrics.strideLength = metrics.speed * metrics.cycleDuration;
  metrics.cadence = metrics.cycleDuration > 0.0 ? 2.0 * 60.0 / metrics.cycleDuration : 0.0;
  return metrics;
}

GaitMetrics computeMetrics(const GaitModel& model, std::span<const FrameData> frames) {
  MetricsAccumulator accumulator(model);
  for (const FrameData& frame : frames) {
    accumulator.add(frame);
  }
  return accumulator.result();
}

} // namespace gaitscope::analysis
