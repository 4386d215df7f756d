#include "walk_support.h"

#include <numbers>
#include <stdexcept>

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace gaitscope::test_support {

std::vector<FrameData> framesOf(const std::vector<FrameData>& frames, int cycle, int state) {
  std::vector<FrameData> selected;
  for (const auto& frame : frames) {
    if (frame.cycle == cycle && frame.state == state) {
      selected.push_back(frame);
    }
  }
  return selected;
}

const FrameData& lastFrameOf(const std::vector<FrameData>& frames, int cycle, int state) {
  for (auto it = frames.rbegin(); it != frames.rend(); ++it) {
    if (it->cycle == cycle && it->state == state) {
      return *it;
    }
  }
  throw std::runtime_error("no frame of cycle " + std::to_string(cycle) + " state " +
                           std::to_string(state));
}

double degrees(double r) {
  return r * 180.0 / std::numbers::pi;
}
double radians(double d) {
  return d * std::numbers::pi / 180.0;
}

} // namespace gaitscope::test_support
