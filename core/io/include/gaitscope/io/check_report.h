#pragma once
/// @file check_report.h
/// The JSON object `gaitscope check --json` prints, built from the analysis library's metric
/// table: shared by the command, the Python module (`gaitscope.check`) and any other caller
/// that reports a check, so that every one of them prints the same keys and numbers.

#include <nlohmann/json.hpp>

#include "gaitscope/analysis/check.h"
#include "gaitscope/solver/gait_model.h"

namespace gaitscope::io {

/// check --json: passed, completed, error (the stop reason or null), solver, direction,
/// every non-realism metric of the metric table at its dotted path (integers as integers),
/// then `realism` (realismJson).
nlohmann::ordered_json checkReportJson(const solver::GaitModel& model,
                                       const analysis::CheckResult& result);

/// The `realism` object of check --json: reference_class, reference_class_chosen_by
/// ("speed" or "name"), every realism number of the metric table (null when not a number),
/// and max_gps_deg when a GPS limit was given. Null when the result has no realism.
nlohmann::ordered_json realismJson(const analysis::CheckResult& result);

} // namespace gaitscope::io
