#pragma once
/// @file check_report.h
/// `gaitscope check --json`, callable in process: the JSON object read from the metric table
/// (analysis/metric_table.h), shared by `check` and `report` (every number of the report
/// page carries its dotted path in this object).

#include <nlohmann/json.hpp>

#include "gaitscope/analysis/check.h"
#include "gaitscope/solver/gait_model.h"

namespace gaitscope::io {

/// check --json: passed, completed, error (the stop reason or null), solver, direction,
/// every Walk, Limit and Leg metric at its dotted path (counts as integers), then `realism`.
nlohmann::ordered_json checkJson(const solver::GaitModel& model,
                                 const analysis::CheckResult& result);

/// The `realism` object of check --json: reference_class, reference_class_chosen_by
/// ("speed" or "name"), every realism number of the metric table (null when not a number),
/// and max_gps_deg when a GPS limit was given. Null when the result has no realism.
nlohmann::ordered_json realismJson(const analysis::CheckResult& result);

} // namespace gaitscope::io
