#pragma once
// The realism analysis behind the viewer's normative chart ('n'), of the walk on display.

#include <optional>
#include <span>
#include <string>

#include "gaitscope/analysis/realism.h"
#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/gait_model.h"

namespace gaitscope::views::detail {

/// The walk's realism against the shipped normative data (the class nearest to its speed),
/// or nullopt with the reason in `error` when the data cannot be read. The data is read once.
std::optional<analysis::RealismReport> viewerRealism(const solver::GaitModel& model,
                                                     std::span<const solver::FrameData> frames,
                                                     std::string& error);

} // namespace gaitscope::views::detail
