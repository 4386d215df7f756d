#pragma once
/// @file fit_report.h
/// The before/after report of a fit (what `gaitscope fit` prints on standard output): each
/// searched key's start and fitted value, the reference class, every realism number of
/// realismScalars() before and after, the search's stages and the GPS gain.

#include <ostream>
#include <string>
#include <vector>

#include "gaitscope/fit/fit_keys.h"
#include "gaitscope/fit/fit_search.h"

namespace gaitscope::fit {

/// Writes the report of `fit` over `keys` (the keys it searched, in their order) to `out`.
/// `referenceClass` is FitSettings::referenceClass (empty: each walk's class by speed).
/// Numbers: keys with %.6g, realism numbers with %.4g ("n/a" when not available), GPS with
/// %.3f degrees.
void writeFitReport(std::ostream& out, const FitResult& fit, const std::vector<FitKey>& keys,
                    const std::string& referenceClass);

} // namespace gaitscope::fit
