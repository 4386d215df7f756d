#pragma once
/// @file atlas_cell.h
/// What one atlas cell is: exactly what `gaitscope check` runs for that parameter set
/// (validation, the whole walk, the metrics), reduced to the atlas's columns, and the text
/// of its atlas.csv row.
///
/// Columns of atlas.csv: the swept keys (in --sweep order), then `feasible`, `completed`,
/// `passed`, `problem_key`, `problem`, then every number of `check --json` by its dotted
/// path. "Values" below are the numeric columns after the swept keys: the three flags, then
/// the metrics (atlasValueColumns()); they are also the point arrays of atlas.vti.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gaitscope/analysis/check.h"
#include "gaitscope/params/parameters.h"
#include "gaitscope/sweep/atlas.h"

namespace gaitscope::sweep {

/// One numeric column of an atlas.
struct AtlasColumn {
  std::string name; ///< "feasible", "completed", "passed", or a metric's dotted path
  std::string unit; ///< the metric's unit ("m", "s"); empty for flags and counts
};

/// The numeric columns, in file order: the flags, then every metric of check.
std::span<const AtlasColumn> atlasValueColumns();
inline constexpr int kFeasibleColumn = 0, kCompletedColumn = 1, kPassedColumn = 2;
inline constexpr int kFirstMetricColumn = 3;

/// The text columns of one cell.
struct AtlasCellText {
  std::string problemKey; ///< the configuration key of the first problem, "" if none
  std::string problem;    ///< the first problem in words, "" when the cell passed
};

/// Evaluates one parameter set as `check` does, with check's `options` (the normative
/// reference of the realism numbers, a GPS limit). Writes atlasValueColumns().size() values
/// into `values`: the flags as 1/0, the metrics of a completed walk, NaN for metrics that do
/// not exist (the parameters are infeasible, the walk did not complete, no realism).
AtlasCellText evaluateAtlasCell(const params::GaitParameters& parameters, std::span<double> values,
                                const analysis::CheckOptions& options = {});

/// The names of atlasValueColumns() in atlas.csv and in Python's atlas of `grid`: each
/// column's own name, or `check.<name>` when a swept key has that name (`cycles`,
/// `singular_threshold`: check's echo of the walk's configuration), so that no two columns
/// of the table share a name.
std::vector<std::string> atlasValueColumnNames(const AtlasGrid& grid);

/// The header of atlas.csv, without the line end: the swept keys, then
/// atlasValueColumnNames() with problem_key and problem after the verdicts.
std::string atlasCsvHeader(const AtlasGrid& grid);
/// Appends the row of `cell` with its values and text, and a line end, to `out`. Numbers are
/// the shortest text that reads back to the same double ('.' as decimal point in every
/// locale), flags 1/0, NaN as an empty field; text fields are quoted as RFC 4180 needs.
void appendAtlasCsvRow(std::string& out, const AtlasGrid& grid, std::int64_t cell,
                       std::span<const double> values, const AtlasCellText& text);

/// Shortest round-trip text of a double, locale-independent; "" for NaN.
std::string formatAtlasNumber(double value);

} // namespace gaitscope::sweep
