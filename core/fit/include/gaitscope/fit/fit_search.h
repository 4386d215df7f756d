#pragma once
// Private to the app: the search behind `gaitscope fit`. A derivative-free optimiser (NLopt)
// minimises the sagittal Gait Profile Score over a few configuration keys, each within its
// allowed range; a point that is infeasible or fails check's limits is rejected with a
// penalty, never run further. Deterministic: the same input gives the same evaluations.

#include <string>
#include <vector>

#include "gaitscope/analysis/normative.h"
#include "gaitscope/fit/fit_keys.h"
#include "gaitscope/fit/walk_score.h"
#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/walk.h"

namespace gaitscope::fit {

/// How the search runs.
struct FitSettings {
  std::string referenceClass; ///< empty: the class nearest to each walk's speed, as check does
  int maxEvaluations = 20000; ///< walks run at most (the start included)
  /// Polled before every walk of the search and inside it (checkWalk): true stops the search
  /// with solver::WalkCancelled. Empty: never cancelled.
  solver::CancelHook cancelled;
};

/// One local search of the fit: against one reference class.
struct FitStage {
  std::string referenceClass;
  /// True when the class is chosen by speed: the stage also steers the walk's dimensionless
  /// speed into the class's band, so that check compares it with this class.
  bool withinSpeedBand = false;
  int evaluations = 0;
  int runs = 0;                                ///< optimiser runs (the first, then restarts)
  double bestGpsDeg = analysis::kNotAvailable; ///< best GPS check reports among the stage's points
  std::string stopReason;                      ///< why its last run stopped, in words
};

/// What the search found.
struct FitResult {
  params::GaitParameters start;
  params::GaitParameters best; ///< the best passing point seen (= start when nothing beat it)
  WalkScore before;
  WalkScore after;
  int evaluations = 0; ///< walks run, the start included
  int rejected = 0;    ///< of them infeasible or failing check
  std::string algorithm;
  std::vector<FitStage> stages; ///< in the order they ran
  double wallSeconds = 0.0;
};

/// The score a rejected point gets, degrees: above any GPS a passing walk can have.
inline constexpr double kRejectedScoreDeg = 1000.0;
/// Outside a stage's speed band, degrees added per unit of dimensionless speed outside it
/// (0.01 outside costs 1°): steers the walk into the band without a jump at its edge.
inline constexpr double kSpeedBandPenaltyDeg = 100.0;

/// Minimises the sagittal GPS of `start` over `keys`, as check reports it. With a named
/// class, one local search against it. With the class chosen by speed, the score jumps where
/// the walk's speed crosses from one class to the next, so a single local search stays in
/// the start's class: one local search per class instead (the start's class first, then by
/// distance of speed), each against its class inside its speed band, all from the start.
/// The result is the best point of all stages. Throws FitError when the start itself
/// cannot be scored (it fails check, or has no complete stride of each leg), and
/// solver::WalkCancelled when settings.cancelled says so.
FitResult fitWalk(const params::GaitParameters& start, const std::vector<FitKey>& keys,
                  const analysis::NormativeReference& reference, const FitSettings& settings);

} // namespace gaitscope::fit
