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

/// Adds `--reference CLASS`; `referenceClass` stays empty when the flag is not given (the
/// class is then chosen by speed). An empty CLASS (`--reference ''`) is a FlagError.
void addReferenceOption(CLI::App& command, std::string& referenceClass);

/// Adds `--max-gps DEG` (the text as given; parseMaxGps reads it) with `help`.
void addMaxGpsOption(CLI::App& command, std::optional<std::string>& text, const std::string& help);

/// The value of --max-gps: a finite number ≥ 0 (degrees), none when not given. Throws
/// FlagError naming the text given (`--max-gps '1e400'`, `--max-gps ''`).
std::optional<double> parseMaxGps(const std::optional<std::string>& text);

/// io::loadShippedReference: throws FlagError naming --reference (listing the classes) for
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

} // namespace gaitscope::app
