#pragma once
/// @file csv.h
/// The per-frame CSV (`gaitscope simulate --csv`, `angles.csv` of an export). Column order
/// and names are a stable interface: frame, time, state, cycle_percent, direction,
/// theta_r_deg, zeta_r_deg, theta_l_deg, zeta_l_deg, detj_r, detj_l, singular_r, singular_l,
/// branch_r, branch_l, then <joint>_x, <joint>_y, <joint>_z for every joint in kJointNames,
/// then the trailing per-leg columns sigma_min_r, sigma_max_r, sigma_min_l, sigma_max_l
/// (trailingLegColumns()). One table, frameColumns(), declares them all.

#include <cstddef>
#include <numbers>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gaitscope/solver/frame.h"

namespace gaitscope::io {

/// A per-leg number with its column name (also the export's field-data name).
struct LegValueColumn {
  std::string_view name;
  solver::Side side;
  double solver::LegFrame::*value;
};
/// The per-leg columns after the joints, in order: the foot Jacobian's singular values
/// (m/rad).
std::span<const LegValueColumn> trailingLegColumns();

/// What a frame column holds: a whole number (written without decimals), a real number
/// (shortest round-trip text) or a word (the IK branch).
enum class FrameColumnKind { Integer, Number, Word };

/// One column of the per-frame CSV: its name, its kind and where its value lies in a
/// FrameData (a field of a given type at a byte offset; angles are stored in radians and
/// written in degrees). The CSV's header and rows, and the Python module's arrays, read this one
/// table; the offsets let a caller fill a row of numbers without a branch per field name.
struct FrameColumn {
  /// The type of the field read: double, a double in radians given in degrees (x·180/π),
  /// int, bool (1/0) or solver::IkBranch (0 regular, 1 singular; the word is toString()).
  enum class Field { Double, Degrees, Int, Bool, Branch };
  std::string name;
  FrameColumnKind kind = FrameColumnKind::Number;
  Field field = Field::Double;
  std::size_t offset = 0; ///< bytes from the start of a FrameData
};

/// Every column of the CSV, in order.
std::span<const FrameColumn> frameColumns();
/// The per-frame numbers an export's frames carry as field data besides the CSV's columns
/// (cycle, heading_deg, abs_sin_zeta_r/l, stance_r/l): the ParaView plugin's extra arrays.
std::span<const FrameColumn> extraFrameColumns();
/// A column's number in `frame` (Word columns: 0 regular, 1 singular).
inline double frameValue(const FrameColumn& column, const solver::FrameData& frame) {
  const char* at = reinterpret_cast<const char*>(&frame) + column.offset;
  switch (column.field) {
  case FrameColumn::Field::Double:
    return *reinterpret_cast<const double*>(at);
  case FrameColumn::Field::Degrees:
    return *reinterpret_cast<const double*>(at) * 180.0 / std::numbers::pi;
  case FrameColumn::Field::Int:
    return *reinterpret_cast<const int*>(at);
  case FrameColumn::Field::Bool:
    return *reinterpret_cast<const bool*>(at) ? 1.0 : 0.0;
  case FrameColumn::Field::Branch:
    return *reinterpret_cast<const solver::IkBranch*>(at) == solver::IkBranch::Singular ? 1.0 : 0.0;
  }
  return 0.0;
}
/// A Word column's text in `frame`.
const char* frameWord(const FrameColumn& column, const solver::FrameData& frame);

/// The header row, without the line end.
std::string csvHeader();
/// One data row, without the line end; "." decimal point in every locale, full precision.
std::string csvRow(const solver::FrameData& frame);
/// Convenience: header + rows, each ending in '\n'.
void writeCsvHeader(std::ostream& out);
void writeCsvRow(std::ostream& out, const solver::FrameData& frame);

} // namespace gaitscope::io
