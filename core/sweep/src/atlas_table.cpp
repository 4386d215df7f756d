// Questions the atlas views ask of a computed atlas: metrics, slices, positions.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "gaitscope/analysis/metric_table.h"
#include "gaitscope/sweep/atlas_table.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::sweep {
namespace {

constexpr std::string_view kLegsMax = "legs.max.";
constexpr std::string_view kLegRight = "legs.right.";
constexpr std::string_view kLegLeft = "legs.left.";

/// " 'text'": a value as the start of an AtlasUsageError's detail.
std::string quotedValue(std::string_view text) {
  return " '" + std::string(text) + "'";
}

std::string keyList(const AtlasGrid& grid) {
  std::string list;
  for (const SweepAxis& axis : grid.axes())
    list += (list.empty() ? "" : ", ") + axis.key;
  return list;
}

} // namespace

std::optional<std::size_t> AtlasTable::column(std::string_view name) const {
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].name == name)
      return c;
  return std::nullopt;
}

bool AtlasTable::feasible(std::int64_t cell) const {
  return value(cell, kFeasibleColumn) != 0.0;
}
bool AtlasTable::completed(std::int64_t cell) const {
  return value(cell, kCompletedColumn) != 0.0;
}
bool AtlasTable::passed(std::int64_t cell) const {
  return value(cell, kPassedColumn) != 0.0;
}

double AtlasMetric::value(const AtlasTable& table, std::int64_t cell) const {
  double result = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t column : columns) {
    const double v = table.value(cell, column);
    if (std::isnan(v))
      return v; // a leg without the number: the maximum does not exist either
    result = std::isnan(result) ? v : std::max(result, v);
  }
  return result;
}

std::vector<std::string> atlasMetricNames(const AtlasTable& table) {
  std::vector<std::string> names;
  for (const AtlasColumn& column : table.columns)
    names.push_back(column.name);
  for (const AtlasColumn& column : table.columns) {
    const std::string_view name = column.name;
    if (!name.starts_with(kLegRight))
      continue;
    const std::string rest(name.substr(kLegRight.size()));
    if (table.column(std::string(kLegLeft) + rest))
      names.push_back(std::string(kLegsMax) + rest);
  }
  return names;
}

GaitParameters markedParameters(const AtlasTable& table,
                                const std::optional<GaitParameters>& given) {
  return given.value_or(table.grid.base());
}

AtlasMetric findAtlasMetric(const AtlasTable& table, std::string_view name) {
  if (const auto column = table.column(name)) {
    std::string words = metricWords(name);
    if (words.empty()) // a flag column
      words = std::string(name) + " (1 = yes)";
    return {std::string(name), table.columns[*column].unit, words, {*column}};
  }
  if (name.starts_with(kLegsMax)) {
    const std::string rest(name.substr(kLegsMax.size()));
    const auto right = table.column(std::string(kLegRight) + rest);
    const auto left = table.column(std::string(kLegLeft) + rest);
    if (right && left) {
      std::string words = metricWords(std::string(kLegRight) + rest);
      words = words.substr(0, words.rfind(", right leg")) + ", max of both legs";
      return {std::string(name), table.columns[*right].unit, words, {*right, *left}};
    }
  }
  std::string names;
  for (const std::string& known : atlasMetricNames(table))
    names += (names.empty() ? "" : ", ") + known;
  throw AtlasUsageError(AtlasUsageError::Input::Metric,
                        quotedValue(name) + ": not a metric of this atlas; available: " + names);
}

std::string atlasMetricTitle(const AtlasMetric& metric) {
  return metric.unit.empty() ? metric.words : metric.words + " (" + metric.unit + ")";
}

std::array<double, 2> atlasColourRange(double lowest, double highest) {
  constexpr double kFlatRangeShare = 0.05;
  if (!(lowest <= highest))
    return {0.0, 1.0};
  if (lowest < highest)
    return {lowest, highest};
  if (lowest == 0.0)
    return {0.0, 1.0};
  const double pad = kFlatRangeShare * std::abs(lowest);
  return {lowest - pad, lowest + pad};
}

namespace {

std::string rounded(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string out(text);
  if (out.find('.') != std::string::npos) {
    out.erase(out.find_last_not_of('0') + 1);
    if (out.back() == '.')
      out.pop_back();
  }
  return out == "-0" ? "0" : out;
}

} // namespace

int atlasAxisDecimals(const SweepAxis& axis) {
  constexpr int kMostDecimals = 15;
  constexpr int kChecked = 200; // the first values and a spread of them: the rounding errors
                                // of evenly spaced values repeat
  const double tolerance = 0.1 * axis.step();
  std::vector<int> checked = atlasLabelIndices(axis.count, kChecked);
  for (int i = 0; i < std::min(axis.count, kChecked); ++i)
    checked.push_back(i);
  checked.push_back(axis.count - 1);
  for (int decimals = 0; decimals < kMostDecimals; ++decimals) {
    bool close = true;
    for (std::size_t k = 0; k < checked.size() && close; ++k) {
      const double value = axis.value(checked[k]);
      close = std::abs(std::strtod(rounded(value, decimals).c_str(), nullptr) - value) <= tolerance;
    }
    if (close)
      return decimals;
  }
  return kMostDecimals;
}

std::string atlasAxisLabel(const SweepAxis& axis, int index, int decimals) {
  return rounded(axis.value(index), decimals);
}

std::vector<int> atlasLabelIndices(int count, int maxLabels) {
  std::vector<int> indices;
  if (count <= 0)
    return indices;
  maxLabels = std::max(1, maxLabels);
  int step = 1;
  if (count > maxLabels) {
    // The smallest step with at most maxLabels labels: ceil((count - 1) / (maxLabels - 1)),
    // or the whole range with one label.
    step = maxLabels > 1 ? (count - 1 + maxLabels - 2) / (maxLabels - 1) : count;
    for (int k = step; k <= 2 * step && k < count; ++k)
      if ((count - 1) % k == 0) { // the last value labelled too
        step = k;
        break;
      }
  }
  for (int i = 0; i < count; i += step)
    indices.push_back(i);
  return indices;
}

AtlasSliceChoice parseAtlasSlice(const AtlasGrid& grid, std::string_view text) {
  const auto& axes = grid.axes();
  if (axes.size() < 3)
    throw AtlasUsageError(AtlasUsageError::Input::Slice,
                          quotedValue(text) + ": this atlas sweeps " + std::to_string(axes.size()) +
                              " key" + (axes.size() == 1 ? "" : "s") + " (" + keyList(grid) +
                              "); " + AtlasUsageError::kInputName +
                              " picks a value of the third swept key of a 3-D atlas");
  const auto equals = text.find('=');
  const std::string_view key = text.substr(0, equals == std::string_view::npos ? 0 : equals);
  std::size_t axis = 2;
  while (axis < axes.size() && axes[axis].key != key)
    ++axis;
  const auto allowedFor = [&](const SweepAxis& a) {
    return a.key + "=VALUE with VALUE from " + formatAtlasNumber(a.minimum) + " to " +
           formatAtlasNumber(a.maximum) + " (" + std::to_string(a.count) + " values)";
  };
  if (equals == std::string_view::npos || axis == axes.size()) {
    std::string allowed;
    for (std::size_t a = 2; a < axes.size(); ++a)
      allowed += (allowed.empty() ? "" : ", or ") + allowedFor(axes[a]);
    // A 3-D atlas words it as before 4-6 keys: its one key beyond the first two is the third.
    throw AtlasUsageError(
        AtlasUsageError::Input::Slice,
        quotedValue(text) + ": expected KEY=VALUE for " +
            (axes.size() == 3 ? "the third swept key" : "a swept key beyond the first two") +
            "; allowed: " + allowed);
  }
  const SweepAxis& swept = axes[axis];
  std::string_view valueText = text.substr(equals + 1);
  if (!valueText.empty() && valueText.front() == '+')
    valueText.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] =
      std::from_chars(valueText.data(), valueText.data() + valueText.size(), value);
  const double step = swept.step();
  if (valueText.empty() || error != std::errc() || end != valueText.data() + valueText.size() ||
      !std::isfinite(value) || value < swept.minimum - 0.5 * step ||
      value > swept.maximum + 0.5 * step)
    throw AtlasUsageError(AtlasUsageError::Input::Slice,
                          quotedValue(text) + ": allowed: " + allowedFor(swept));
  const long index = std::lround((value - swept.minimum) / step);
  return {static_cast<int>(axis), static_cast<int>(std::clamp<long>(index, 0, swept.count - 1))};
}

AtlasSlice applyAtlasSlices(const AtlasGrid& grid, std::span<const std::string> texts,
                            AtlasSlice start) {
  std::array<bool, kMaxSweepAxes> named{};
  for (const std::string& text : texts) {
    const AtlasSliceChoice choice = parseAtlasSlice(grid, text);
    if (named[static_cast<std::size_t>(choice.axis)])
      throw AtlasUsageError(AtlasUsageError::Input::Slice,
                            quotedValue(text) + ": key \"" +
                                grid.axes()[static_cast<std::size_t>(choice.axis)].key +
                                "\" is already given by an earlier " + AtlasUsageError::kInputName +
                                "; allowed: each key once");
    named[static_cast<std::size_t>(choice.axis)] = true;
    start[static_cast<std::size_t>(choice.axis - 2)] = choice.index;
  }
  return start;
}

AtlasSlice atlasSliceOf(const AtlasGrid& grid, const GaitParameters& parameters) {
  AtlasSlice slice{};
  const auto position = gridPositionOf(grid, parameters);
  for (std::size_t a = 2; a < grid.axes().size(); ++a)
    slice[a - 2] =
        static_cast<int>(std::clamp<long>(std::lround(position[a]), 0, grid.axes()[a].count - 1));
  return slice;
}

std::string describeAtlasCell(const AtlasTable& table, std::int64_t cell,
                              const AtlasMetric& metric) {
  const auto indices = table.grid.indicesOf(cell);
  std::string text = "atlas cell " + std::to_string(cell) + ":";
  for (std::size_t a = 0; a < table.grid.axes().size(); ++a) {
    const SweepAxis& axis = table.grid.axes()[a];
    text += (a == 0 ? " " : ", ") + axis.key + " = " + formatAtlasNumber(axis.value(indices[a]));
    if (!axis.unit.empty())
      text += " " + axis.unit;
  }
  const std::string& problem = table.texts[static_cast<std::size_t>(cell)].problem;
  if (!table.feasible(cell))
    text += "\ninfeasible: " + problem;
  else if (!table.completed(cell))
    text += "\nfeasible, the walk did not complete: " + problem;
  else if (!table.passed(cell))
    text += "\nfeasible, completed, check fails: " + problem;
  else
    text += "\nfeasible, completed, check passes";
  const double value = metric.value(table, cell);
  char number[32];
  std::snprintf(number, sizeof number, "%.4g", value);
  text += "\n" + metric.words + " = " + (std::isnan(value) ? std::string("(none)") : number) +
          (metric.unit.empty() || std::isnan(value) ? "" : " " + metric.unit) + " (" + metric.name +
          ")";
  return text;
}

std::array<double, kMaxSweepAxes> gridPositionOf(const AtlasGrid& grid,
                                                 const GaitParameters& parameters) {
  std::array<double, kMaxSweepAxes> position{};
  for (std::size_t a = 0; a < grid.axes().size(); ++a) {
    const SweepAxis& axis = grid.axes()[a];
    const double value = sweptValueOf(parameters, axis.key);
    if (axis.count > 1)
      position[a] = (value - axis.minimum) / axis.step();
    else
      position[a] = value == axis.minimum ? 0.0 : (value < axis.minimum ? -1.0 : 1.0);
  }
  return position;
}

} // namespace gaitscope::sweep
