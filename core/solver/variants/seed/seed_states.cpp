// What each state does, for the corrected closed-loop solver and the paper's open-loop
// update: lift (1/4), step (2/5), pivot (3/6), settle and turn (0).
#include "walk_impl.h"

using namespace gaitscope::params;

namespace gaitscope::solver {

using namespace walk_detail;

void WalkSimulator::Impl::trackFoot(int side, glm::dvec2 footOverHip) {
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

void WalkSimulator::Impl::trackFootToStanding(int side, glm::dvec2 footOverHip) {
  trackFoot(side, footOverHip);
  const IkBranch branch = legFrames[side].branch;
  setAngles(side, plan::standingPose());
  legFrames[side].branch = branch;
  legFrames[side].ikResidual =
      glm::length(footRelativeToHip(leg, plan::standingPose()) - footOverHip);
}

void WalkSimulator::Impl::paperStep(int side, glm::dvec2 tipDelta,
                                    glm::dvec2 commandedFootOverHip) {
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

void WalkSimulator::Impl::setAngles(int side, LegAngles q, const detail::LegTrig& qTrig) {
  angles[side] = q;
  trig[side] = qTrig;
  legFrames[side] = detail::describeLeg(leg, q, qTrig, p.singularThreshold);
}

void WalkSimulator::Impl::lift(int swing) {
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

void WalkSimulator::Impl::step(int swing) {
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

void WalkSimulator::Impl::pivot(int stance) {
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
  setAngles(swing, {stateStart[swing].hipAngle + frameInState * plan::radians(p.swingDthetaDeg),
                    stateStart[swing].kneeFlexion + frameInState * plan::radians(p.swingDzetaDeg)});
  if (frameInState == n()) {
    feet[stance] = hip + footRelativeToHip(leg, angles[stance]);
  }
}

void WalkSimulator::Impl::settle() {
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

void WalkSimulator::Impl::turn() {
  placement.setHeading(turnStartHeading + std::numbers::pi * frameInState / p.turnFrames);
  setAngles(R, plan::standingPose());
  setAngles(L, plan::standingPose());
}

} // namespace gaitscope::solver
