// Feasibility of the extended model: every planned target of one cycle, of the start from
// rest and of the stop, in closed form, before any frame is solved. Each check names the
// keys involved, its own first; the issue names first a key whose default would make the
// check pass (as seed_feasibility.cpp does for the seed).
#include "extended_variant.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>

#include "extended_plan.h"
#include "feasibility_finding.h"
#include "gaitscope/params/keys.h"
#include "seed_plan.h"

using namespace gaitscope::params;

namespace gaitscope::solver::extended {
namespace {

std::string frameOf(int k, int frames, std::string_view phase) {
  return "frame " + std::to_string(k) + " of " + std::to_string(frames) + " of " +
         std::string(phase);
}

using Finding = FeasibilityFinding;

/// A check on the plan of `p`; `describe` is false when only pass or fail is wanted.
using Check = std::optional<Finding> (*)(const GaitParameters& p, const ExtendedPlan& plan,
                                         bool describe);

/// Keys that shape double support and the strike.
constexpr std::string_view kDoubleSupportKeys[] = {"extended.loading_knee_deg",
                                                   "extended.double_support_speed_percent",
                                                   "extended.double_support_percent",
                                                   "extended.strike_knee_deg",
                                                   "extended.trailing_knee_deg",
                                                   "step_length",
                                                   "steps_per_state",
                                                   "upper_leg_length",
                                                   "lower_leg_length"};
/// Keys that shape the stance leg in single support.
constexpr std::string_view kStanceKeys[] = {"extended.midstance_knee_deg",
                                            "extended.midstance_percent",
                                            "extended.trailing_knee_deg",
                                            "extended.loading_knee_deg",
                                            "extended.double_support_speed_percent",
                                            "step_length"};
/// Keys that shape the swing.
constexpr std::string_view kSwingKeys[] = {
    "extended.swing_knee_deg",         "extended.swing_knee_peak_percent",
    "extended.swing_thigh_percent",    "extended.swing_thigh_launch",
    "extended.double_support_percent", "step_length"};

std::optional<Finding> checkSolver(const GaitParameters& p, const ExtendedPlan&, bool describe) {
  if (p.solver != SolverMode::Paper)
    return std::nullopt;
  if (!describe)
    return Finding{};
  return Finding{{"solver", "model"},
                 "\"corrected\" with model \"extended\"",
                 "the paper's open-loop update is defined for the seed's States 1–6 only; the "
                 "extended model's double support solves both legs in closed loop"};
}

std::optional<Finding> checkTiming(const GaitParameters&, const ExtendedPlan& plan, bool describe) {
  const Timing& t = plan.timing;
  const double footOffPercent = 100.0 * (t.half + t.doubleSupport) / t.cycle;
  std::optional<Finding> finding;
  if (t.doubleSupport < 1 || t.singleSupport < 2) {
    finding =
        Finding{involving({"extended.double_support_percent", "steps_per_state"}),
                "a double support of at least one frame and a single support of at least two (the "
                "cycle is 6 × steps_per_state frames)",
                "double support rounds to " + std::to_string(t.doubleSupport) +
                    " frames and single support to " + std::to_string(t.singleSupport) +
                    " of the " + std::to_string(t.cycle) + " frames of a cycle"};
  } else if (!(t.midstance > t.doubleSupport) || !(t.midstance < t.half)) {
    finding = Finding{involving({"extended.midstance_percent", "extended.double_support_percent"}),
                      "extended.midstance_percent between the end of double support (" +
                          formatDerived(100.0 * t.doubleSupport / t.cycle) + " %) and 50",
                      "the stance knee must be straightest in single support"};
  } else if (!(t.swingKneePeak > 0.0) || !(t.swingKneePeak < t.singleSupport)) {
    finding =
        Finding{involving({"extended.swing_knee_peak_percent", "extended.double_support_percent"}),
                "extended.swing_knee_peak_percent between foot off (" +
                    formatDerived(footOffPercent) + " %) and 100",
                "the swing knee peaks in the swing"};
  } else if (!(t.swingThigh > 0.0) || t.swingThigh > t.singleSupport) {
    finding =
        Finding{involving({"extended.swing_thigh_percent", "extended.double_support_percent"}),
                "extended.swing_thigh_percent after foot off (" + formatDerived(footOffPercent) +
                    " %), at most 100",
                "the swing thigh reaches its landing angle during the swing"};
  }
  if (finding && !describe)
    return Finding{};
  return finding;
}

std::optional<Finding> checkStrike(const GaitParameters& p, const ExtendedPlan& plan,
                                   bool describe) {
  const double s = plan.step;
  if (plan.strikeHipY2 > 0.0 && plan.strikeHipX < 0.0 && plan.strikeHipX > -s)
    return std::nullopt;
  if (!describe)
    return Finding{};
  const double u = plan.leg.upper, l = plan.leg.lower;
  const auto length = [&](double deg) {
    return std::sqrt(u * u + l * l + 2.0 * u * l * std::cos(plan::radians(deg)));
  };
  const double lead = length(p.extended.strikeKneeDeg);
  const double trail = length(p.extended.trailingKneeDeg);
  const auto keys =
      involving({"step_length", "extended.strike_knee_deg", "extended.trailing_knee_deg",
                 "upper_leg_length", "lower_leg_length"});
  if (!(plan.strikeHipY2 > 0.0))
    return Finding{keys,
                   "step_length below " + formatDerived(lead + trail) +
                       " m with these knees at foot strike, or straighter knees",
                   "at foot strike the leading leg (" + formatDerived(lead) +
                       " m) and the trailing leg (" + formatDerived(trail) +
                       " m) cannot both reach feet " + formatNumber(s) + " m apart"};
  return Finding{
      keys, "a hip between the feet at foot strike: knees at foot strike closer to each other",
      "with these knees the hip would be " +
          formatDerived(plan.strikeHipX > 0.0 ? plan.strikeHipX : -s - plan.strikeHipX) + " m " +
          (plan.strikeHipX > 0.0 ? "ahead of the leading" : "behind the trailing") +
          " foot at foot strike"};
}

std::optional<Finding> checkDoubleSupport(const GaitParameters& p, const ExtendedPlan& plan,
                                          bool describe) {
  const double u = plan.leg.upper, l = plan.leg.lower;
  const double reach2 = (u + l) * (u + l) * (1.0 - 2e-6), inner2 = (u - l) * (u - l);
  const int n = plan.timing.doubleSupport;
  for (int k = 0; k <= n; ++k) {
    const double trail2 = plan.trailLength2[k];
    if (trail2 >= inner2 && trail2 < reach2 && plan.doubleSupportHip[k].y > 0.0)
      continue;
    if (!describe)
      return Finding{};
    const double travel = plan.doubleSupportHip[n].x - plan.doubleSupportHip[0].x;
    const std::string need =
        trail2 < 0.0 ? "the hip would have to be below the ground"
                     : "the trailing leg would need to be " + formatDerived(std::sqrt(trail2)) +
                           " m long (it reaches " + formatDerived(u + l) + " m)";
    return Finding{involving({"extended.loading_knee_deg"}, {kDoubleSupportKeys}),
                   "more loading knee flexion (extended.loading_knee_deg), a slower pelvis "
                   "(extended.double_support_speed_percent) or a shorter double support "
                   "(extended.double_support_percent)",
                   "the trailing foot is out of reach at " + frameOf(k, n, "double support") +
                       ": the pelvis travels " + formatDerived(travel) +
                       " m while the leading knee flexes to " +
                       formatDerived(p.extended.loadingKneeDeg) + "°; " + need};
  }
  return std::nullopt;
}

/// Every check before this one passed, so the plan has its tables (a safeguard: the plan is
/// incomplete only when one of them fails).
std::optional<Finding> checkComplete(const GaitParameters&, const ExtendedPlan& plan,
                                     bool describe) {
  if (plan.complete)
    return std::nullopt;
  if (!describe)
    return Finding{};
  return Finding{involving({"extended.loading_knee_deg"}, {kDoubleSupportKeys}),
                 "a double support whose every target both legs reach",
                 "a leg cannot reach its foot in double support"};
}

std::optional<Finding> checkStanceKnee(const GaitParameters&, const ExtendedPlan& plan,
                                       bool describe) {
  const auto bent = [](const std::vector<PlannedPose>& poses, std::string_view phase, bool describe,
                       std::vector<std::string_view> keys,
                       std::string allowed) -> std::optional<Finding> {
    for (std::size_t j = 0; j < poses.size(); ++j) {
      if (poses[j].angles.kneeFlexion >= 0.0)
        continue;
      if (!describe)
        return Finding{};
      return Finding{std::move(keys), std::move(allowed),
                     "the stance knee would overextend to " +
                         formatDerived(plan::degrees(poses[j].angles.kneeFlexion)) + "° at " +
                         frameOf(static_cast<int>(j), static_cast<int>(poses.size()) - 1, phase)};
    }
    return std::nullopt;
  };
  if (auto finding = bent(plan.single.stance, "single support", describe,
                          involving({"extended.midstance_knee_deg"}, {kStanceKeys}),
                          "a stance knee that bends backward only: more mid-stance flexion "
                          "(extended.midstance_knee_deg) or a later mid-stance "
                          "(extended.midstance_percent)"))
    return finding;
  // The start rises from the straight standing leg into the trailing pose of a strike at
  // the rate the strike gives it: the strike's keys shape it.
  return bent(
      plan.start.stance, "the start from rest", describe,
      involving({"extended.strike_knee_deg", "extended.trailing_knee_deg"}, {kDoubleSupportKeys}),
      "a stance knee that bends backward only in the start from rest: a more flexed "
      "knee at foot strike (extended.strike_knee_deg) or at the other foot's strike "
      "(extended.trailing_knee_deg)");
}

std::optional<Finding> checkPelvisSpeed(const GaitParameters&, const ExtendedPlan& plan,
                                        bool describe) {
  const double slowest = kMinPelvisSpeedFraction * plan.meanTravelPerFrame;
  for (std::size_t j = 0; j + 1 < plan.single.hip.size(); ++j) {
    const double travel = plan.single.hip[j + 1].x - plan.single.hip[j].x;
    if (travel >= slowest)
      continue;
    if (!describe)
      return Finding{};
    return Finding{involving({"extended.midstance_percent"}, {kStanceKeys, kDoubleSupportKeys}),
                   "a pelvis never slower than " + formatDerived(100.0 * kMinPelvisSpeedFraction) +
                       " % of its mean speed",
                   "the pelvis slows to " +
                       formatDerived(100.0 * travel / plan.meanTravelPerFrame) +
                       " % of its mean speed at " +
                       frameOf(static_cast<int>(j) + 1,
                               static_cast<int>(plan.single.hip.size()) - 1, "single support")};
  }
  return std::nullopt;
}

/// Below this a foot touches the ground (as in seed_feasibility.cpp).
constexpr double kClearanceTolerance = 1e-9;

std::optional<Finding> checkClearance(const GaitParameters&, const ExtendedPlan& plan,
                                      bool describe) {
  const std::pair<const SupportPlan*, std::string_view> swings[] = {
      {&plan.single, "single support (the swing)"},
      {&plan.start, "the start from rest"},
      {&plan.stop, "the stop"}};
  for (const auto& [swing, phase] : swings) {
    for (std::size_t j = 1; j + 1 < swing->swingFoot.size(); ++j) {
      const double height = swing->hip[j].y + swing->swingFoot[j].y;
      if (height >= -kClearanceTolerance)
        continue;
      if (!describe)
        return Finding{};
      return Finding{
          involving({"extended.swing_knee_deg"}, {kSwingKeys, kDoubleSupportKeys}),
          "a swing foot above the ground: more swing knee flexion "
          "(extended.swing_knee_deg), an earlier peak "
          "(extended.swing_knee_peak_percent) or a later thigh "
          "(extended.swing_thigh_percent)",
          "the swing foot goes " + formatDerived(-height * 1000.0) + " mm below the ground at " +
              frameOf(static_cast<int>(j), static_cast<int>(swing->swingFoot.size()) - 1, phase)};
    }
  }
  return std::nullopt;
}

std::optional<Finding> checkJointRates(const GaitParameters& p, const ExtendedPlan& plan,
                                       bool describe) {
  const double limit = plan::radians(kMaxJointRateDegPerPercent * 100.0 / plan.timing.cycle);
  // Each phase as the sequence of angles it moves through, from the frame before it.
  std::vector<LegAngles> stance, swingSeq, start, startSwing, stop, stopSwing;
  for (const auto& q : plan.single.stance)
    stance.push_back(q.angles);
  for (const auto& q : plan.start.stance)
    start.push_back(q.angles);
  for (const auto& q : plan.stop.stance)
    stop.push_back(q.angles);
  swingSeq = plan.single.swingAngles;
  swingSeq.push_back(plan.leadAngles.size() > 1 ? plan.leadAngles[1] : plan.leadAngles[0]);
  startSwing = plan.start.swingAngles;
  stopSwing = plan.stop.swingAngles;
  struct Sequence {
    const std::vector<LegAngles>& angles;
    std::string_view phase;
  };
  const Sequence sequences[] = {{plan.leadAngles, "double support (leading leg)"},
                                {plan.trailAngles, "double support (trailing leg)"},
                                {stance, "single support (stance leg)"},
                                {swingSeq, "the swing and the next strike"},
                                {start, "the start from rest (stance leg)"},
                                {startSwing, "the start from rest (swing leg)"},
                                {stop, "the stop (stance leg)"},
                                {stopSwing, "the stop (swing leg)"}};
  for (const Sequence& sequence : sequences) {
    for (std::size_t k = 1; k < sequence.angles.size(); ++k) {
      const double thigh = std::abs(sequence.angles[k].hipAngle - sequence.angles[k - 1].hipAngle);
      const double knee =
          std::abs(sequence.angles[k].kneeFlexion - sequence.angles[k - 1].kneeFlexion);
      if (thigh <= limit && knee <= limit)
        continue;
      if (!describe)
        return Finding{};
      return Finding{
          involving({"steps_per_state", "extended.strike_knee_deg", "extended.trailing_knee_deg"},
                    {kDoubleSupportKeys, kSwingKeys}),
          "joints that move at most " + formatDerived(kMaxJointRateDegPerPercent) +
              "° per percent of the cycle (" + formatDerived(plan::degrees(limit)) +
              "° per frame with steps_per_state = " + std::to_string(p.stepsPerState) + ")",
          "the " + std::string(thigh > limit ? "thigh" : "knee") + " would move " +
              formatDerived(plan::degrees(std::max(thigh, knee))) + "° in one frame at " +
              frameOf(static_cast<int>(k), static_cast<int>(sequence.angles.size()) - 1,
                      sequence.phase) +
              " (a knee near straight cannot change its length quickly)"};
    }
  }
  return std::nullopt;
}

/// In the order the plan needs them: each assumes the ones before it passed.
constexpr Check kChecks[] = {checkSolver,        checkTiming,    checkStrike,
                             checkDoubleSupport, checkComplete,  checkStanceKnee,
                             checkPelvisSpeed,   checkClearance, checkJointRates};

/// Whether `check` passes on `p`, with the plan of `p` (a check after a failed stage fails).
bool passes(Check check, const GaitParameters& p) {
  const ExtendedPlan plan = makePlan(p);
  for (Check earlier : kChecks) {
    if (earlier == check)
      break;
    if (earlier(p, plan, false))
      return false;
  }
  return !check(p, plan, false);
}

} // namespace

std::vector<ParameterIssue> feasibilityIssues(const GaitParameters& p) {
  const ExtendedPlan plan = makePlan(p);
  for (Check check : kChecks) {
    if (auto finding = check(p, plan, true))
      return {blameFinding(p, *finding, [&](const GaitParameters& q) { return passes(check, q); })};
  }
  return {};
}

} // namespace gaitscope::solver::extended
