#pragma once
/// @file csv.h
/// The per-frame CSV (`gaitscope simulate --csv`, `angles.csv` of an export): one column per
/// entry of the frame-column table marked `csv` (solver/frame_columns.h), in its order. Column
/// order and names are a stable interface.

#include <ostream>
#include <string>

#include "gaitscope/solver/frame.h"

namespace gaitscope::io {

/// The header row, without the line end.
std::string csvHeader();
/// One data row, without the line end; "." decimal point in every locale, full precision
/// (the shortest text that reads back to the same double).
std::string csvRow(const solver::FrameData& frame);
/// Convenience: header + rows, each ending in '\n'.
void writeCsvHeader(std::ostream& out);
void writeCsvRow(std::ostream& out, const solver::FrameData& frame);

} // namespace gaitscope::io
