#pragma once
// Private to the app: one parameter set scored as `check` sees it (checkWalk with realism):
// feasible, passing check's limits, and its sagittal scores. `fit` calls it for every point
// of its search; it never throws for a walk that is merely bad.

#include <string>
#include <string_view>

#include "gaitscope/analysis/normative.h"
#include "gaitscope/analysis/realism.h"
#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/walk.h"

namespace gaitscope::fit {

/// The verdict and the scores of one parameter set.
struct WalkScore {
  bool feasible = false;           ///< validation accepted the parameters
  bool passed = false;             ///< the walk ran to its end and meets check's limits
  std::string problem;             ///< why not, when !passed (the first issue, or the stop reason)
  analysis::RealismReport realism; ///< of the frames computed (meaningful when passed)

  /// True when check passes and every score is a number.
  bool usable() const { return passed && realism.complete(); }
};

/// Validates `parameters`, runs the walk and scores it against `reference` (the class named
/// `referenceClass`, or the one nearest to the walk's speed when empty). Throws only
/// UnknownReferenceClassError for an unknown class name, and solver::WalkCancelled when
/// `cancelled` (polled as checkWalk polls it) says so.
WalkScore scoreWalk(const params::GaitParameters& parameters,
                    const analysis::NormativeReference& reference, std::string_view referenceClass,
                    const solver::CancelHook& cancelled = {});

} // namespace gaitscope::fit
