#pragma once
// Small helpers shared by the core tests.
#include <vector>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"

namespace gaitscope::test_support {

/// Frames of one state of one cycle, in order.
std::vector<solver::FrameData> framesOf(const std::vector<solver::FrameData>& frames, int cycle,
                                        int state);
/// The last frame of a state in a cycle (fails the test if absent).
const solver::FrameData& lastFrameOf(const std::vector<solver::FrameData>& frames, int cycle,
                                     int state);
double degrees(double radians);
double radians(double degrees);

} // namespace gaitscope::test_support
