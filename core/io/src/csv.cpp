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

double toDegrees(double radians) {
  return radians * 180.0 / std::numbers::pi;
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

std::string csvHeader() {
  std::string header =
      "frame,time,state,cycle_percent,direction,theta_r_deg,zeta_r_deg,theta_l_deg,"
      "zeta_l_deg,detj_r,detj_l,singular_r,singular_l,branch_r,branch_l";
  for (const auto name : kJointNames) {
    for (const char* axis : {"_x", "_y", "_z"}) {
      header += ',';
      header.append(name);
      header += axis;
    }
  }
  for (const LegValueColumn& column : kTrailingLegColumns) {
    header += ',';
    header.append(column.name);
  }
  return header;
}

std::string csvRow(const FrameData& frame) {
  std::string row;
  row.reserve(1000);
  const LegFrame& right = frame.leg(Side::Right);
  const LegFrame& left = frame.leg(Side::Left);
  appendInt(row, frame.frame);
  row += ',';
  appendNumber(row, frame.time);
  row += ',';
  appendInt(row, frame.state);
  row += ',';
  appendNumber(row, frame.cyclePercent);
  row += ',';
  appendInt(row, frame.direction);
  for (double value :
       {toDegrees(right.hipAngle), toDegrees(right.kneeFlexion), toDegrees(left.hipAngle),
        toDegrees(left.kneeFlexion), right.detJ, left.detJ}) {
    row += ',';
    appendNumber(row, value);
  }
  row += right.singular ? ",1" : ",0";
  row += left.singular ? ",1" : ",0";
  row += ',';
  row += toString(right.branch);
  row += ',';
  row += toString(left.branch);
  for (const auto& joint : frame.joints) {
    for (int axis = 0; axis < 3; ++axis) {
      row += ',';
      appendNumber(row, joint[axis]);
    }
  }
  for (const LegValueColumn& column : kTrailingLegColumns) {
    row += ',';
    appendNumber(row, frame.leg(column.side).*column.value);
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
