#include "analysis_metrics_reference.h"

#include <algorithm>
#include <cmath>

#include "walk_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::test_support {

namespace {

constexpr std::array<Joint, 2> kFeet = {Joint::FootR, Joint::FootL};

double horizontalDistance(const glm::dvec3& a, const glm::dvec3& b) {
  return std::hypot(a.x - b.x, a.z - b.z);
}

bool walking(const FrameData& frame) {
  return frame.state != 0;
}

glm::dvec3 forwardOf(double heading) {
  return {std::cos(heading), 0.0, -std::sin(heading)};
}

} // namespace

GaitMetrics referenceMetrics(const GaitModel& model, std::span<const FrameData> frames) {
  GaitMetrics metrics;
  const GaitParameters& p = model.parameters();
  metrics.frames = static_cast<int>(frames.size());
  metrics.cycleDuration = model.framesPerCycle() * p.timeStep;

  int walkingFrames = 0;
  double walkedDistance = 0.0;
  for (int side = 0; side < 2; ++side) {
    LegMetrics& leg = metrics.legs[side];
    const Joint foot = kFeet[side];
    double slip = 0.0;
    bool inStance = false;
    int entries = 0;
    int bandFrames = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const FrameData& frame = frames[i];
      const LegFrame& legFrame = frame.legs[side];
      const glm::dvec3& position = frame.joint(foot);
      leg.maxPenetration = std::max(leg.maxPenetration, -position.y);
      metrics.maxIkResidual = std::max(metrics.maxIkResidual, legFrame.ikResidual);
      if (walking(frame) && legFrame.singular) {
        ++bandFrames;
      }
      if (i == 0) {
        inStance = legFrame.stance;
        continue;
      }
      const FrameData& previous = frames[i - 1];
      const LegFrame& previousLeg = previous.legs[side];
      // Stance slip: the horizontal path of the foot over consecutive stance frames.
      if (legFrame.stance && previousLeg.stance) {
        slip += horizontalDistance(position, previous.joint(foot));
      }
      if (!legFrame.stance && inStance) {
        leg.maxStanceSlip = std::max(leg.maxStanceSlip, slip);
        ++leg.stances;
        slip = 0.0;
      }
      // Landing: the last frame of a step (States 2/5), when the foot becomes a stance foot.
      if (legFrame.stance && !previousLeg.stance && (frame.state == 2 || frame.state == 5)) {
        ++leg.landings;
        leg.maxLandingFloat = std::max(leg.maxLandingFloat, std::abs(position.y));
        // The target is s ahead of the stance foot along the heading (feet are apart laterally).
        const double ahead =
            glm::dot(position - frame.joint(kFeet[1 - side]), forwardOf(frame.heading));
        leg.maxLandingError = std::max(leg.maxLandingError, std::abs(ahead - p.stepLength));
      }
      inStance = legFrame.stance;
      // Knee speed inside vs outside the singular band (skip the turn: angles are prescribed).
      const double kneeStep = degrees(std::abs(legFrame.kneeFlexion - previousLeg.kneeFlexion));
      if (legFrame.singular || previousLeg.singular) {
        leg.maxKneeStepInBandDeg = std::max(leg.maxKneeStepInBandDeg, kneeStep);
      } else {
        leg.maxKneeStepOutBandDeg = std::max(leg.maxKneeStepOutBandDeg, kneeStep);
      }
      if (walking(frame) && legFrame.singular && !previousLeg.singular) {
        ++entries;
      }
    }
    if (inStance) {
      leg.maxStanceSlip = std::max(leg.maxStanceSlip, slip); // the stance still going at the end
    }
    leg.singularEntriesPerCycle = entries;
    leg.singularTimePerCycle = bandFrames * p.timeStep;
  }
  // Walking distance and cycles: pelvis path over walking frames.
  int cyclesSeen = 0;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    if (walking(frames[i])) {
      ++walkingFrames;
      walkedDistance +=
          horizontalDistance(frames[i].joint(Joint::Pelvis), frames[i - 1].joint(Joint::Pelvis));
      if (frames[i].state == 6 && frames[i].cyclePercent >= 100.0 - 1e-9) {
        ++cyclesSeen;
      }
    }
  }
  metrics.cycles = cyclesSeen;
  const double perCycle = cyclesSeen > 0 ? 1.0 / cyclesSeen : 0.0;
  for (auto& leg : metrics.legs) {
    leg.singularEntriesPerCycle *= perCycle;
    leg.singularTimePerCycle *= perCycle;
  }
  const double walkingTime = walkingFrames * p.timeStep;
  metrics.speed = walkingTime > 0.0 ? walkedDistance / walkingTime : 0.0;
  metrics.strideLength = metrics.speed * metrics.cycleDuration;
  metrics.cadence = metrics.cycleDuration > 0.0 ? 2.0 * 60.0 / metrics.cycleDuration : 0.0;
  return metrics;
}

} // namespace gaitscope::test_support
