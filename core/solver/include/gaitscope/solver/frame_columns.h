#pragma once
/// @file frame_columns.h
/// The one table of per-frame columns: every number (or word) a FrameData publishes to the
/// outside, declared once with its name, unit, meaning, kind and where it goes. The CSV
/// (`simulate --csv`, an export's angles.csv) writes the columns marked `csv` in table
/// order; an export's frame files carry the ones marked `fieldData` as field arrays, in
/// table order; the docs' column lists are generated from it (io/frame_columns_doc.h) and
/// a language binding reads it as plain data.

#include <cstddef>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "gaitscope/params/units.h"
#include "gaitscope/solver/frame.h"

namespace gaitscope::solver {

/// The type of a column's value.
enum class ColumnKind {
  Real,    ///< a double
  Integer, ///< an int (counts, ±1, 0/1 flags)
  Text,    ///< a word from a fixed list (e.g. "regular")
};

/// "real", "integer" or "text".
std::string_view columnKindName(ColumnKind kind);

/// A column's value in one frame, in the type of its kind: double (Real), int (Integer),
/// std::string_view (Text; points to static text).
using ColumnValue = std::variant<double, int, std::string_view>;

/// Where a column's value lives in a FrameData: the member that read() reads, as it is
/// (an angle in radians), so that a writer of many frames can copy it without calling read()
/// (FrameRowWriter). The table derives it from the same member as the reader.
struct ColumnStorage {
  enum class Type {
    None,   ///< not one member (read() only)
    Double, ///< a double
    Int,    ///< an int
    Bool,   ///< a bool (the column shows 0 or 1)
    Branch, ///< an IkBranch (the column shows its word)
  };
  Type type = Type::None;
  std::size_t offset = 0; ///< bytes from the start of the FrameData
};

/// One per-frame column.
struct FrameColumn {
  std::string name;    ///< as in the CSV header and the field array: "theta_r_deg"
  std::string unit;    ///< "seconds", "degrees", "metres", …; empty when it has none
  std::string meaning; ///< one line, for the docs
  ColumnKind kind = ColumnKind::Real;
  bool csv = false;       ///< a column of the CSV
  bool fieldData = false; ///< a field array of an export's frame files
  /// The CSV writes it after the columns without this flag (a later addition that has long
  /// been a field array: the CSV's existing columns keep their places, and so do the frame
  /// files' arrays).
  bool csvLast = false;
  /// Reads the value from a frame; `argument` is this column's own (a joint coordinate's
  /// 3·joint + axis, 0 otherwise), so one reader serves a family of columns.
  /// An angle column's reader gives radians (the frame's own member); value() and
  /// fieldValue() turn them into degrees.
  ColumnValue (*read)(const FrameData& frame, int argument) = nullptr;
  int argument = 0;
  bool angle = false;      ///< read() gives radians, the column shows degrees
  ColumnStorage storage{}; ///< where read() reads from

  /// The column's value in `frame` as the CSV writes it: angles in degrees
  /// (params::degrees), the rest in SI units as `unit` says.
  ColumnValue value(const FrameData& frame) const {
    const ColumnValue raw = read(frame, argument);
    return angle ? ColumnValue(params::degrees(std::get<double>(raw))) : raw;
  }
  /// The value as an export's frame files carry it. Those files have always scaled angles
  /// by the constant 180/π, which can differ from value() in the last bit; kept so that the
  /// files stay bit for bit what they were.
  ColumnValue fieldValue(const FrameData& frame) const {
    const ColumnValue raw = read(frame, argument);
    constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
    return angle ? ColumnValue(std::get<double>(raw) * kDegreesPerRadian) : raw;
  }
};

/// Every column, in table order: the CSV's order (the csvLast columns moved to its end),
/// with the columns that only the frame files carry between them.
std::span<const FrameColumn> frameColumns();

/// The CSV's columns in its order: the csv columns in table order, the csvLast ones last.
std::span<const FrameColumn* const> csvColumns();

/// The column named `name`, or nullptr.
const FrameColumn* findFrameColumn(std::string_view name);

} // namespace gaitscope::solver
