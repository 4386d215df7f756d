#pragma once
/// @file check_report.h
/// What `gaitscope check` prints, callable in process: the text table and the JSON object,
/// both read from the metric table (analysis/metric_table.h): every number, its label, unit,
/// format and limit comes from there. `gaitscope report` prints every number of its page from
/// checkJson, with the number's dotted path as its data-key (core/report).

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "gaitscope/analysis/check.h"
#include "gaitscope/solver/gait_model.h"

namespace gaitscope::io {

/// How the text table words what only the caller knows.
struct CheckTableWording {
  /// How a reference class chosen by name was named, in the realism section's heading
  /// ("the \"free\" class of the normative data, named by --reference").
  std::string classNamedBy = "named by the caller";
};

/// check's text table: the solver and direction; the walk rows ("label  value unit"); the
/// per-leg rows (right, left, limit, PASS/FAIL for limited metrics); the realism section
/// when the result has one; the run's and the result's verdict with the limits.
void writeCheckTable(std::ostream& out, const solver::GaitModel& model,
                     const analysis::CheckResult& result, const CheckTableWording& wording = {});

/// check's realism section alone (a blank line, the heading, one row per realism number of
/// the metric table, the GPS limit when set). Nothing when the result has no realism.
void writeRealismSection(std::ostream& out, const analysis::CheckResult& result,
                         const CheckTableWording& wording = {});

/// check --json: passed, completed, error (the stop reason or null), solver, direction,
/// every Walk, Limit and Leg metric at its dotted path (counts as integers), then `realism`.
nlohmann::ordered_json checkJson(const solver::GaitModel& model,
                                 const analysis::CheckResult& result);

/// The `realism` object of check --json: reference_class, reference_class_chosen_by
/// ("speed" or "name"), every realism number of the metric table (null when not a number),
/// and max_gps_deg when a GPS limit was given. Null when the result has no realism.
nlohmann::ordered_json realismJson(const analysis::CheckResult& result);

} // namespace gaitscope::io
