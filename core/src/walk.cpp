// The 7-state machine: sequencing, per-state targets, and the two solvers (corrected
// closed-loop tracking and the paper's open-loop update).
#include "gaitscope/walk.h"

#include <cmath>
#include <numbers>
#include <vector>

#include "body.h"
#include "gait_plan.h"
#include "gaitscope/kinematics.h"
#include "leg_trig.h"

namespace gaitscope {

ReachLostError::ReachLostError(int frame, Side side, const std::string& what)
    : std::runtime_error(what), frame_(frame), side_(side) {}

namespace {

constexpr int R = static_cast<int>(Side::Right);
constexpr int L = static_cast<int>(Side::Left);
/// A corrected solve that misses its target by more than this has lost reach.
constexpr double kReachTolerance = 1e-9;
/// The paper's update is open loop; a joint step larger than this per frame is divergence.
constexpr double kPaperMaxJointStep = std::numbers::pi / 6.0;

enum class Phase { Rest, Walking, Settling, Turning };

const char* sideName(int side) {
  return side == R ? "right" : "left";
}

int directionOf(double heading) {
  return std::cos(heading) >= 0.0 ? 1 : -1;
}

} // namespace

struct WalkSimulator::Impl {
  explicit Impl(const GaitModel& m) : model(m), p(model.parameters()), leg(plan::legGeometry(p)) {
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

  GaitModel model;
  const GaitParameters& p;
  LegGeometry leg;
  body::Placement placement;

  // Sagittal state of the current walk (forward, up), metres / radians.
  glm::dvec2 hip{0.0};
  std::array<glm::dvec2, 2> feet{}; ///< last planted position of each foot
  std::array<LegAngles, 2> angles{};
  std::array<detail::LegTrig, 2> trig{};      ///< sines and cosines of `angles`, kept in step
  std::array<LegAngles, 2> stateStart{};      ///< angles when the current state began
  std::array<LegAngles, 2> lastSolvedStart{}; ///< angles before each leg's last solve
  std::array<int, 2> lastSolvedFrame{-2, -2};
  glm::dvec2 stateStartHip{0.0};
  std::array<LegFrame, 2> legFrames{};
  // Per-model tables of States 2/5, indexed by the frame in the state (0…N).
  std::vector<glm::dvec2> stepHipOverStance;
  std::vector<glm::dvec2> stepFootOverStance;
  std::vector<LegAngles> stepStanceAngles;
  std::vector<detail::LegTrig> stepStanceTrig;
  glm::dvec2 liftedFoot{0.0}; ///< foot over hip in the lifted pose

  Phase phase = Phase::Rest;
  int state = 0;
  int frameInState = 0;
  int frameIndex = 0;
  int cycle = 0; ///< cycle of the current walking frames (1-based)
  int cyclesDone = 0;
  int settlingLeg = R;
  double turnStartHeading = 0.0;
  bool reverseRequested = false;
  bool configuredReverseDone = false;
  bool endless = false;
  bool isFinished = false;
  FrameData frame;

  int n() const { return p.stepsPerState; }
  double tau() const { return static_cast<double>(frameInState) / n(); }

  // ---- sequencing ----------------------------------------------------------------------

  void beginState(int newState) {
    state = newState;
    frameInState = 1;
    stateStart = angles;
    stateStartHip = hip;
  }

  void nextFrameSlot() {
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

  /// Moves the walk's origin under the pelvis, so the turn rotates about the pelvis axis.
  void rebaseOnPelvis() {
    placement.pelvisGround += hip.x * body::forwardOf(placement.heading);
    for (auto& foot : feet) {
      foot.x -= hip.x;
    }
    hip.x = 0.0;
  }

  void startNewWalkFrame() {
    placement.setHeading(turnStartHeading + std::numbers::pi);
    feet = {glm::dvec2(0.0), glm::dvec2(0.0)};
  }

  // ---- solving -------------------------------------------------------------------------

  /// Corrected solver: track a foot target (relative to the hip) exactly.
  void trackFoot(int side, glm::dvec2 footOverHip) {
    // Predictor: when the leg was solved on the previous frame of this state, carry its
    // joint velocity forward, so the corrector starts a second-order step closer.
    LegAngles start = angles[side];
    detail::LegTrig startTrig = trig[side];
    if (lastSolvedFrame[side] == frameIndex - 1 && frameInState > 1) {
      const double thighStep = angles[side].hipAngle - lastSolvedStart[side].hipAngle;
      const double kneeStep = angles[side].kneeFlexion - lastSolvedStart[side].kneeFlexion;
      if (start.kneeFlexion + kneeStep >= 0.0) {
        start.hipAngle += thighStep;
        start.kneeFlexion += kneeStep;
        // A predictor needs no exact trigonometry: rotate the known sines and cosines.
        startTrig.thigh = detail::rotated(startTrig.thigh, thighStep);
        startTrig.shank = detail::rotated(startTrig.shank, thighStep - kneeStep);
      }
    }
    lastSolvedStart[side] = angles[side];
    lastSolvedFrame[side] = frameIndex;
    detail::LegTrig solved;
    const IkSolution solution = detail::solveFootTarget(leg, start, startTrig, footOverHip,
                                                        p.singularThreshold, 1e-12, solved);
    if (solution.residual > kReachTolerance) {
      throw ReachLostError(frameIndex, static_cast<Side>(side),
                           std::string("the ") + sideName(side) + " leg lost reach at frame " +
                               std::to_string(frameIndex) + " (state " + std::to_string(state) +
                               "): target missed by " + std::to_string(solution.residual) + " m");
    }
    angles[side] = solution.angles;
    trig[side] = solved;
    legFrames[side] = detail::describeLeg(leg, angles[side], solved, p.singularThreshold);
    legFrames[side].branch = solution.branch;
    legFrames[side].ikResidual = solution.residual;
  }

  /// trackFoot toward the straight standing pose, whose angles are known exactly. At full
  /// reach the foot position is second order in ζ, so Newton leaves ζ ≈ √residual (~3e-6 rad)
  /// whichever way it came; once the target is met, take the exact straight leg instead, so
  /// every straightening ends in the same configuration.
  void trackFootToStanding(int side, glm::dvec2 footOverHip) {
    trackFoot(side, footOverHip);
    const IkBranch branch = legFrames[side].branch;
    setAngles(side, plan::standingPose());
    legFrames[side].branch = branch;
    legFrames[side].ikResidual =
        glm::length(footRelativeToHip(leg, plan::standingPose()) - footOverHip);
  }

  /// Paper solver: one open-loop inverse-Jacobian update, no correction.
  void paperStep(int side, glm::dvec2 tipDelta, glm::dvec2 commandedFootOverHip) {
    const IkStep step = inverseJacobianStep(leg, angles[side], tipDelta, p.singularThreshold);
    if (!std::isfinite(step.delta.hipAngle) || !std::isfinite(step.delta.kneeFlexion) ||
        std::abs(step.delta.hipAngle) > kPaperMaxJointStep ||
        std::abs(step.delta.kneeFlexion) > kPaperMaxJointStep) {
      throw ReachLostError(
          frameIndex, static_cast<Side>(side),
          std::string("the paper solver diverged on the ") + sideName(side) + " leg at frame " +
              std::to_string(frameIndex) + " (state " + std::to_string(state) +
              "): a joint step of " +
              std::to_string(plan::degrees(
                  std::max(std::abs(step.delta.hipAngle), std::abs(step.delta.kneeFlexion)))) +
              "° in one frame");
    }
    angles[side].hipAngle += step.delta.hipAngle;
    // The knee bends backward only.
    angles[side].kneeFlexion = std::max(0.0, angles[side].kneeFlexion + step.delta.kneeFlexion);
    trig[side] = detail::LegTrig(angles[side]);
    legFrames[side] = detail::describeLeg(leg, angles[side], trig[side], p.singularThreshold);
    legFrames[side].branch = step.branch;
    legFrames[side].ikResidual =
        glm::length(footRelativeToHip(leg, angles[side]) - commandedFootOverHip);
  }

  /// A leg whose angles are prescribed (straight stance, pulled swing, standing).
  void setAngles(int side, LegAngles q) { setAngles(side, q, detail::LegTrig(q)); }
  void setAngles(int side, LegAngles q, const detail::LegTrig& qTrig) {
    angles[side] = q;
    trig[side] = qTrig;
    legFrames[side] = detail::describeLeg(leg, q, qTrig, p.singularThreshold);
  }

  bool paper() const { return p.solver == SolverMode::Paper; }

  // ---- states --------------------------------------------------------------------------

  /// States 1/4: lift `swing` to θmax with the shank vertical; the hip stays.
  void lift(int swing) {
    const LegAngles lifted = plan::liftedPose(p);
    if (paper()) {
      // Δx = (x_f − x_0)/N, constant: the paper's straight-line update.
      const glm::dvec2 start = footRelativeToHip(leg, stateStart[swing]);
      const glm::dvec2 delta = (liftedFoot - start) / double(n());
      paperStep(swing, delta, start + double(frameInState) * delta);
    } else {
      trackFoot(swing, footRelativeToHip(leg, plan::blend(stateStart[swing], lifted, tau())));
    }
  }

  /// States 2/5: the stance leg leans by α(t), the swing foot steps to s ahead.
  void step(int swing) {
    const int stance = 1 - swing;
    const glm::dvec2 previousHip = hip;
    hip = feet[stance] + stepHipOverStance[frameInState];
    setAngles(stance, stepStanceAngles[frameInState], stepStanceTrig[frameInState]);
    const glm::dvec2 target = feet[stance] + stepFootOverStance[frameInState];
    if (paper()) {
      // Δx = (final − current)/n with the remaining frames as n; the hip's own motion
      // from α is not compensated (it is not in J).
      const glm::dvec2 finalTarget = feet[stance] + glm::dvec2(p.stepLength, 0.0);
      const glm::dvec2 current = previousHip + footRelativeToHip(leg, angles[swing]);
      const double remaining = n() - frameInState + 1;
      const glm::dvec2 delta = (finalTarget - current) / remaining;
      paperStep(swing, delta, current + delta - hip);
      if (frameInState == n()) {
        feet[swing] = hip + footRelativeToHip(leg, angles[swing]); // where it actually is
      }
    } else {
      trackFoot(swing, target - hip);
      if (frameInState == n()) {
        feet[swing] = target;
      }
    }
  }

  /// States 3/6: pivot over the landed foot while it straightens; pull the other leg.
  void pivot(int stance) {
    const int swing = 1 - stance;
    if (paper()) {
      // The hip is the controlled point: (final − current)/n, integrated open loop,
      // final = straight above the pivot (erratum 5); the legs hang from the integrated hip.
      const glm::dvec2 finalHip = feet[stance] + glm::dvec2(0.0, leg.upper + leg.lower);
      const double remaining = n() - frameInState + 1;
      const glm::dvec2 hipDelta = (finalHip - hip) / remaining;
      const glm::dvec2 commanded = feet[stance] - (hip + hipDelta);
      paperStep(stance, -hipDelta, commanded);
      hip += hipDelta;
    } else {
      const LegAngles planned = plan::blend(stateStart[stance], plan::standingPose(), tau());
      hip = feet[stance] - footRelativeToHip(leg, planned);
      if (frameInState == n()) {
        trackFootToStanding(stance, feet[stance] - hip);
      } else {
        trackFoot(stance, feet[stance] - hip);
      }
    }
    setAngles(swing,
              {stateStart[swing].hipAngle + frameInState * plan::radians(p.swingDthetaDeg),
               stateStart[swing].kneeFlexion + frameInState * plan::radians(p.swingDzetaDeg)});
    if (frameInState == n()) {
      feet[stance] = hip + footRelativeToHip(leg, angles[stance]);
    }
  }

  /// State 0 after a reverse request: put the swing foot down beside the stance foot.
  void settle() {
    const int swing = settlingLeg;
    const glm::dvec2 target =
        footRelativeToHip(leg, plan::blend(stateStart[swing], plan::standingPose(), tau()));
    if (frameInState == n()) {
      trackFootToStanding(swing, target);
    } else {
      trackFoot(swing, target);
    }
    if (frameInState == n()) {
      feet[swing] = hip + footRelativeToHip(leg, angles[swing]);
    }
  }

  void turn() {
    placement.setHeading(turnStartHeading + std::numbers::pi * frameInState / p.turnFrames);
    setAngles(R, plan::standingPose());
    setAngles(L, plan::standingPose());
  }

  void computeFrame() {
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

  void assignStance() {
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

  void publish() {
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

  const FrameData& advance() {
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
};

WalkSimulator::WalkSimulator(const GaitModel& model) : impl_(std::make_unique<Impl>(model)) {}
WalkSimulator::~WalkSimulator() = default;
WalkSimulator::WalkSimulator(WalkSimulator&&) noexcept = default;
WalkSimulator& WalkSimulator::operator=(WalkSimulator&&) noexcept = default;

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

} // namespace gaitscope
