// Validation: ranges first, then the feasibility of every planned target (reach, ground
// clearance, knee limit), so an infeasible walk is rejected before any frame is solved.
#include <cmath>
#include <cstdio>
#include <string>

#include "gait_plan.h"
#include "gaitscope/keys.h"
#include "gaitscope/parameters.h"

namespace gaitscope {
namespace {

/// A derived quantity for a message (an angle reached, a distance): six significant digits.
std::string formatDerived(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

class Checker {
public:
  std::vector<ParameterIssue> issues;

  /// An issue about `key`, its value read through the key table.
  void add(std::string_view key, const GaitParameters& p, std::string allowed, std::string reason) {
    issues.push_back({std::string(key), formatValue(findConfigKey(key)->get(p)), std::move(allowed),
                      std::move(reason)});
  }
};

/// Every key's own range (from the key table), then the rules between keys.
void checkRanges(const GaitParameters& p, Checker& check) {
  for (const ConfigKey& key : configKeys())
    if (auto issue = checkRange(key, p))
      check.issues.push_back(std::move(*issue));
  if (p.reverseAtCycle && p.cycles == 1) { // cycles < 1 is out of range already
    check.add("cycles", p, "at least 2 when reverse_at_cycle is set",
              "there must be a cycle left to walk back");
  } else if (p.reverseAtCycle && *p.reverseAtCycle >= 1 && p.cycles >= 2 &&
             *p.reverseAtCycle > p.cycles - 1) {
    check.add("reverse_at_cycle", p, "integer 1 … " + std::to_string(p.cycles - 1) + ", or null",
              "out of range: the reversal must leave a cycle to walk back (cycles = " +
                  std::to_string(p.cycles) + ")");
  }
}

/// First frame (1…N) of the step whose foot target is outside the leg's workspace, 0 if none.
/// Strictly inside the outer ring: a fully straight landing leaves the pivot nothing to do
/// and puts the solve exactly on the singularity.
int firstUnreachableStepFrame(const GaitParameters& p) {
  const LegGeometry leg = plan::legGeometry(p);
  const double reach = leg.upper + leg.lower;
  const double innerReach = std::abs(leg.upper - leg.lower);
  for (int k = 1; k <= p.stepsPerState; ++k) {
    const double distance =
        glm::length(plan::steppingFootOverStanceFoot(p, k) - plan::leaningHipOverFoot(p, k));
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

/// Reach, lean, clearance and knee limits of every planned target of one cycle.
void checkFeasibility(const GaitParameters& p, Checker& check) {
  const LegGeometry leg = plan::legGeometry(p);
  const double reach = leg.upper + leg.lower;
  const int n = p.stepsPerState;
  // Lean: the stance leg must lean forward monotonically and stay above the ground.
  for (int k = 1; k <= n; ++k) {
    const double alpha = plan::degrees(plan::leanAngle(p, k));
    if (alpha > 90.0 + 1e-9 || alpha <= 10.0) {
      check.add("lean.c2", p,
                "a lean α(t) = c2·t² + c1·t + c0 between 10° and 90° during the step (t ≤ " +
                    formatDerived(n * p.timeStep) + " s)",
                "α reaches " + formatDerived(alpha) + "° at frame " + std::to_string(k) +
                    " of the step (90° is upright)");
      return;
    }
  }
  // Lift: the lifted foot must still be behind the step target, or the "step" goes back.
  const double liftedAhead = leg.upper * std::sin(plan::radians(p.thetaMaxDeg));
  if (liftedAhead >= p.stepLength) {
    check.add("theta_max_deg", p,
              "a lift that leaves the foot behind the step target: u·sin θmax < step_length (" +
                  formatNumber(p.stepLength) + " m)",
              "the lifted foot would be " + formatDerived(liftedAhead) +
                  " m ahead, past the step target");
    return;
  }
  // Step: every target of the stepping foot must be inside the leg's workspace.
  if (const int frame = firstUnreachableStepFrame(p); frame > 0) {
    const double alphaEnd = plan::degrees(plan::leanAngle(p, n));
    const double longest = longestReachableStep(p);
    check.add("step_length", p,
              longest > 0.0
                  ? "at most " + formatDerived(longest) + " m with this lean and these leg lengths"
                  : "no step is reachable with this lean",
              "the stepping foot cannot reach its target at frame " + std::to_string(frame) +
                  " of the step (the lean ends at " + formatDerived(alphaEnd) +
                  "°, the leg reaches " + formatDerived(leg.upper + leg.lower) +
                  " m); shorten the step or lean further (lean.c1, lean.c2)");
    return;
  }
  // Pivot (State 3): the trailing swing leg, pulled forward, must clear the ground.
  LegAngles landing;
  plan::landingPose(p, landing); // reachable: checked above
  const glm::dvec2 pivot(p.stepLength, 0.0);
  for (int k = 1; k <= n; ++k) {
    const double tau = static_cast<double>(k) / n;
    const glm::dvec2 hip =
        pivot - footRelativeToHip(leg, plan::blend(landing, plan::standingPose(), tau));
    const glm::dvec2 swingFoot = hip + footRelativeToHip(leg, plan::pulledSwingAngles(p, k));
    if (swingFoot.y < -1e-9) {
      check.add("swing_dzeta_deg", p,
                "values that keep the swing foot above the ground (more knee flexion per frame, or "
                "less swing_dtheta_deg)",
                "the swing foot goes " + formatDerived(-swingFoot.y * 1000.0) +
                    " mm below the ground at frame " + std::to_string(k) + " of the pivot state");
      return;
    }
  }
  // Lift (State 4, from the pulled pose): the foot must stay above the ground.
  const LegAngles pulled = plan::pulledSwingAngles(p, n);
  const glm::dvec2 hipUpright(0.0, reach);
  for (int k = 1; k <= n; ++k) {
    const double tau = static_cast<double>(k) / n;
    const glm::dvec2 foot =
        hipUpright + footRelativeToHip(leg, plan::blend(pulled, plan::liftedPose(p), tau));
    if (foot.y < -1e-9) {
      check.add("theta_max_deg", p, "a lift the swing foot reaches without touching the ground",
                "lifting from the pulled-forward pose drives the foot " +
                    formatDerived(-foot.y * 1000.0) + " mm into the ground at frame " +
                    std::to_string(k) + " of the lift");
      return;
    }
  }
}

} // namespace

std::vector<ParameterIssue> validateParameters(const GaitParameters& parameters) {
  Checker check;
  checkRanges(parameters, check);
  if (check.issues.empty()) {
    checkFeasibility(parameters, check);
  }
  return check.issues;
}

} // namespace gaitscope
