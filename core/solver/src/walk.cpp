// The walk every model variant shares: sequencing from phase to phase through the variant's
// cycle, the stop and the turn, the facts published per frame, and the public API. What the
// legs do in each phase is the variant's stepper (variants/<name>/).
#include "gaitscope/solver/walk.h"

#include "walk_impl.h"

using namespace gaitscope::params;

namespace gaitscope::solver {

ReachLostError::ReachLostError(int frame, Side side, const std::string& what)
    : std::runtime_error(what), frame_(frame), side_(side) {}

WalkCancelled::WalkCancelled() : std::runtime_error("the walk was cancelled") {}

WalkSimulator::Impl::Impl(const GaitModel& m)
    : model(m), phases(&model.cycle()), body(model.parameters()),
      stepper(model.variant().stepper(model)) {
  placement.setHeading(body.p.direction == WalkDirection::Left ? std::numbers::pi : 0.0);
  assignContact();
  publish();
}

int WalkSimulator::Impl::slotFrames() const {
  switch (stage) {
  case Stage::Starting:
    return phases->startFrames();
  case Stage::Walking:
    return phase->frames;
  case Stage::Settling:
    return phases->stopFrames(n());
  case Stage::Turning:
    return body.p.turnFrames;
  case Stage::Rest:
    break;
  }
  return 0;
}

void WalkSimulator::Impl::beginPhase(int number) {
  phase = &phases->phases()[static_cast<std::size_t>(number - 1)];
  body.state = number;
  body.frameInPhase = 1;
  body.phaseStart = body.angles;
}

void WalkSimulator::Impl::beginStopOrTurn() {
  phase = nullptr;
  body.state = FrameData::kNotWalking;
  body.frameInPhase = 1;
  body.phaseStart = body.angles;
}

void WalkSimulator::Impl::beginWalking() {
  if (phases->start()) {
    stage = Stage::Starting;
    beginStopOrTurn();
    return;
  }
  stage = Stage::Walking;
  cycle = cyclesDone + 1;
  beginPhase(1);
}

bool WalkSimulator::Impl::stopFollows() const {
  if (stage != Stage::Walking || body.frameInPhase != phase->frames || !phase->stopSettles)
    return false;
  if (reverseRequested)
    return true;
  // The configured reverse is requested when this frame ends the cycle (advance()).
  const params::GaitParameters& p = body.p;
  return phase->number == phases->count() && p.reverseAtCycle && !configuredReverseDone &&
         cyclesDone + 1 == *p.reverseAtCycle;
}

void WalkSimulator::Impl::nextFrameSlot() {
  switch (stage) {
  case Stage::Rest:
    beginWalking();
    return;
  case Stage::Starting:
    if (body.frameInPhase < phases->startFrames()) {
      ++body.frameInPhase;
      return;
    }
    stage = Stage::Walking;
    cycle = cyclesDone + 1;
    beginPhase(1);
    return;
  case Stage::Walking:
    if (body.frameInPhase < phase->frames) {
      ++body.frameInPhase;
      return;
    }
    if (phases->ownStop() ? stopAfterPhase : phase->stopSettles && reverseRequested) {
      stage = Stage::Settling;
      settlingLeg = static_cast<int>(*phase->stopSettles);
      beginStopOrTurn();
      return;
    }
    if (phase->number == phases->count()) {
      cycle = cyclesDone + 1;
      beginPhase(1);
      return;
    }
    beginPhase(phase->number + 1);
    return;
  case Stage::Settling:
    if (body.frameInPhase < phases->stopFrames(n())) {
      ++body.frameInPhase;
      return;
    }
    stage = Stage::Turning;
    turnStartHeading = placement.heading;
    rebaseOnPelvis();
    beginStopOrTurn();
    return;
  case Stage::Turning:
    if (body.frameInPhase < body.p.turnFrames) {
      ++body.frameInPhase;
      return;
    }
    // The turn is done: a new walk starts from rest, in the new heading, from here.
    startNewWalkFrame();
    beginWalking();
    return;
  }
}

void WalkSimulator::Impl::rebaseOnPelvis() {
  placement.pelvisGround += body.hip.x * forwardOf(placement.heading);
  for (auto& foot : body.feet) {
    foot.x -= body.hip.x;
  }
  body.hip.x = 0.0;
}

void WalkSimulator::Impl::startNewWalkFrame() {
  placement.setHeading(turnStartHeading + std::numbers::pi);
  body.feet = {glm::dvec2(0.0), glm::dvec2(0.0)};
}

void WalkSimulator::Impl::settle() {
  const int swing = settlingLeg;
  if (phases->ownStop()) {
    stepper->stop(body, swing, body.frameInPhase);
    return;
  }
  const double tau = static_cast<double>(body.frameInPhase) / n();
  const glm::dvec2 target =
      footRelativeToHip(body.leg, blend(body.phaseStart[swing], standingPose(), tau));
  if (body.frameInPhase == n()) {
    body.trackFootToStanding(swing, target);
  } else {
    body.trackFoot(swing, target);
  }
  if (body.frameInPhase == n()) {
    body.feet[swing] = body.hip + footRelativeToHip(body.leg, body.angles[swing]);
  }
}

void WalkSimulator::Impl::turn() {
  placement.setHeading(turnStartHeading + std::numbers::pi * body.frameInPhase / body.p.turnFrames);
  body.setAngles(R, standingPose());
  body.setAngles(L, standingPose());
}

void WalkSimulator::Impl::computeFrame() {
  body.legFrames[R].ikResidual = body.legFrames[L].ikResidual = 0.0;
  switch (stage) {
  case Stage::Rest:
    break;
  case Stage::Starting:
    stepper->start(body, body.frameInPhase);
    break;
  case Stage::Walking:
    stepper->step(body, body.state, body.frameInPhase);
    break;
  case Stage::Settling:
    settle();
    break;
  case Stage::Turning:
    turn();
    break;
  }
  assignContact();
}

void WalkSimulator::Impl::assignContact() {
  const bool last = body.frameInPhase == slotFrames();
  std::array<bool, 2> planted = {true, true}, strikes = {false, false}, lifts = {false, false};
  switch (stage) {
  case Stage::Rest: {
    // Frame 0; the start or the first phase follows.
    const PhaseSpec& first = phases->start() ? *phases->start() : phases->phases().front();
    for (int side : {R, L}) {
      const Contact c = first.contact[side];
      lifts[side] = c != Contact::Planted && !(c == Contact::Landing && first.frames == 1);
    }
    break;
  }
  case Stage::Starting: {
    const PhaseSpec& start = *phases->start();
    const GaitPhase& next = phases->phases().front();
    for (int side : {R, L}) {
      const Contact c = start.contact[side];
      planted[side] = c == Contact::Planted || (c == Contact::Landing && last);
      strikes[side] = last && c == Contact::Landing;
      lifts[side] = last && planted[side] && !next.planted(static_cast<Side>(side), 1);
    }
    break;
  }
  case Stage::Turning:
    planted = {false, false}; // the feet pivot about the pelvis axis
    break;
  case Stage::Settling:
    planted[settlingLeg] = strikes[settlingLeg] = last;
    break;
  case Stage::Walking: {
    // The next phase as the walk goes on (a stop after this one lifts no foot either).
    const GaitPhase& next = !last                              ? *phase
                            : phase->number == phases->count() ? phases->phases().front()
                                                               : phase[1];
    for (int side : {R, L}) {
      const Side s = static_cast<Side>(side);
      planted[side] = phase->planted(s, body.frameInPhase);
      strikes[side] = last && phase->contact[side] == Contact::Landing;
      lifts[side] = last && planted[side] && !next.planted(s, 1);
    }
    if (phases->ownStop()) {
      // A variant's own stop lifts the settling foot when it is still planted.
      stopAfterPhase = stopFollows();
      if (stopAfterPhase) {
        const int settling = static_cast<int>(*phase->stopSettles);
        lifts = {false, false};
        lifts[settling] = planted[settling];
      }
    }
    break;
  }
  }
  for (int side : {R, L}) {
    LegFrame& leg = body.legFrames[side];
    leg.stance = planted[side];
    leg.footStrike = strikes[side];
    leg.footOff = lifts[side];
  }
}

void WalkSimulator::Impl::publish() {
  const bool walking = stage == Stage::Walking;
  frame.frame = body.frameIndex;
  frame.time = body.frameIndex * body.p.timeStep;
  frame.state = body.state;
  frame.cycle = walking ? cycle : cyclesDone;
  frame.cyclePercent = 0.0;
  frame.cycleEnd = false;
  if (walking) {
    frame.cyclePercent = 100.0 * (phase->firstFrame + body.frameInPhase) /
                         static_cast<double>(phases->framesPerCycle());
    frame.cycleEnd = phase->number == phases->count() && body.frameInPhase == phase->frames;
  }
  frame.heading = placement.heading;
  // Walking toward +x or −x; during a turn, the direction being turned to. Headings are
  // multiples of π outside turns, so the sign of the cosine is well separated from 0.
  const double facing =
      stage == Stage::Turning ? turnStartHeading + std::numbers::pi : placement.heading;
  frame.direction = walk_detail::directionOf(facing);
  frame.legs = body.legFrames;
  body::jointPositions(body.p, body.hip, body.angles, body.trig, placement, frame.joints);
}

const FrameData& WalkSimulator::Impl::advance() {
  if (isFinished) {
    throw std::logic_error("WalkSimulator::advance called after the walk finished");
  }
  nextFrameSlot();
  ++body.frameIndex;
  computeFrame();
  publish();
  if (frame.cycleEnd) {
    ++cyclesDone;
    const params::GaitParameters& p = body.p;
    if (p.reverseAtCycle && !configuredReverseDone && cyclesDone == *p.reverseAtCycle) {
      configuredReverseDone = true;
      reverseRequested = true;
    }
    if (cyclesDone >= p.cycles && !endless) {
      isFinished = true;
    }
  }
  if (stage == Stage::Turning && body.frameInPhase == body.p.turnFrames) {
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
  return model.expectedFrameCount();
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
