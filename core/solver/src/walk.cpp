// The 7-state machine: sequencing from state to state, the published frame, and the public
// API. What each state does (both solvers) is in walk_states.cpp.
#include "gaitscope/solver/walk.h"

#include "walk_impl.h"

using namespace gaitscope::params;

namespace gaitscope::solver {

using namespace walk_detail;

ReachLostError::ReachLostError(int frame, Side side, const std::string& what)
    : std::runtime_error(what), frame_(frame), side_(side) {}

WalkCancelled::WalkCancelled() : std::runtime_error("the walk was cancelled") {}

WalkSimulator::Impl::Impl(const GaitModel& m)
    : model(m), p(model.parameters()), leg(plan::legGeometry(p)) {
  placement.setHeading(p.direction == WalkDirection::Left ? std::numbers::pi : 0.0);
  hip = {0.0, leg.upper + leg.lower};
  feet = {glm::dvec2(0.0), glm::dvec2(0.0)};
  angles = {plan::standingPose(), plan::standingPose()};
  legFrames[R] = describeLeg(leg, angles[R], p.singularThreshold);
  legFrames[L] = describeLeg(leg, angles[L], p.singularThreshold);
  legFrames[R].stance = legFrames[L].stance = true;
  // The lean and the stepping path do not depend on where the body is: tabulate them once.
  for (int k = 0; k <= p.stepsPerState; ++k) {
    stepHipOverStance.push_back(plan::leaningHipOverFoot(p, k));
    stepFootOverStance.push_back(plan::steppingFootOverStanceFoot(p, k));
    stepStanceAngles.push_back(plan::leaningStanceAngles(p, k));
    stepStanceTrig.emplace_back(stepStanceAngles.back());
  }
  liftedFoot = footRelativeToHip(leg, plan::liftedPose(p));
  publish();
}

void WalkSimulator::Impl::beginState(int newState) {
  state = newState;
  frameInState = 1;
  stateStart = angles;
}

void WalkSimulator::Impl::nextFrameSlot() {
  switch (phase) {
  case Phase::Rest:
    phase = Phase::Walking;
    cycle = cyclesDone + 1;
    beginState(1);
    return;
  case Phase::Walking:
    if (frameInState < n()) {
      ++frameInState;
      return;
    }
    if ((state == 3 || state == 6) && reverseRequested) {
      phase = Phase::Settling;
      settlingLeg = state == 3 ? L : R;
      beginState(0);
      return;
    }
    if (state == 6) {
      cycle = cyclesDone + 1;
      beginState(1);
      return;
    }
    beginState(state + 1);
    return;
  case Phase::Settling:
    if (frameInState < n()) {
      ++frameInState;
      return;
    }
    phase = Phase::Turning;
    turnStartHeading = placement.heading;
    rebaseOnPelvis();
    beginState(0);
    return;
  case Phase::Turning:
    if (frameInState < p.turnFrames) {
      ++frameInState;
      return;
    }
    // The turn is done: a new walk starts from rest, in the new heading, from here.
    startNewWalkFrame();
    phase = Phase::Walking;
    cycle = cyclesDone + 1;
    beginState(1);
    return;
  }
}

void WalkSimulator::Impl::rebaseOnPelvis() {
  placement.pelvisGround += hip.x * forwardOf(placement.heading);
  for (auto& foot : feet) {
    foot.x -= hip.x;
  }
  hip.x = 0.0;
}

void WalkSimulator::Impl::startNewWalkFrame() {
  placement.setHeading(turnStartHeading + std::numbers::pi);
  feet = {glm::dvec2(0.0), glm::dvec2(0.0)};
}

void WalkSimulator::Impl::computeFrame() {
  legFrames[R].ikResidual = legFrames[L].ikResidual = 0.0;
  switch (phase) {
  case Phase::Rest:
    break;
  case Phase::Walking:
    switch (state) {
    case 1:
      lift(R);
      break;
    case 2:
      step(R);
      break;
    case 3:
      pivot(R);
      break;
    case 4:
      lift(L);
      break;
    case 5:
      step(L);
      break;
    case 6:
      pivot(L);
      break;
    default:
      break;
    }
    break;
  case Phase::Settling:
    settle();
    break;
  case Phase::Turning:
    turn();
    break;
  }
  assignStance();
}

void WalkSimulator::Impl::assignStance() {
  const bool last = frameInState == n();
  bool right = true, left = true;
  switch (phase) {
  case Phase::Rest:
    break;
  case Phase::Turning:
    right = left = false;
    break; // feet pivot about the pelvis axis
  case Phase::Settling:
    (settlingLeg == R ? right : left) = last;
    break;
  case Phase::Walking:
    switch (state) {
    case 1:
      right = false;
      break;
    case 2:
      right = last;
      break;
    case 3:
    case 4:
      left = false;
      break;
    case 5:
      left = last;
      break;
    case 6:
      right = false;
      break;
    default:
      break;
    }
  }
  legFrames[R].stance = right;
  legFrames[L].stance = left;
}

void WalkSimulator::Impl::publish() {
  frame.frame = frameIndex;
  frame.time = frameIndex * p.timeStep;
  frame.state = state;
  frame.cycle = phase == Phase::Walking ? cycle : cyclesDone;
  frame.cyclePercent =
      phase == Phase::Walking ? 100.0 * ((state - 1) * n() + frameInState) / (6.0 * n()) : 0.0;
  frame.heading = placement.heading;
  // Walking toward +x or −x; during a turn, the direction being turned to. Headings are
  // multiples of π outside turns, so the sign of the cosine is well separated from 0.
  const double facing =
      phase == Phase::Turning ? turnStartHeading + std::numbers::pi : placement.heading;
  frame.direction = directionOf(facing);
  frame.legs = legFrames;
  body::jointPositions(p, hip, angles, trig, placement, frame.joints);
}

const FrameData& WalkSimulator::Impl::advance() {
  if (isFinished) {
    throw std::logic_error("WalkSimulator::advance called after the walk finished");
  }
  nextFrameSlot();
  ++frameIndex;
  computeFrame();
  publish();
  if (phase == Phase::Walking && state == 6 && frameInState == n()) {
    ++cyclesDone;
    if (p.reverseAtCycle && !configuredReverseDone && cyclesDone == *p.reverseAtCycle) {
      configuredReverseDone = true;
      reverseRequested = true;
    }
    if (cyclesDone >= p.cycles && !endless) {
      isFinished = true;
    }
  }
  if (phase == Phase::Turning && frameInState == p.turnFrames) {
    reverseRequested = false;
  }
  return frame;
}

WalkSimulator::WalkSimulator(const GaitModel& model) : impl_(std::make_unique<Impl>(model)) {}
WalkSimulator::~WalkSimulator() = default;
WalkSimulator::WalkSimulator(WalkSimulator&&) noexcept = default;
WalkSimulator& WalkSimulator::operator=(WalkSimulator&&) noexcept = default;
WalkSimulator::WalkSimulator(const WalkSimulator& other)
    : impl_(std::make_unique<Impl>(*other.impl_)) {}
WalkSimulator& WalkSimulator::operator=(const WalkSimulator& other) {
  if (this != &other)
    impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}

const GaitModel& WalkSimulator::model() const {
  return impl_->model;
}
const FrameData& WalkSimulator::current() const {
  return impl_->frame;
}
bool WalkSimulator::finished() const {
  return impl_->isFinished;
}
const FrameData& WalkSimulator::advance() {
  return impl_->advance();
}
void WalkSimulator::requestReverse() {
  impl_->reverseRequested = true;
}
void WalkSimulator::setEndless(bool endless) {
  impl_->endless = endless;
  if (endless) {
    impl_->isFinished = false;
  }
}

int expectedFrameCount(const GaitModel& model) {
  const GaitParameters& p = model.parameters();
  int frames = 1 + p.cycles * model.framesPerCycle();
  if (p.reverseAtCycle) {
    frames += p.stepsPerState + p.turnFrames;
  }
  return frames;
}

void simulateWalk(const GaitModel& model, const std::function<void(const FrameData&)>& sink) {
  WalkSimulator simulator(model);
  sink(simulator.current());
  while (!simulator.finished()) {
    sink(simulator.advance());
  }
}

std::vector<FrameData> simulateWalk(const GaitModel& model) {
  std::vector<FrameData> frames;
  frames.reserve(static_cast<std::size_t>(expectedFrameCount(model)));
  simulateWalk(model, [&](const FrameData& frame) { frames.push_back(frame); });
  return frames;
}

} // namespace gaitscope::solver
