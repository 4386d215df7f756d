#pragma once
// Private to the app: the realism flags shared by `check`, `fit`, `atlas`, `export` and
// `render` (--reference CLASS, --max-gps DEG) and the shipped normative data they need
// (io/reference_choice.h), with the library's errors named by their flags.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "gaitscope/analysis/normative.h"
#include "gaitscope/analysis/realism.h"
#include "gaitscope/solver/gait_model.h"

namespace gaitscope::app {

/// Adds `--reference CLASS` (empty: chosen by speed).
void addReferenceOption(CLI::App& command, std::string& referenceClass);

/// io::loadShippedReference: throws UsageError naming --reference (listing the classes) for
/// an unknown class, RuntimeFailure when the data cannot be read.
analysis::NormativeReference loadReference(const std::string& referenceClass);

/// io::chooseCheckReference, its errors as loadReference's; without data that is not
/// required, a warning on stderr (realism is then not reported).
std::optional<analysis::NormativeReference> referenceForCheck(const std::string& referenceClass,
                                                              bool gpsLimit);

/// analysis::analyseWalkRealism against the shipped data (the class named, or the nearest by
/// speed), for the normative chart. Throws like loadReference.
analysis::RealismReport analyseRealism(const solver::GaitModel& model,
                                       const std::string& referenceClass);

/// Checks a --max-gps value: a finite number ≥ 0 (degrees). Throws UsageError.
void checkMaxGps(double degrees);

} // namespace gaitscope::app
