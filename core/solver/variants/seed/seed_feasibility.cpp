// Feasibility of the seed model: every planned target of a cycle in reach, above the ground
// and within the knee's limit (after the ranges and the frame count, ModelVariant::validate),
// so an infeasible walk is rejected before any frame is solved.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fast_trig.h"
#include "feasibility_finding.h"
#include "gaitscope/params/keys.h"
#include "gaitscope/params/parameters.h"
#include "seed_plan.h"
#include "seed_variant.h"

using namespace gaitscope::params;

namespace gaitscope::solver::seed {
namespace {

/// First frame (1…N) of the step whose foot target is outside the leg's workspace, 0 if none.
/// Strictly inside the outer ring: a fully straight landing leaves the pivot nothing to do
/// and puts the solve exactly on the singularity.
int firstUnreachableStepFrame(const GaitParameters& p) {
  const LegGeometry leg = plan::legGeometry(p);
  const double reach = leg.upper + leg.lower;
  const double innerReach = std::abs(leg.upper - leg.lower);
  const plan::SteppingLine line = plan::steppingLine(p);
  for (int k = 1; k <= p.stepsPerState; ++k) {
    const glm::dvec2 hip = plan::leaningHipOverFoot(p, k);
    const double distance = glm::length(plan::steppingFootOverStanceFoot(p, line, k, hip) - hip);
    if (distance > reach * (1.0 - 1e-6) || distance < innerReach) {
      return k;
    }
  }
  return 0;
}

/// The longest reachable step for the other parameters (bisection; 0 if none), so the
/// message can say what would work. Reach grows then shrinks with the step only at its ends.
double longestReachableStep(GaitParameters p) {
  const double liftedAhead = p.upperLegLength * std::sin(plan::radians(p.thetaMaxDeg));
  double low = liftedAhead * 1.0001, high = 2.0 * (p.upperLegLength + p.lowerLegLength);
  p.stepLength = low;
  if (firstUnreachableStepFrame(p) > 0) {
    return 0.0;
  }
  for (int i = 0; i < 50; ++i) {
    p.stepLength = 0.5 * (low + high);
    (firstUnreachableStepFrame(p) > 0 ? high : low) = p.stepLength;
  }
  return std::floor(low * 1000.0) / 1000.0; // millimetres, rounded toward feasible
}

/// A failed feasibility check: the keys involved (the check's own key first), what would be
/// allowed and why it fails. `allowed` and `reason` name keys explicitly, so they read the
/// same whichever involved key the message puts first.
using Finding = FeasibilityFinding;

/// A feasibility check; `describe` is false when only pass or fail is wanted (the texts
/// may then stay empty, skipping their cost).
using FeasibilityCheck = std::optional<Finding> (*)(const GaitParameters& p, bool describe);

/// Keys that shape the lean α(t) over one stepping state (c0 is fixed at 90).
constexpr std::string_view kLeanKeys[] = {"lean.c1", "lean.c2", "steps_per_state", "dt"};
/// Keys that shape the leg and its lift.
constexpr std::string_view kLegKeys[] = {"upper_leg_length", "lower_leg_length", "theta_max_deg"};

/// Lean: the stance leg must lean forward monotonically and stay above the ground.
std::optional<Finding> checkLean(const GaitParameters& p, bool describe) {
  const int n = p.stepsPerState;
  for (int k = 1; k <= n; ++k) {
    const double alpha = plan::degrees(plan::leanAngle(p, k));
    if (alpha > 90.0 + 1e-9 || alpha <= 10.0) {
      if (!describe)
        return Finding{};
      return Finding{involving({"lean.c2"}, {kLeanKeys}),
                     "a lean α(t) = c2·t² + c1·t + c0 between 10° and 90° during the step (t ≤ "
                     "steps_per_state × dt = " +
                         formatDerived(n * p.timeStep) + " s)",
                     "α reaches " + formatDerived(alpha) + "° at frame " + std::to_string(k) +
                         " of " + std::to_string(n) + " of the step (90° is upright)"};
    }
  }
  return std::nullopt;
}

/// Lift: the lifted foot must still be behind the step target, or the "step" goes back.
std::optional<Finding> checkLiftAhead(const GaitParameters& p, bool describe) {
  const double liftedAhead = p.upperLegLength * std::sin(plan::radians(p.thetaMaxDeg));
  if (liftedAhead < p.stepLength)
    return std::nullopt;
  if (!describe)
    return Finding{};
  return Finding{involving({"theta_max_deg", "step_length", "upper_leg_length"}),
                 "a lift that leaves the foot behind the step target: upper_leg_length · "
                 "sin(theta_max_deg) < step_length",
                 "the lifted foot would be " + formatDerived(liftedAhead) +
                     " m ahead of the stance foot, past the step target at " +
                     formatNumber(p.stepLength) + " m"};
}

/// Step: every target of the stepping foot must be inside the leg's workspace.
std::optional<Finding> checkStepReach(const GaitParameters& p, bool describe) {
  const int frame = firstUnreachableStepFrame(p);
  if (frame == 0)
    return std::nullopt;
  if (!describe)
    return Finding{};
  const int n = p.stepsPerState;
  const double longest = longestReachableStep(p);
  const std::string more = "more lean (lean.c1, lean.c2) or a longer one (steps_per_state × dt)";
  return Finding{involving({"step_length"}, {kLeanKeys, kLegKeys}),
                 longest > 0.0 ? "step_length at most " + formatDerived(longest) +
                                     " m with this lean and these leg lengths, or " + more
                               : "no step_length is reachable with this lean: " + more,
                 "the stepping foot cannot reach its target at frame " + std::to_string(frame) +
                     " of " + std::to_string(n) + " of the step: the lean ends at " +
                     formatDerived(plan::degrees(plan::leanAngle(p, n))) + "° after " +
                     formatDerived(n * p.timeStep) + " s (steps_per_state × dt), the leg reaches " +
                     formatDerived(p.upperLegLength + p.lowerLegLength) + " m"};
}

/// sin and cos of start + k·step for k = 1, 2, … in turn: a rotation by the step from the
/// previous k (angle addition, no trigonometry), evaluated afresh every 64 steps, so that
/// the error stays below about 1e-14.
class SteppedAngle {
public:
  SteppedAngle(double start, double step)
      : start_(start), step_(step), rotation_(detail::sinCos(step)), value_(detail::sinCos(start)) {
  }
  /// Cosine at the next k.
  double nextCos() {
    ++k_;
    if (k_ % 64 == 0) {
      value_ = detail::sinCos(start_ + k_ * step_);
    } else {
      value_ = {value_.sin * rotation_.cos + value_.cos * rotation_.sin,
                value_.cos * rotation_.cos - value_.sin * rotation_.sin};
    }
    return value_.cos;
  }

private:
  double start_, step_;
  detail::SinCos rotation_, value_;
  int k_ = 0;
};

/// Foot height relative to the hip of a leg whose thigh (θ) and shank (θ − ζ) angles sweep
/// linearly over the `frames` frames of a state: a quick estimate per frame (SteppedAngle)
/// that is within margin() of the exact kinematics, so that only frames near the ground
/// need the exact height.
class SweptFootHeight {
public:
  SweptFootHeight(const LegGeometry& leg, const LegAngles& from, const LegAngles& perFrame,
                  int frames)
      : leg_(leg), thigh_(from.hipAngle, perFrame.hipAngle),
        shank_(from.hipAngle - from.kneeFlexion, perFrame.hipAngle - perFrame.kneeFlexion) {
    // The estimate differs from the exact height by a few hundred rounding errors of the
    // angles (< 1e-13 of the largest) and of the height: 1e-9 of both is far more.
    const double largestAngle =
        std::max(std::abs(from.hipAngle), std::abs(from.hipAngle - from.kneeFlexion)) +
        frames * std::max(std::abs(perFrame.hipAngle),
                          std::abs(perFrame.hipAngle - perFrame.kneeFlexion));
    margin_ = 1e-9 * (leg.upper + leg.lower) * (1.0 + largestAngle);
  }
  /// The next frame's foot height relative to the hip (−u cos θ − L cos(θ − ζ)), metres.
  double next() { return -leg_.upper * thigh_.nextCos() - leg_.lower * shank_.nextCos(); }
  double margin() const { return margin_; }

private:
  LegGeometry leg_;
  SteppedAngle thigh_, shank_;
  double margin_ = 0.0;
};

/// The per-frame change of plan::blend(from, to, k / n) over k.
LegAngles blendStep(const LegAngles& from, const LegAngles& to, int n) {
  return {(to.hipAngle - from.hipAngle) / n, (to.kneeFlexion - from.kneeFlexion) / n};
}

/// The clearance tolerance: a foot this far below the ground counts as touching it.
constexpr double kClearanceTolerance = 1e-9;

/// Pivot (State 3): the trailing swing leg, pulled forward, must clear the ground.
std::optional<Finding> checkPivotClearance(const GaitParameters& p, bool describe) {
  const LegGeometry leg = plan::legGeometry(p);
  const int n = p.stepsPerState;
  LegAngles landing;
  plan::landingPose(p, landing); // reachable: checked before
  const glm::dvec2 pivot(p.stepLength, 0.0);
  // Heights by the quick estimate; a frame near or below the tolerance by the exact
  // kinematics (so the verdict is the exact one).
  SweptFootHeight stance(leg, landing, blendStep(landing, plan::standingPose(), n), n);
  const LegAngles pulled0 = plan::pulledSwingAngles(p, 0);
  SweptFootHeight swing(leg, pulled0,
                        {plan::radians(p.swingDthetaDeg), plan::radians(p.swingDzetaDeg)}, n);
  const double margin = stance.margin() + swing.margin();
  for (int k = 1; k <= n; ++k) {
    if (swing.next() - stance.next() >= -kClearanceTolerance + margin) {
      continue;
    }
    const double tau = static_cast<double>(k) / n;
    const glm::dvec2 hip =
        pivot - footRelativeToHip(leg, plan::blend(landing, plan::standingPose(), tau));
    const glm::dvec2 swingFoot = hip + footRelativeToHip(leg, plan::pulledSwingAngles(p, k));
    if (swingFoot.y < -kClearanceTolerance) {
      if (!describe)
        return Finding{};
      return Finding{
          involving({"swing_dzeta_deg", "swing_dtheta_deg", "step_length"}, {kLeanKeys, kLegKeys}),
          "a swing foot above the ground while the stance foot pivots: more knee "
          "flexion per frame (swing_dzeta_deg) or less thigh swing (swing_dtheta_deg)",
          "the swing foot goes " + formatDerived(-swingFoot.y * 1000.0) +
              " mm below the ground at frame " + std::to_string(k) + " of " + std::to_string(n) +
              " of the pivot state"};
    }
  }
  return std::nullopt;
}

/// Lift (State 4, from the pulled pose): the foot must stay above the ground.
std::optional<Finding> checkLiftClearance(const GaitParameters& p, bool describe) {
  const LegGeometry leg = plan::legGeometry(p);
  const int n = p.stepsPerState;
  const LegAngles pulled = plan::pulledSwingAngles(p, n);
  const glm::dvec2 hipUpright(0.0, leg.upper + leg.lower);
  // As in checkPivotClearance: the exact height only near the ground.
  SweptFootHeight swing(leg, pulled, blendStep(pulled, plan::liftedPose(p), n), n);
  for (int k = 1; k <= n; ++k) {
    if (hipUpright.y + swing.next() >= -kClearanceTolerance + swing.margin()) {
      continue;
    }
    const double tau = static_cast<double>(k) / n;
    const glm::dvec2 foot =
        hipUpright + footRelativeToHip(leg, plan::blend(pulled, plan::liftedPose(p), tau));
    if (foot.y < -kClearanceTolerance) {
      if (!describe)
        return Finding{};
      return Finding{involving({"theta_max_deg", "swing_dtheta_deg", "swing_dzeta_deg"},
                               {kLeanKeys, kLegKeys}),
                     "a lift the swing foot reaches without touching the ground",
                     "lifting from the pulled-forward pose drives the foot " +
                         formatDerived(-foot.y * 1000.0) + " mm into the ground at frame " +
                         std::to_string(k) + " of " + std::to_string(n) + " of the lift"};
    }
  }
  return std::nullopt;
}

/// In the order the walk needs them: each assumes the ones before it passed.
constexpr FeasibilityCheck kFeasibilityChecks[] = {checkLean, checkLiftAhead, checkStepReach,
                                                   checkPivotClearance, checkLiftClearance};

} // namespace

std::vector<ParameterIssue> feasibilityIssues(const GaitParameters& p) {
  // Reach, lean, clearance and knee limits of every planned target of one cycle: the first
  // check that fails.
  for (FeasibilityCheck feasible : kFeasibilityChecks) {
    if (const auto finding = feasible(p, true)) {
      return {
          blameFinding(p, *finding, [&](const GaitParameters& q) { return !feasible(q, false); })};
    }
  }
  return {};
}

} // namespace gaitscope::solver::seed
