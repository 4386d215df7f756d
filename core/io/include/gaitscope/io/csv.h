#pragma once
/// @file csv.h
/// The per-frame CSV (`gaitscope simulate --csv`, `angles.csv` of an export). Column order
/// and names are a stable interface: frame, time, state, cycle_percent, direction,
/// theta_r_deg, zeta_r_deg, theta_l_deg, zeta_l_deg, detj_r, detj_l, singular_r, singular_l,
/// branch_r, branch_l, then <joint>_x, <joint>_y, <joint>_z for every joint in kJointNames,
/// then the trailing per-leg columns sigma_min_r, sigma_max_r, sigma_min_l, sigma_max_l
/// (trailingLegColumns()).

#include <ostream>
#include <span>
#include <string>
#include <string_view>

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

/// The header row, without the line end.
std::string csvHeader();
/// One data row, without the line end; "." decimal point in every locale, full precision.
std::string csvRow(const solver::FrameData& frame);
/// Convenience: header + rows, each ending in '\n'.
void writeCsvHeader(std::ostream& out);
void writeCsvRow(std::ostream& out, const solver::FrameData& frame);

} // namespace gaitscope::io
