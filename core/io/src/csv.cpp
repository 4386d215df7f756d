#include "gaitscope/io/csv.h"

#include <charconv>
#include <cmath>
#include <numbers>

using namespace gaitscope::solver;

namespace gaitscope::io {
namespace {

/// Shortest round-trip text of a double, "." as decimal point whatever the locale.
void appendNumber(std::string& out, double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

void appendInt(std::string& out, long long value) {
  char text[24];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

// Per-leg values appended after the joint columns (later additions go at the end, so the
// columns before them keep their positions).
constexpr LegValueColumn kTrailingLegColumns[] = {
    {"sigma_min_r", Side::Right, &LegFrame::sigmaMin},
    {"sigma_max_r", Side::Right, &LegFrame::sigmaMax},
    {"sigma_min_l", Side::Left, &LegFrame::sigmaMin},
    {"sigma_max_l", Side::Left, &LegFrame::sigmaMax},
};

} // namespace

std::span<const LegValueColumn> trailingLegColumns() {
  return kTrailingLegColumns;
}

namespace {

/// Byte offset of `member` inside `frame`.
std::size_t offsetIn(const FrameData& frame, const void* member) {
  return static_cast<std::size_t>(reinterpret_cast<const char*>(member) -
                                  reinterpret_cast<const char*>(&frame));
}

std::vector<FrameColumn> makeFrameColumns() {
  using F = FrameColumn::Field;
  constexpr auto I = FrameColumnKind::Integer, N = FrameColumnKind::Number,
                 W = FrameColumnKind::Word;
  static const FrameData f;
  const LegFrame& r = f.leg(Side::Right);
  const LegFrame& l = f.leg(Side::Left);
  const auto at = [](const void* member) { return offsetIn(f, member); };
  std::vector<FrameColumn> columns = {
      {"frame", I, F::Int, at(&f.frame)},
      {"time", N, F::Double, at(&f.time)},
      {"state", I, F::Int, at(&f.state)},
      {"cycle_percent", N, F::Double, at(&f.cyclePercent)},
      {"direction", I, F::Int, at(&f.direction)},
      {"theta_r_deg", N, F::Degrees, at(&r.hipAngle)},
      {"zeta_r_deg", N, F::Degrees, at(&r.kneeFlexion)},
      {"theta_l_deg", N, F::Degrees, at(&l.hipAngle)},
      {"zeta_l_deg", N, F::Degrees, at(&l.kneeFlexion)},
      {"detj_r", N, F::Double, at(&r.detJ)},
      {"detj_l", N, F::Double, at(&l.detJ)},
      {"singular_r", I, F::Bool, at(&r.singular)},
      {"singular_l", I, F::Bool, at(&l.singular)},
      {"branch_r", W, F::Branch, at(&r.branch)},
      {"branch_l", W, F::Branch, at(&l.branch)},
  };
  constexpr const char* kAxes[] = {"_x", "_y", "_z"};
  for (std::size_t joint = 0; joint < kJointCount; ++joint)
    for (int axis = 0; axis < 3; ++axis)
      columns.push_back({std::string(kJointNames[joint]) + kAxes[axis], N, F::Double,
                         at(&f.joints[joint][axis])});
  for (const LegValueColumn& column : kTrailingLegColumns)
    columns.push_back(
        {std::string(column.name), N, F::Double, at(&(f.leg(column.side).*column.value))});
  return columns;
}

std::vector<FrameColumn> makeExtraFrameColumns() {
  using F = FrameColumn::Field;
  constexpr auto I = FrameColumnKind::Integer, N = FrameColumnKind::Number;
  static const FrameData f;
  const auto at = [](const void* member) { return offsetIn(f, member); };
  const LegFrame& r = f.leg(Side::Right);
  const LegFrame& l = f.leg(Side::Left);
  return {
      {"cycle", I, F::Int, at(&f.cycle)},
      {"heading_deg", N, F::Degrees, at(&f.heading)},
      {"abs_sin_zeta_r", N, F::Double, at(&r.absSinKnee)},
      {"abs_sin_zeta_l", N, F::Double, at(&l.absSinKnee)},
      {"stance_r", I, F::Bool, at(&r.stance)},
      {"stance_l", I, F::Bool, at(&l.stance)},
  };
}

} // namespace

std::span<const FrameColumn> extraFrameColumns() {
  static const std::vector<FrameColumn> columns = makeExtraFrameColumns();
  return columns;
}

std::span<const FrameColumn> frameColumns() {
  static const std::vector<FrameColumn> columns = makeFrameColumns();
  return columns;
}

const char* frameWord(const FrameColumn& column, const FrameData& frame) {
  return toString(frameValue(column, frame) != 0.0 ? IkBranch::Singular : IkBranch::Regular);
}

std::string csvHeader() {
  std::string header;
  for (const FrameColumn& column : frameColumns()) {
    if (!header.empty())
      header += ',';
    header += column.name;
  }
  return header;
}

std::string csvRow(const FrameData& frame) {
  std::string row;
  row.reserve(1000);
  bool first = true;
  for (const FrameColumn& column : frameColumns()) {
    if (!first)
      row += ',';
    first = false;
    switch (column.kind) {
    case FrameColumnKind::Integer:
      appendInt(row, static_cast<long long>(frameValue(column, frame)));
      break;
    case FrameColumnKind::Number:
      appendNumber(row, frameValue(column, frame));
      break;
    case FrameColumnKind::Word:
      row += frameWord(column, frame);
      break;
    }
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
