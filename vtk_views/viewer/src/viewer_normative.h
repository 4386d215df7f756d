#pragma once
// The realism analysis behind the viewer's normative chart ('n'), of the walk on display.

#include <optional>
#include <span>
#include <string>

#include "gaitscope/frame.h"
#include "gaitscope/parameters.h"
#include "gaitscope/realism.h"

namespace gaitscope::views::detail {

/// The walk's realism against the shipped normative data (the class nearest to its speed),
/// or nullopt with the reason in `error` when the data cannot be read. The data is read once.
std::optional<RealismReport> viewerRealism(const GaitModel& model,
                                           std::span<const FrameData> frames, std::string& error);

} // namespace gaitscope::views::detail
