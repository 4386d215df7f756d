// What each phase of the extended model does, and its start from rest and stop: the hip on
// the plan's path, the legs solved closed loop to their feet (both of them in double
// support) or set on their planned curves (the stance leg in single support).
#include <stdexcept>

#include "extended_variant.h"
#include "seed_plan.h"

namespace gaitscope::solver::extended {
namespace {

constexpr int R = WalkBody::R;
constexpr int L = WalkBody::L;

/// Frame `j` of `phase` with `stance` on the ground: the stance leg set to its planned pose,
/// the hip over its foot.
void stand(WalkBody& body, const SupportPlan& phase, int stance, int j) {
  const PlannedPose& pose = phase.stance[static_cast<std::size_t>(j)];
  body.setAngles(stance, pose.angles, pose.trig);
  body.hip = body.feet[stance] + phase.hip[static_cast<std::size_t>(j)];
}

/// The foot that has just struck lands at its planned place, s ahead of the other one.
void land(WalkBody& body, int landing) {
  body.feet[landing] = body.feet[1 - landing] + glm::dvec2(body.p.stepLength, 0.0);
}

} // namespace

ExtendedStepper::ExtendedStepper(const params::GaitParameters& p)
    : plan_(std::make_shared<const ExtendedPlan>(makePlan(p))) {
  if (!plan_->complete)
    throw std::logic_error("ExtendedStepper: the parameters were not validated");
}

void ExtendedStepper::step(WalkBody& body, int phase, int frameInPhase) {
  switch (phase) {
  case kRightLeads:
    doubleSupport(body, R, frameInPhase);
    break;
  case kRightStance:
    singleSupport(body, R, frameInPhase);
    break;
  case kLeftLeads:
    doubleSupport(body, L, frameInPhase);
    break;
  case kLeftStance:
    singleSupport(body, L, frameInPhase);
    break;
  default:
    break;
  }
}

void ExtendedStepper::doubleSupport(WalkBody& body, int lead, int k) const {
  const int trail = 1 - lead;
  const glm::dvec2 hipOverLead = plan_->doubleSupportHip[static_cast<std::size_t>(k)];
  body.hip = body.feet[lead] + hipOverLead;
  body.trackFoot(lead, -hipOverLead);
  body.trackFoot(trail, body.feet[trail] - body.hip);
}

void ExtendedStepper::singleSupport(WalkBody& body, int stance, int j) const {
  const int swing = 1 - stance;
  stand(body, plan_->single, stance, j);
  body.trackFoot(swing, plan_->single.swingFoot[static_cast<std::size_t>(j)]);
  if (j == plan_->timing.singleSupport)
    land(body, swing);
}

void ExtendedStepper::start(WalkBody& body, int j) {
  stand(body, plan_->start, L, j);
  body.trackFoot(R, plan_->start.swingFoot[static_cast<std::size_t>(j)]);
  if (j == plan_->timing.singleSupport)
    land(body, R);
}

void ExtendedStepper::stop(WalkBody& body, int settling, int j) {
  const int lead = 1 - settling;
  stand(body, plan_->stop, lead, j);
  const glm::dvec2 foot = plan_->stop.swingFoot[static_cast<std::size_t>(j)];
  if (j == plan_->timing.singleSupport) {
    // Standing beside the leading foot: the exact straight leg (as the seed's settle).
    body.trackFootToStanding(settling, foot);
    body.feet[settling] = body.feet[lead];
  } else {
    body.trackFoot(settling, foot);
  }
}

} // namespace gaitscope::solver::extended
