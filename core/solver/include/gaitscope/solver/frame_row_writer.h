#pragma once
/// @file frame_row_writer.h
/// A frame's columns as one row of doubles, for a caller that stores many frames as a
/// (frames × columns) block (the Python module's numpy array). Built once from a list of
/// the frame-column table's columns; writing a row copies each column from where it lives in
/// the FrameData (FrameColumn::storage), the runs of adjacent doubles (the joints) as one
/// block, with no call through the column's reader.

#include <cstddef>
#include <span>
#include <vector>

#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/frame_columns.h"

namespace gaitscope::solver {

/// Writes the chosen columns of a frame into a row of doubles, in the list's order.
class FrameRowWriter {
public:
  /// Which of a column's values the row holds (they differ for angles only).
  enum class Values {
    Csv,   ///< FrameColumn::value(): the CSV's numbers
    Field, ///< FrameColumn::fieldValue(): the export's frame files' numbers
  };

  /// Throws std::invalid_argument for a column that says nowhere where it lives.
  FrameRowWriter(std::span<const FrameColumn* const> columns, Values values);

  /// The number of doubles a row holds (the number of columns).
  std::size_t width() const { return width_; }

  /// The number of copies a row takes (adjacent doubles are copied as one block).
  std::size_t copies() const { return copies_.size(); }

  /// Writes `frame`'s row to `row[0 … width())`: reals as they are (angles in degrees as
  /// `values` says), integers and flags as their numbers, the IK branch as 0 regular,
  /// 1 singular. The same numbers as the columns' value() or fieldValue(), to the bit.
  void write(const FrameData& frame, double* row) const;

private:
  struct Copy {
    ColumnStorage::Type type = ColumnStorage::Type::Double;
    bool angle = false;     ///< a single double turned from radians into degrees
    std::size_t offset = 0; ///< bytes into the FrameData
    std::size_t count = 1;  ///< adjacent doubles (Double without angle), else 1
  };
  std::vector<Copy> copies_;
  std::size_t width_ = 0;
  Values values_;
};

} // namespace gaitscope::solver
