// One atlas cell: what `check` runs, reduced to the atlas's columns, and its CSV row.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "gaitscope/analysis/check.h"
#include "gaitscope/analysis/metric_table.h"
#include "gaitscope/sweep/atlas_cell.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::sweep {
namespace {

std::vector<AtlasColumn> makeColumns() {
  std::vector<AtlasColumn> columns = {{"feasible", ""}, {"completed", ""}, {"passed", ""}};
  for (const Metric& metric : checkMetrics())
    columns.push_back({metric.path, std::string(metric.unit)});
  return columns;
}

/// The first limit a completed walk misses, in words (check's verdict is FAIL).
std::string firstMissedLimit(const CheckResult& result) {
  for (const Metric& metric : checkMetrics()) {
    if (metric.group != MetricGroup::Leg || !metric.limit)
      continue;
    const double value = metric.value(result);
    if (!(value <= *metric.limit))
      return metric.path + " = " + formatAtlasNumber(value) + " " + std::string(metric.unit) +
             ": above the limit " + formatAtlasNumber(*metric.limit) + " " +
             std::string(metric.unit);
  }
  if (!result.meetsGpsLimit()) {
    const double gps = result.realism ? result.realism->scores.gpsDeg : std::nan("");
    return "realism.gps_sagittal_deg = " +
           (std::isnan(gps) ? std::string("(none)") : formatAtlasNumber(gps) + " deg") +
           ": above the limit --max-gps " + formatAtlasNumber(*result.maxGpsDeg) + " deg";
  }
  return "the walk misses check's limits";
}

void appendField(std::string& out, std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
    out += text;
    return;
  }
  out += '"';
  for (char c : text) {
    if (c == '"')
      out += '"';
    out += c;
  }
  out += '"';
}

void appendNumber(std::string& out, double value) {
  if (std::isnan(value))
    return;
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

} // namespace

std::span<const AtlasColumn> atlasValueColumns() {
  static const std::vector<AtlasColumn> columns = makeColumns();
  return columns;
}

AtlasCellText evaluateAtlasCell(const GaitParameters& parameters, std::span<double> values,
                                const CheckOptions& options) {
  if (values.size() != atlasValueColumns().size())
    throw std::invalid_argument("evaluateAtlasCell: values has " + std::to_string(values.size()) +
                                " entries, the atlas has " +
                                std::to_string(atlasValueColumns().size()) + " columns");
  for (double& value : values)
    value = std::numeric_limits<double>::quiet_NaN();
  values[kFeasibleColumn] = values[kCompletedColumn] = values[kPassedColumn] = 0.0;
  AtlasCellText text;
  std::optional<GaitModel> model;
  try {
    model.emplace(parameters);
  } catch (const ParameterError& error) {
    const ParameterIssue& first = error.issues().front();
    text.problemKey = first.field;
    text.problem = first.message();
    return text;
  }
  values[kFeasibleColumn] = 1.0;
  const CheckResult result = checkWalk(*model, options);
  values[kCompletedColumn] = result.completed() ? 1.0 : 0.0;
  values[kPassedColumn] = result.passed() ? 1.0 : 0.0;
  if (!result.completed()) {
    text.problem = *result.stopReason;
    return text;
  }
  if (!result.passed())
    text.problem = firstMissedLimit(result);
  std::size_t column = kFirstMetricColumn;
  for (const Metric& metric : checkMetrics())
    values[column++] = metric.value(result);
  return text;
}

std::vector<std::string> atlasValueColumnNames(const AtlasGrid& grid) {
  std::vector<std::string> names;
  for (const AtlasColumn& column : atlasValueColumns()) {
    const bool swept = std::any_of(grid.axes().begin(), grid.axes().end(),
                                   [&](const SweepAxis& axis) { return axis.key == column.name; });
    names.push_back(swept ? "check." + column.name : column.name);
  }
  return names;
}

std::string atlasCsvHeader(const AtlasGrid& grid) {
  std::string header;
  for (const SweepAxis& axis : grid.axes()) {
    appendField(header, axis.key);
    header += ',';
  }
  const std::vector<std::string> names = atlasValueColumnNames(grid);
  for (int c = 0; c < kFirstMetricColumn; ++c)
    header += names[static_cast<std::size_t>(c)] + ",";
  header += "problem_key,problem";
  for (std::size_t c = kFirstMetricColumn; c < names.size(); ++c)
    header += "," + names[c];
  return header;
}

void appendAtlasCsvRow(std::string& out, const AtlasGrid& grid, std::int64_t cell,
                       std::span<const double> values, const AtlasCellText& text) {
  const auto indices = grid.indicesOf(cell);
  for (std::size_t a = 0; a < grid.axes().size(); ++a) {
    appendNumber(out, grid.value(a, indices[a]));
    out += ',';
  }
  for (int c = 0; c < kFirstMetricColumn; ++c) {
    out += values[c] != 0.0 ? '1' : '0';
    out += ',';
  }
  appendField(out, text.problemKey);
  out += ',';
  appendField(out, text.problem);
  for (std::size_t c = kFirstMetricColumn; c < values.size(); ++c) {
    out += ',';
    appendNumber(out, values[c]);
  }
  out += '\n';
}

std::string formatAtlasNumber(double value) {
  std::string text;
  appendNumber(text, value);
  return text;
}

} // namespace gaitscope::sweep
