// The NLopt search of `gaitscope fit`, on scaled keys: each key moves in units of its own
// typical step, so one simplex size suits every key.
#include "gaitscope/fit/fit_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>

#include <nlopt.hpp>

#include "gaitscope/fit/fit_error.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::fit {
namespace {

/// The first step of a key: a tenth of its starting value, or a hundredth of its range when
/// it starts at zero; never more than a quarter of the range.
double typicalStep(const FitKey& key, double start) {
  const double range = key.upper - key.lower;
  const double step = start != 0.0 ? 0.1 * std::abs(start) : 0.01 * range;
  return std::min(step, 0.25 * range);
}

/// A stage stops when its steps change no key by more than this many typical steps, or the
/// score by less than kScoreTolerance degrees.
constexpr double kKeyTolerance = 1e-4;
constexpr double kScoreToleranceDeg = 1e-6;
/// A stage restarts its optimiser until a restart lowers the score by less than this.
constexpr double kRestartGainDeg = 1e-4;

/// How far `speed` lies outside `band` (0 inside).
double outside(const SpeedBand& band, double speed) {
  return speed < band.lower ? band.lower - speed : speed >= band.upper ? speed - band.upper : 0.0;
}

/// Everything the objective needs, and the best point seen over all stages.
struct Search {
  const GaitParameters* start = nullptr;
  const std::vector<FitKey>* keys = nullptr;
  const NormativeReference* reference = nullptr;
  const FitSettings* settings = nullptr;
  std::vector<double> origin; ///< the start's key values
  std::vector<double> scale;  ///< their typical steps
  int evaluations = 0;
  int rejected = 0;
  bool cancelled = false; ///< settings->cancelled said so (NLopt's forced stop carries no type)
  double bestGps = 0.0;   ///< as check reports it
  GaitParameters best;
  WalkScore bestScore;
  // The stage running now.
  FitStage* stage = nullptr;
  std::size_t stageClass = 0;
  SpeedBand stageBand;

  GaitParameters at(const std::vector<double>& scaled) const {
    GaitParameters parameters = *start;
    for (std::size_t i = 0; i < keys->size(); ++i) {
      const FitKey& key = (*keys)[i];
      key.set(parameters, std::clamp(origin[i] + scale[i] * scaled[i], key.lower, key.upper));
    }
    return parameters;
  }

  double evaluate(const std::vector<double>& scaled) {
    const GaitParameters parameters = at(scaled);
    WalkScore score;
    try {
      if (settings->cancelled && settings->cancelled())
        throw WalkCancelled();
      score = scoreWalk(parameters, *reference, settings->referenceClass, settings->cancelled);
    } catch (const WalkCancelled&) {
      cancelled = true;
      throw nlopt::forced_stop();
    }
    ++evaluations;
    ++stage->evaluations;
    if (!score.usable()) {
      ++rejected;
      return kRejectedScoreDeg;
    }
    const double reported = score.realism.scores.gpsDeg;
    double objective = score.realism.gpsByClassDeg[stageClass];
    if (stage->withinSpeedBand) {
      objective += kSpeedBandPenaltyDeg * outside(stageBand, score.realism.dimensionlessSpeed);
      if (score.realism.referenceClass == stage->referenceClass && !(reported >= stage->bestGpsDeg))
        stage->bestGpsDeg = reported;
    } else if (!(reported >= stage->bestGpsDeg)) {
      stage->bestGpsDeg = reported;
    }
    if (reported < bestGps) {
      bestGps = reported;
      best = parameters;
      bestScore = std::move(score);
    }
    return objective;
  }
};

double objective(const std::vector<double>& scaled, std::vector<double>& /*gradient*/, void* data) {
  return static_cast<Search*>(data)->evaluate(scaled);
}

std::string describeStop(nlopt::result result, int budget) {
  switch (result) {
  case nlopt::MAXEVAL_REACHED:
    return "its share of the evaluations (" + std::to_string(budget) + ") is spent";
  case nlopt::XTOL_REACHED:
    return "converged: its last steps moved every key by less than 1e-4 of its first step";
  case nlopt::FTOL_REACHED:
    return "converged: its last steps changed the score by less than 1e-6 degrees";
  case nlopt::ROUNDOFF_LIMITED:
    return "converged as far as rounding allows";
  case nlopt::SUCCESS:
    return "the optimiser reports success";
  default:
    return "the optimiser stopped with code " + std::to_string(static_cast<int>(result));
  }
}

/// The stages' classes: the named one, or every class, the start's first, then by distance
/// of their mean speed from the start's.
std::vector<std::size_t> stageClasses(const NormativeReference& reference,
                                      const FitSettings& settings, double startSpeed) {
  std::vector<std::size_t> order;
  for (std::size_t c = 0; c < reference.classes.size(); ++c)
    if (settings.referenceClass.empty() || reference.classes[c].name == settings.referenceClass)
      order.push_back(c);
  const NormativeClass& own = nearestReferenceClass(reference, startSpeed);
  const auto rank = [&](std::size_t c) {
    const NormativeClass& cls = reference.classes[c];
    return &cls == &own ? -1.0 : std::abs(cls.dimensionlessSpeedMean - startSpeed);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return rank(a) < rank(b); });
  return order;
}

} // namespace

FitResult fitWalk(const GaitParameters& start, const std::vector<FitKey>& keys,
                  const NormativeReference& reference, const FitSettings& settings) {
  const auto began = std::chrono::steady_clock::now();
  if (settings.maxEvaluations < 1)
    throw FitError(FitError::Input::MaxEvaluations,
                   " " + std::to_string(settings.maxEvaluations) +
                       ": allowed: an integer ≥ 1 (walks run by the search)");
  FitResult result;
  result.start = start;
  result.before = scoreWalk(start, reference, settings.referenceClass, settings.cancelled);
  if (!result.before.passed)
    throw FitError(FitError::Input::Start,
                   "fit starts from a walk that passes check; this one does not: " +
                       result.before.problem);
  if (!result.before.realism.complete())
    throw FitError(FitError::Input::Start,
                   "fit needs at least one complete stride of each leg to score the walk (" +
                       std::to_string(result.before.realism.strides(Side::Right)) + " right, " +
                       std::to_string(result.before.realism.strides(Side::Left)) +
                       " left); set cycles to 2 or more");

  Search search;
  search.start = &start;
  search.keys = &keys;
  search.reference = &reference;
  search.settings = &settings;
  search.evaluations = 1;
  search.bestGps = result.before.realism.scores.gpsDeg;
  search.best = start;
  search.bestScore = result.before;
  const std::size_t n = keys.size();
  std::vector<double> lower(n), upper(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double value = keys[i].get(start);
    search.origin.push_back(value);
    search.scale.push_back(typicalStep(keys[i], value));
    lower[i] = (keys[i].lower - value) / search.scale[i];
    upper[i] = (keys[i].upper - value) / search.scale[i];
  }

  const std::vector<std::size_t> classes =
      stageClasses(reference, settings, result.before.realism.dimensionlessSpeed);
  result.stages.resize(classes.size());
  result.algorithm = "NLopt LN_SBPLX (Subplex, derivative-free)";
  nlopt::srand(20030101); // SBPLX is not stochastic; fixed anyway
  for (std::size_t s = 0; s < classes.size(); ++s) {
    const int budget =
        (settings.maxEvaluations - search.evaluations) / static_cast<int>(classes.size() - s);
    FitStage& stage = result.stages[s];
    const NormativeClass& cls = reference.classes[classes[s]];
    stage.referenceClass = cls.name;
    stage.withinSpeedBand = settings.referenceClass.empty();
    if (budget < 1) {
      stage.stopReason = "not run: no evaluations left";
      continue;
    }
    search.stage = &stage;
    search.stageClass = classes[s];
    search.stageBand = referenceSpeedBand(reference, cls);

    // A simplex method can stop on a collapsed simplex short of the minimum: restart it
    // from where it stopped, with a fresh simplex, until a restart gains almost nothing.
    std::vector<double> x(n, 0.0);
    double stageValue = std::numeric_limits<double>::infinity();
    const int stageEnd = search.evaluations + budget;
    while (true) {
      const int left = stageEnd - search.evaluations;
      if (left < 1)
        break;
      nlopt::opt optimiser(nlopt::LN_SBPLX, static_cast<unsigned>(n));
      optimiser.set_lower_bounds(lower);
      optimiser.set_upper_bounds(upper);
      optimiser.set_min_objective(objective, &search);
      optimiser.set_initial_step(1.0);
      optimiser.set_xtol_abs(kKeyTolerance);
      optimiser.set_ftol_abs(kScoreToleranceDeg);
      optimiser.set_maxeval(left);
      double value = 0.0;
      nlopt::result stop = nlopt::FAILURE;
      try {
        stop = optimiser.optimize(x, value);
        stage.stopReason = describeStop(stop, budget);
      } catch (const nlopt::roundoff_limited&) {
        stop = nlopt::ROUNDOFF_LIMITED;
        value = optimiser.last_optimum_value();
        stage.stopReason = describeStop(stop, budget);
      } catch (const std::exception& e) {
        if (search.cancelled)
          throw WalkCancelled();
        stage.stopReason = std::string("the optimiser failed: ") + e.what();
        break;
      }
      if (search.cancelled) // a forced stop returned rather than thrown
        throw WalkCancelled();
      ++stage.runs;
      const bool gained = value < stageValue - kRestartGainDeg;
      stageValue = std::min(stageValue, value);
      if (stop == nlopt::MAXEVAL_REACHED)
        break;
      if (!gained && stage.runs > 1) {
        stage.stopReason = "converged: a restart from its best point gained less than 1e-4 degrees";
        break;
      }
    }
  }
  result.best = search.best;
  result.after = search.bestScore;
  result.evaluations = search.evaluations;
  result.rejected = search.rejected;
  result.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return result;
}

} // namespace gaitscope::fit
