#pragma once
// Private to the app: the realism flags shared by `check` and `fit` (--reference CLASS,
// --max-gps DEG), the shipped normative data they need, and check's realism section.

#include <optional>
#include <ostream>
#include <span>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "gaitscope/analysis/check.h"
#include "gaitscope/analysis/normative.h"
#include "gaitscope/analysis/realism.h"

namespace gaitscope::app {

/// Adds `--reference CLASS`; `referenceClass` stays empty when the flag is not given (the
/// class is then chosen by speed). An empty CLASS (`--reference ''`) is a FlagError.
void addReferenceOption(CLI::App& command, std::string& referenceClass);

/// Adds `--max-gps DEG` (the text as given; parseMaxGps reads it) with `help`.
void addMaxGpsOption(CLI::App& command, std::optional<std::string>& text, const std::string& help);

/// The value of --max-gps: a finite number ≥ 0 (degrees), none when not given. Throws
/// FlagError naming the text given (`--max-gps '1e400'`, `--max-gps ''`).
std::optional<double> parseMaxGps(const std::optional<std::string>& text);

/// The shipped normative data (data/normative/), with `referenceClass` checked against its
/// classes. Throws UsageError listing the classes for an unknown class, RuntimeFailure when
/// the data cannot be read.
analysis::NormativeReference loadReference(const std::string& referenceClass);

/// The normative data `check` (and every atlas cell) scores against: loadReference when a
/// class or a GPS limit is asked for; otherwise the shipped data when it can be read, else
/// nothing, with a warning on stderr (realism is then not reported).
std::optional<analysis::NormativeReference> referenceForCheck(const std::string& referenceClass,
                                                              bool gpsLimit);

/// The realism analysis of the whole walk against the shipped data (the class named, or the
/// nearest by speed), streamed as check runs it (constant memory), for the normative chart.
/// Throws like loadReference.
analysis::RealismReport analyseRealism(const solver::GaitModel& model,
                                       const std::string& referenceClass);

/// check's realism section: the class, then every realism number of the metric table, and
/// the GPS limit when set. Nothing when the result has no realism.
void printRealismSection(std::ostream& out, const analysis::CheckResult& result);

/// The `realism` object of check --json: reference_class, reference_class_chosen_by
/// ("speed" or "name"), every realism number of the metric table (null when not a number),
/// and max_gps_deg when a GPS limit was given. Null when the result has no realism.
nlohmann::ordered_json realismJson(const analysis::CheckResult& result);

} // namespace gaitscope::app
