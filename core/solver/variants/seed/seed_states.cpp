// What each phase of the seed does, for the corrected closed-loop solver and the paper's
// open-loop update: lift (States 1/4), step (2/5), pivot (3/6). The rest, the stop and the
// turn (State 0) are the walk's own (core/solver/src/walk.cpp).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "gaitscope/solver/walk.h"
#include "seed_plan.h"
#include "seed_variant.h"

using namespace gaitscope::params;

namespace gaitscope::solver::seed {
namespace {

/// The paper's update is open loop; a joint step larger than this per frame is divergence.
constexpr double kPaperMaxJointStep = std::numbers::pi / 6.0;

} // namespace

SeedStepper::SeedStepper(const GaitParameters& p)
    : n_(p.stepsPerState), paper_(p.solver == SolverMode::Paper) {
  for (int k = 0; k <= p.stepsPerState; ++k) {
    stepHipOverStance_.push_back(plan::leaningHipOverFoot(p, k));
    stepFootOverStance_.push_back(plan::steppingFootOverStanceFoot(p, k));
    stepStanceAngles_.push_back(plan::leaningStanceAngles(p, k));
    stepStanceTrig_.emplace_back(stepStanceAngles_.back());
  }
  liftedFoot_ = footRelativeToHip(plan::legGeometry(p), plan::liftedPose(p));
}

void SeedStepper::step(WalkBody& body, int phase, int frameInPhase) {
  switch (phase) {
  case 1:
    lift(body, R, frameInPhase);
    break;
  case 2:
    takeStep(body, R, frameInPhase);
    break;
  case 3:
    pivot(body, R, frameInPhase);
    break;
  case 4:
    lift(body, L, frameInPhase);
    break;
  case 5:
    takeStep(body, L, frameInPhase);
    break;
  case 6:
    pivot(body, L, frameInPhase);
    break;
  default:
    break;
  }
}

void SeedStepper::paperStep(WalkBody& body, int side, glm::dvec2 tipDelta,
                            glm::dvec2 commandedFootOverHip) const {
  const double threshold = body.p.singularThreshold;
  const IkStep step = inverseJacobianStep(body.leg, body.angles[side], tipDelta, threshold);
  if (!std::isfinite(step.delta.hipAngle) || !std::isfinite(step.delta.kneeFlexion) ||
      std::abs(step.delta.hipAngle) > kPaperMaxJointStep ||
      std::abs(step.delta.kneeFlexion) > kPaperMaxJointStep) {
    throw ReachLostError(
        body.frameIndex, static_cast<Side>(side),
        std::string("the paper solver diverged on the ") + sideName(side) + " leg at frame " +
            std::to_string(body.frameIndex) + " (state " + std::to_string(body.state) +
            "): a joint step of " +
            std::to_string(plan::degrees(
                std::max(std::abs(step.delta.hipAngle), std::abs(step.delta.kneeFlexion)))) +
            "° in one frame");
  }
  LegAngles q = body.angles[side];
  q.hipAngle += step.delta.hipAngle;
  // The knee bends backward only.
  q.kneeFlexion = std::max(0.0, q.kneeFlexion + step.delta.kneeFlexion);
  body.setAngles(side, q);
  body.legFrames[side].branch = step.branch;
  body.legFrames[side].ikResidual =
      glm::length(footRelativeToHip(body.leg, body.angles[side]) - commandedFootOverHip);
}

void SeedStepper::lift(WalkBody& body, int swing, int k) const {
  const LegAngles lifted = plan::liftedPose(body.p);
  if (paper_) {
    // Δx = (x_f − x_0)/N, constant: the paper's straight-line update.
    const glm::dvec2 start = footRelativeToHip(body.leg, body.phaseStart[swing]);
    const glm::dvec2 delta = (liftedFoot_ - start) / double(n_);
    paperStep(body, swing, delta, start + double(k) * delta);
  } else {
    const double tau = static_cast<double>(k) / n_;
    body.trackFoot(swing,
                   footRelativeToHip(body.leg, plan::blend(body.phaseStart[swing], lifted, tau)));
  }
}

void SeedStepper::takeStep(WalkBody& body, int swing, int k) const {
  const int stance = 1 - swing;
  const glm::dvec2 previousHip = body.hip;
  body.hip = body.feet[stance] + stepHipOverStance_[k];
  body.setAngles(stance, stepStanceAngles_[k], stepStanceTrig_[k]);
  const glm::dvec2 target = body.feet[stance] + stepFootOverStance_[k];
  if (paper_) {
    // Δx = (final − current)/n with the remaining frames as n; the hip's own motion
    // from α is not compensated (it is not in J).
    const glm::dvec2 finalTarget = body.feet[stance] + glm::dvec2(body.p.stepLength, 0.0);
    const glm::dvec2 current = previousHip + footRelativeToHip(body.leg, body.angles[swing]);
    const double remaining = n_ - k + 1;
    const glm::dvec2 delta = (finalTarget - current) / remaining;
    paperStep(body, swing, delta, current + delta - body.hip);
    if (k == n_) {
      // where it actually is
      body.feet[swing] = body.hip + footRelativeToHip(body.leg, body.angles[swing]);
    }
  } else {
    body.trackFoot(swing, target - body.hip);
    if (k == n_) {
      body.feet[swing] = target;
    }
  }
}

void SeedStepper::pivot(WalkBody& body, int stance, int k) const {
  const int swing = 1 - stance;
  if (paper_) {
    // The hip is the controlled point: (final − current)/n, integrated open loop,
    // final = straight above the pivot (erratum 5); the legs hang from the integrated hip.
    const glm::dvec2 finalHip =
        body.feet[stance] + glm::dvec2(0.0, body.leg.upper + body.leg.lower);
    const double remaining = n_ - k + 1;
    const glm::dvec2 hipDelta = (finalHip - body.hip) / remaining;
    const glm::dvec2 commanded = body.feet[stance] - (body.hip + hipDelta);
    paperStep(body, stance, -hipDelta, commanded);
    body.hip += hipDelta;
  } else {
    const double tau = static_cast<double>(k) / n_;
    const LegAngles planned = plan::blend(body.phaseStart[stance], standingPose(), tau);
    body.hip = body.feet[stance] - footRelativeToHip(body.leg, planned);
    if (k == n_) {
      body.trackFootToStanding(stance, body.feet[stance] - body.hip);
    } else {
      body.trackFoot(stance, body.feet[stance] - body.hip);
    }
  }
  const LegAngles& start = body.phaseStart[swing];
  body.setAngles(swing, {start.hipAngle + k * plan::radians(body.p.swingDthetaDeg),
                         start.kneeFlexion + k * plan::radians(body.p.swingDzetaDeg)});
  if (k == n_) {
    body.feet[stance] = body.hip + footRelativeToHip(body.leg, body.angles[stance]);
  }
}

} // namespace gaitscope::solver::seed
