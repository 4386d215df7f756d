#include "gaitscope/io/csv.h"

#include <charconv>
#include <variant>
#include <vector>

#include "gaitscope/solver/frame_columns.h"

using namespace gaitscope::solver;

namespace gaitscope::io {
namespace {

/// Shortest round-trip text of a double, "." as decimal point whatever the locale.
void appendNumber(std::string& out, double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

void appendInt(std::string& out, int value) {
  char text[16];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

void appendValue(std::string& out, const ColumnValue& value) {
  if (const auto* number = std::get_if<double>(&value))
    appendNumber(out, *number);
  else if (const auto* integer = std::get_if<int>(&value))
    appendInt(out, *integer);
  else
    out.append(std::get<std::string_view>(value));
}

} // namespace

std::string csvHeader() {
  std::string header;
  for (const FrameColumn* column : csvColumns()) {
    if (!header.empty())
      header += ',';
    header += column->name;
  }
  return header;
}

std::string csvRow(const FrameData& frame) {
  std::string row;
  row.reserve(1000);
  bool first = true;
  for (const FrameColumn* column : csvColumns()) {
    if (!first)
      row += ',';
    first = false;
    appendValue(row, column->value(frame));
  }
  return row;
}

void writeCsvHeader(std::ostream& out) {
  out << csvHeader() << '\n';
}
void writeCsvRow(std::ostream& out, const FrameData& frame) {
  out << csvRow(frame) << '\n';
}

} // namespace gaitscope::io
