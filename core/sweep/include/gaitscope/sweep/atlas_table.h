#pragma once
/// @file atlas_table.h
/// A computed atlas in memory (as read back from its folder): the grid, the numeric
/// columns per cell and the problem texts, with the questions the atlas views ask of it:
/// which metric to show, which slice of a 3-D atlas, which cell lies where.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gaitscope/sweep/atlas.h"
#include "gaitscope/sweep/atlas_cell.h"

namespace gaitscope::sweep {

/// Every cell's values and texts on its grid.
struct AtlasTable {
  AtlasGrid grid;
  std::vector<AtlasColumn> columns; ///< numeric columns (flags, then metrics), file order
  std::vector<double> values;       ///< cellCount × columns.size(), cell-major
  std::vector<AtlasCellText> texts; ///< per cell

  double value(std::int64_t cell, std::size_t column) const {
    return values[static_cast<std::size_t>(cell) * columns.size() + column];
  }
  /// Column index by name, or nullopt.
  std::optional<std::size_t> column(std::string_view name) const;
  bool feasible(std::int64_t cell) const;
  bool completed(std::int64_t cell) const;
  bool passed(std::int64_t cell) const;
};

/// The configuration an atlas view marks (and the viewer starts from): `given`, the
/// caller's own configuration, when there is one, else the atlas's base configuration.
params::GaitParameters markedParameters(const AtlasTable& table,
                                        const std::optional<params::GaitParameters>& given);

/// The metric shown by default: the larger of the two legs' singular time per cycle.
inline constexpr std::string_view kDefaultAtlasMetric = "legs.max.singular_time_per_cycle_s";

/// A quantity an atlas view can colour cells by: a numeric column, or `legs.max.<name>`,
/// the larger of `legs.right.<name>` and `legs.left.<name>`.
struct AtlasMetric {
  std::string name;
  std::string unit;
  /// In words, for titles (metricWords; "…, max of both legs" for legs.max.*, the flags as
  /// "feasible (1 = yes)"); the dotted name is `name`.
  std::string words;
  std::vector<std::size_t> columns; ///< one column, or the two legs' columns
  /// NaN where the value does not exist.
  double value(const AtlasTable& table, std::int64_t cell) const;
};

/// Every name findAtlasMetric accepts for `table`: its numeric columns, then the legs.max.*.
std::vector<std::string> atlasMetricNames(const AtlasTable& table);
/// The metric called `name`; throws AtlasUsageError (Input::Metric, naming it) listing the
/// available names otherwise.
AtlasMetric findAtlasMetric(const AtlasTable& table, std::string_view name);

/// Indices along the keys beyond the two an atlas view shows (the 3rd to the 6th swept key;
/// 0 for keys not swept): which 2-D slice of the atlas is shown.
using AtlasSlice = std::array<int, kMaxSweepAxes - 2>;

/// One slice text `KEY=VALUE`: the axis of KEY (a swept key beyond the first two) and the
/// index of the grid value nearest to VALUE, which must lie within half a step of the key's
/// range.
struct AtlasSliceChoice {
  int axis = 2;
  int index = 0;
};
/// Throws AtlasUsageError (Input::Slice, naming the text) when the atlas has no key beyond
/// the first two, KEY is not one of them, or VALUE is not a number in range.
AtlasSliceChoice parseAtlasSlice(const AtlasGrid& grid, std::string_view text);
/// `start` with the choices of every slice text applied; throws as parseAtlasSlice and
/// when two texts name the same key.
AtlasSlice applyAtlasSlices(const AtlasGrid& grid, std::span<const std::string> texts,
                            AtlasSlice start);
/// The slice holding `parameters` (per key, the nearest index, clamped).
AtlasSlice atlasSliceOf(const AtlasGrid& grid, const params::GaitParameters& parameters);

/// "words (unit)", or the words alone for a metric without a unit.
std::string atlasMetricTitle(const AtlasMetric& metric);

/// The colour scale of a metric whose finite values over the atlas run from `lowest` to
/// `highest` (the atlas views and open_in_paraview.py): that range; for one value, a little
/// either side of it (±5 %; from 0 to 1 for 0, so that a value ≥ 0 stays on a scale ≥ 0);
/// 0 to 1 when there is no finite value (lowest > highest).
std::array<double, 2> atlasColourRange(double lowest, double highest);

/// Which of an axis's `count` values to label when at most `maxLabels` fit: indices 0, k,
/// 2k, … with the smallest step k that keeps them within `maxLabels`, preferring (within
/// twice that) a k that also reaches the last value. Every label is then a value of the
/// grid, at a cell's centre. All of them when they fit; {0} for a single value.
std::vector<int> atlasLabelIndices(int count, int maxLabels);

/// The decimals an atlas view's axis labels `axis`'s values with: the fewest (0 to 15) that
/// keep the values within a tenth of a cell of their labels (checked on the first 200 and a
/// spread of 200: the rounding errors of evenly spaced values repeat), so that 0.25 stays
/// 0.25 and steps of 20/39 degrees read 38.5, not 38.46153846153846.
int atlasAxisDecimals(const SweepAxis& axis);
/// Value `index` of `axis` rounded to `decimals` (atlasAxisDecimals), trailing zeros dropped.
std::string atlasAxisLabel(const SweepAxis& axis, int index, int decimals);

/// A few lines about one cell, for hovering it in the viewer: its swept values with units,
/// the verdicts (feasible, completed, passed) with the problem, and `metric`'s value (in
/// words, then its dotted name).
std::string describeAtlasCell(const AtlasTable& table, std::int64_t cell,
                              const AtlasMetric& metric);

/// Where `parameters` lie on the grid, as fractional per-axis indices (0 … count − 1 inside
/// the atlas; may lie outside). Axes not swept are 0.
std::array<double, kMaxSweepAxes> gridPositionOf(const AtlasGrid& grid,
                                                 const params::GaitParameters& parameters);

} // namespace gaitscope::sweep
