// The extended model's plan: every designed target of a cycle, of the start from rest and
// of the stop, in closed form (see extended_plan.h and docs/model.md).
#include "extended_plan.h"

#include <algorithm>
#include <cmath>

#include "seed_plan.h" // the closed-form two-link IK and the leg's geometry, shared

using namespace gaitscope::params;

namespace gaitscope::solver::extended {
namespace {

/// The joint rates (per frame) that move a leg's foot by `footVelocity` relative to the hip
/// (per frame): J⁻¹·v, or for a straight knee the thigh's rotation alone (a straight leg
/// keeps its length; the velocity of a planted foot is then perpendicular to it).
LegAngles ratesFor(const LegGeometry& leg, const LegAngles& q, glm::dvec2 footVelocity) {
  const glm::dmat2 j = footJacobian(leg, q);
  const double det = j[0][0] * j[1][1] - j[1][0] * j[0][1];
  if (std::abs(std::sin(q.kneeFlexion)) < 1e-9) {
    const glm::dvec2 thighColumn = j[0];
    return {glm::dot(thighColumn, footVelocity) / glm::dot(thighColumn, thighColumn), 0.0};
  }
  return {(j[1][1] * footVelocity.x - j[1][0] * footVelocity.y) / det,
          (-j[0][1] * footVelocity.x + j[0][0] * footVelocity.y) / det};
}

/// The two-link IK on the ζ ≥ 0 branch (plan::analyticFootIk), with a target at full reach
/// up to rounding taken as the straight leg.
bool solvePose(const LegGeometry& leg, glm::dvec2 footOverHip, LegAngles& out) {
  const double reach = leg.upper + leg.lower;
  const double distance2 = glm::dot(footOverHip, footOverHip);
  if (distance2 > reach * reach && distance2 <= reach * reach * (1.0 + 1e-12)) {
    out = {std::atan2(footOverHip.x, -footOverHip.y), 0.0};
    return true;
  }
  return plan::analyticFootIk(leg, footOverHip, out);
}

PlannedPose pose(const LegAngles& q) {
  return {q, detail::LegTrig(q)};
}

/// Appends a frame of `phase`: the stance leg at `stance`, the swing leg at `swing`.
void append(SupportPlan& phase, const LegGeometry& leg, const LegAngles& stance,
            const LegAngles& swing) {
  phase.stance.push_back(pose(stance));
  phase.hip.push_back(-footRelativeToHip(leg, stance));
  phase.swingAngles.push_back(swing);
  phase.swingFoot.push_back(footRelativeToHip(leg, swing));
}

/// Sets frame `j` of `phase`'s stance leg to exactly `q` (no rounding of a curve at a knot).
void setStance(SupportPlan& phase, const LegGeometry& leg, int j, const LegAngles& q) {
  const auto at = static_cast<std::size_t>(j);
  phase.stance.at(at) = pose(q);
  phase.hip.at(at) = -footRelativeToHip(leg, q);
}

/// A swing from `from` (lifting) to `to` (landing) over `frames` frames, j = 0 … frames: the
/// knee is launched toward its peak `peakKnee` (reached `peakFrame` frames after the lift) at
/// `kneeLaunch` times its mean rate and eases into the landing knee; the thigh is launched
/// toward the landing angle at `thighLaunch` times its mean rate, reached `thighFrame` frames
/// after the lift, and held.
LegAngles swingAt(double j, const LegAngles& from, const LegAngles& to, double peakKnee,
                  double peakFrame, double thighFrame, double thighLaunch, double kneeLaunch,
                  double frames) {
  LegAngles q;
  q.kneeFlexion = j <= peakFrame
                      ? hermite(j, 0.0, peakFrame, from.kneeFlexion, peakKnee,
                                kneeLaunch * (peakKnee - from.kneeFlexion) / peakFrame, 0.0)
                      : hermite(j, peakFrame, frames, peakKnee, to.kneeFlexion, 0.0, 0.0);
  q.hipAngle = j < thighFrame
                   ? hermite(j, 0.0, thighFrame, from.hipAngle, to.hipAngle,
                             thighLaunch * (to.hipAngle - from.hipAngle) / thighFrame, 0.0)
                   : to.hipAngle;
  return q;
}

} // namespace

double hermite(double t, double t0, double t1, double p0, double p1, double m0, double m1) {
  const double h = t1 - t0;
  const double s = (t - t0) / h;
  const double s2 = s * s, s3 = s2 * s;
  return (2.0 * s3 - 3.0 * s2 + 1.0) * p0 + (s3 - 2.0 * s2 + s) * h * m0 +
         (-2.0 * s3 + 3.0 * s2) * p1 + (s3 - s2) * h * m1;
}

Timing timingOf(const GaitParameters& p) {
  const ExtendedParameters& e = p.extended;
  Timing t;
  t.cycle = 6 * p.stepsPerState;
  t.half = 3 * p.stepsPerState;
  t.doubleSupport = static_cast<int>(std::lround(e.doubleSupportPercent / 100.0 * t.cycle));
  t.singleSupport = t.half - t.doubleSupport;
  const double footOff = t.half + t.doubleSupport;
  t.midstance = e.midstancePercent / 100.0 * t.cycle;
  t.swingKneePeak = e.swingKneePeakPercent / 100.0 * t.cycle - footOff;
  t.swingThigh = e.swingThighPercent / 100.0 * t.cycle - footOff;
  return t;
}

ExtendedPlan makePlan(const GaitParameters& p) {
  const ExtendedParameters& e = p.extended;
  ExtendedPlan plan;
  plan.leg = plan::legGeometry(p);
  plan.step = p.stepLength;
  plan.timing = timingOf(p);
  const Timing& t = plan.timing;
  plan.meanTravelPerFrame = 2.0 * p.stepLength / t.cycle;
  const int n = t.doubleSupport, m = t.singleSupport;
  if (n < 1 || m < 1 || !(t.swingKneePeak > 0.0) || !(t.swingThigh > 0.0) || !(t.midstance > n) ||
      !(t.midstance < t.half)) {
    return plan; // validation names the timing keys
  }
  const double u = plan.leg.upper, l = plan.leg.lower, s = plan.step;
  const auto length2 = [&](double knee) { return u * u + l * l + 2.0 * u * l * std::cos(knee); };
  const double strikeKnee = plan::radians(e.strikeKneeDeg);
  const double loadingKnee = plan::radians(e.loadingKneeDeg);
  const double strikeLength2 = length2(strikeKnee), loadingLength2 = length2(loadingKnee);

  // The strike: the hip where the leading leg (knee at strike) and the trailing leg (knee
  // at the other foot's strike) both reach, s apart: x0 from the two circles.
  plan.strikeHipX = (length2(plan::radians(e.trailingKneeDeg)) - strikeLength2 - s * s) / (2.0 * s);
  plan.strikeHipY2 = strikeLength2 - plan.strikeHipX * plan.strikeHipX;
  if (!(plan.strikeHipY2 > 0.0)) {
    return plan;
  }

  // Double support: x linear in time (the pelvis's speed), ρL² eased out to its loading value.
  const double travel = e.doubleSupportSpeedPercent / 100.0 * plan.meanTravelPerFrame * n;
  bool reachable = true;
  for (int k = 0; k <= n; ++k) {
    const double tau = static_cast<double>(k) / n;
    const double lead2 = strikeLength2 + (loadingLength2 - strikeLength2) * (2.0 * tau - tau * tau);
    const double x = plan.strikeHipX + travel * tau;
    const double y2 = lead2 - x * x;
    const double y = std::sqrt(std::max(y2, 0.0));
    plan.doubleSupportHip.emplace_back(x, y);
    plan.leadLength2.push_back(lead2);
    plan.trailLength2.push_back(y2 > 0.0 ? (x + s) * (x + s) + y2 : -1.0);
    LegAngles lead, trail;
    reachable = reachable && y2 > 0.0 && solvePose(plan.leg, glm::dvec2(-x, -y), lead) &&
                solvePose(plan.leg, glm::dvec2(-s - x, -y), trail);
    plan.leadAngles.push_back(lead);
    plan.trailAngles.push_back(trail);
  }
  if (!reachable) {
    return plan;
  }

  // The pelvis's velocity at both ends of double support, and the joint rates it gives the
  // planted legs there (the foot is fixed, so it moves by −velocity relative to the hip).
  const glm::dvec2 strikeHip = plan.doubleSupportHip.front(), endHip = plan.doubleSupportHip.back();
  const double speed = travel / n;
  const double leadRate2AtStrike = 2.0 * (loadingLength2 - strikeLength2) / n; // d(ρL²)/dk
  const glm::dvec2 strikeVelocity(speed,
                                  (0.5 * leadRate2AtStrike - strikeHip.x * speed) / strikeHip.y);
  const glm::dvec2 endVelocity(speed, -endHip.x * speed / endHip.y); // ρL² is at rest there
  const LegAngles strikePose = plan.leadAngles.front(), trailingPose = plan.trailAngles.front();
  const LegAngles loadedPose = plan.leadAngles.back(), footOffPose = plan.trailAngles.back();
  const LegAngles strikeRates = ratesFor(plan.leg, strikePose, -strikeVelocity);
  const LegAngles trailingRates = ratesFor(plan.leg, trailingPose, -strikeVelocity);
  const LegAngles loadedRates = ratesFor(plan.leg, loadedPose, -endVelocity);

  // Single support: the stance leg from the loaded pose to the trailing pose, its knee
  // through the mid-stance minimum; the swing leg from foot off to the strike pose.
  const double midstanceKnee = plan::radians(e.midstanceKneeDeg);
  const double midstance = t.midstance - n; // frames after the end of double support
  const double swingKnee = plan::radians(e.swingKneeDeg);
  for (int j = 0; j <= m; ++j) {
    LegAngles q;
    q.hipAngle = hermite(j, 0.0, m, loadedPose.hipAngle, trailingPose.hipAngle,
                         loadedRates.hipAngle, trailingRates.hipAngle);
    q.kneeFlexion =
        j <= midstance ? hermite(j, 0.0, midstance, loadedPose.kneeFlexion, midstanceKnee, 0.0, 0.0)
                       : hermite(j, midstance, m, midstanceKnee, trailingPose.kneeFlexion, 0.0,
                                 trailingRates.kneeFlexion);
    append(plan.single, plan.leg, q,
           swingAt(j, footOffPose, strikePose, swingKnee, t.swingKneePeak, t.swingThigh,
                   e.swingThighLaunch, kSwingKneeLaunch, m));
  }

  // The start: from standing, at rest, into the trailing pose of a strike with its rates; the
  // other foot swings from beside the stance foot to the strike.
  // The stop: from the strike pose with its rates to standing, at rest; the trailing foot
  // swings to beside the leading foot.
  const LegAngles standing = plan::standingPose();
  // The start's knee leaves the straight leg at rest unless the strike's knee rate is so
  // steep that the curve would dip below straight first (m·rate > 3·flexion): then it leaves
  // at the least rate that keeps it flexed, k·m1 / 4 for the first k that does.
  double startKneeRate = 0.0;
  for (int k = 0; k <= 8; ++k) {
    startKneeRate = 0.25 * k * std::max(0.0, trailingRates.kneeFlexion);
    bool flexed = true;
    for (int j = 1; j < m && flexed; ++j)
      flexed = hermite(j, 0.0, m, 0.0, trailingPose.kneeFlexion, startKneeRate,
                       trailingRates.kneeFlexion) >= 0.0;
    if (flexed)
      break;
  }
  for (int j = 0; j <= m; ++j) {
    const LegAngles start{
        hermite(j, 0.0, m, 0.0, trailingPose.hipAngle, 0.0, trailingRates.hipAngle),
        hermite(j, 0.0, m, 0.0, trailingPose.kneeFlexion, startKneeRate,
                trailingRates.kneeFlexion)};
    append(plan.start, plan.leg, start,
           swingAt(j, standing, strikePose, swingKnee, t.swingKneePeak, t.swingThigh,
                   kStartStopLaunch, kStartStopLaunch, m));

    const LegAngles stop{
        hermite(j, 0.0, m, strikePose.hipAngle, 0.0, strikeRates.hipAngle, 0.0),
        hermite(j, 0.0, m, strikePose.kneeFlexion, 0.0, strikeRates.kneeFlexion, 0.0)};
    append(plan.stop, plan.leg, stop,
           swingAt(j, trailingPose, standing, swingKnee, t.swingKneePeak, t.swingThigh,
                   kStartStopLaunch, kStartStopLaunch, m));
  }
  // The ends are the exact poses (no rounding of the curves at their knots).
  setStance(plan.single, plan.leg, 0, loadedPose);
  setStance(plan.single, plan.leg, m, trailingPose);
  setStance(plan.start, plan.leg, m, trailingPose);
  setStance(plan.stop, plan.leg, m, standing);
  plan.complete = true;
  return plan;
}

} // namespace gaitscope::solver::extended
