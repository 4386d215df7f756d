// The leg solving every model variant shares: closed-loop tracking of a foot target, the
// exact straight leg at the end of a straightening, prescribed angles.
#include "walk_body.h"

#include "gaitscope/solver/walk.h"

namespace gaitscope::solver {

WalkBody::WalkBody(const params::GaitParameters& parameters)
    : p(parameters), leg{p.upperLegLength, p.lowerLegLength} {
  hip = {0.0, leg.upper + leg.lower};
  feet = {glm::dvec2(0.0), glm::dvec2(0.0)};
  angles = {standingPose(), standingPose()};
  legFrames[R] = describeLeg(leg, angles[R], p.singularThreshold);
  legFrames[L] = describeLeg(leg, angles[L], p.singularThreshold);
  legFrames[R].stance = legFrames[L].stance = true;
}

void WalkBody::trackFoot(int side, glm::dvec2 footOverHip) {
  // Predictor: when the leg was solved on the previous frame of this phase, carry its
  // joint velocity forward, so the corrector starts a second-order step closer.
  LegAngles start = angles[side];
  detail::LegTrig startTrig = trig[side];
  if (lastSolvedFrame_[side] == frameIndex - 1 && frameInPhase > 1) {
    const double thighStep = angles[side].hipAngle - lastSolvedStart_[side].hipAngle;
    const double kneeStep = angles[side].kneeFlexion - lastSolvedStart_[side].kneeFlexion;
    if (start.kneeFlexion + kneeStep >= 0.0) {
      start.hipAngle += thighStep;
      start.kneeFlexion += kneeStep;
      // A predictor needs no exact trigonometry: rotate the known sines and cosines.
      startTrig.thigh = detail::rotated(startTrig.thigh, thighStep);
      startTrig.shank = detail::rotated(startTrig.shank, thighStep - kneeStep);
    }
  }
  lastSolvedStart_[side] = angles[side];
  lastSolvedFrame_[side] = frameIndex;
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

void WalkBody::trackFootToStanding(int side, glm::dvec2 footOverHip) {
  trackFoot(side, footOverHip);
  const IkBranch branch = legFrames[side].branch;
  setAngles(side, standingPose());
  legFrames[side].branch = branch;
  legFrames[side].ikResidual = glm::length(footRelativeToHip(leg, standingPose()) - footOverHip);
}

void WalkBody::setAngles(int side, LegAngles q, const detail::LegTrig& qTrig) {
  angles[side] = q;
  trig[side] = qTrig;
  legFrames[side] = detail::describeLeg(leg, q, qTrig, p.singularThreshold);
}

} // namespace gaitscope::solver
