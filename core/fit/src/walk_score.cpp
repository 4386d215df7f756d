// One parameter set through validation and check (metrics and realism in one stream).
#include "gaitscope/fit/walk_score.h"

#include "gaitscope/analysis/check.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::fit {

WalkScore scoreWalk(const GaitParameters& parameters, const NormativeReference& reference,
                    std::string_view referenceClass, const CancelHook& cancelled) {
  WalkScore score;
  if (const auto issues = validateParameters(parameters); !issues.empty()) {
    score.problem = issues.front().message();
    return score;
  }
  score.feasible = true;
  CheckOptions options;
  options.reference = &reference;
  options.referenceClass = std::string(referenceClass);
  options.cancelled = cancelled;
  CheckResult result = checkWalk(GaitModel(parameters), options);
  score.passed = result.passed();
  if (result.stopReason)
    score.problem = *result.stopReason;
  else if (!score.passed)
    score.problem = "the walk misses check's limits (stance slip, ground penetration or landing "
                    "float above 1e-06 m)";
  score.realism = std::move(*result.realism);
  return score;
}

} // namespace gaitscope::fit
