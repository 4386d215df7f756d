#include "gaitscope/analysis/check.h"

#include <memory>
#include <stdexcept>
#include <type_traits>

#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace gaitscope::analysis {
namespace {

/// Converts to what `make` returns by calling it: constructing an object from this in place
/// (optional::emplace) makes the result there, with no move.
template <typename Make> struct InPlace {
  const Make& make;
  operator std::invoke_result_t<const Make&>() const { return make(); }
};

} // namespace

CheckResult checkWalk(const GaitModel& model, const CheckOptions& options) {
  if (options.preparedReference && options.reference &&
      options.reference != &options.preparedReference->normative()) {
    throw std::invalid_argument("checkWalk: the prepared reference is not prepared from the "
                                "normative reference given");
  }
  const NormativeReference* reference =
      options.preparedReference ? &options.preparedReference->normative() : options.reference;
  if (options.maxGpsDeg && !reference) {
    throw std::invalid_argument("checkWalk: a GPS limit needs a normative reference");
  }
  std::optional<RealismAccumulator> realism;
  if (reference) {
    if (!options.referenceClass.empty()) {
      chooseReferenceClass(*reference, 0.0, options.referenceClass); // throws if unknown
    }
    // Lent, not copied: the caller's reference outlives the walk (an empty owner).
    if (options.preparedReference) {
      realism.emplace(std::shared_ptr<const RealismReference>(std::shared_ptr<const void>(),
                                                              options.preparedReference));
    } else {
      realism.emplace(
          std::shared_ptr<const NormativeReference>(std::shared_ptr<const void>(), reference));
    }
  }
  CheckResult result;
  result.singularThreshold = model.singularThreshold();
  result.maxGpsDeg = options.maxGpsDeg;
  MetricsAccumulator accumulator(model);
  WalkSimulator simulator(model);
  // Every frame into each accumulator (a loop per set of accumulators: no test per frame).
  const auto walk = [&](auto&... accumulators) {
    (accumulators.add(simulator.current()), ...);
    try {
      while (!simulator.finished()) {
        const FrameData& frame = simulator.advance();
        (accumulators.add(frame), ...);
      }
    } catch (const ReachLostError& e) {
      result.stopReason = e.what();
    }
  };
  if (realism) {
    walk(accumulator, *realism);
  } else {
    walk(accumulator);
  }
  result.metrics = accumulator.result();
  if (realism) {
    // Built in place: emplace converts through the lambda's result (guaranteed elision),
    // instead of moving the report, its arrays included, into the optional.
    const auto report = [&] {
      return realism->report(result.metrics.speed, model.legLength(), options.referenceClass);
    };
    result.realism.emplace(InPlace<decltype(report)>{report});
  }
  return result;
}

RealismReport analyseWalkRealism(const GaitModel& model, const NormativeReference& reference,
                                 const std::string& referenceClass) {
  CheckOptions options;
  options.reference = &reference;
  options.referenceClass = referenceClass;
  return std::move(*checkWalk(model, options).realism);
}

} // namespace gaitscope::analysis
