#pragma once
// The default walk, computed once per test program, for the view tests.
#include <vector>

#include "atlas_support.h"
#include "gaitscope/parameters.h"
#include "gaitscope/walk.h"

namespace gaitscope::testing {

struct DefaultWalk {
  GaitModel model{GaitParameters{}};
  std::vector<FrameData> frames = simulateWalk(model);
};

inline const DefaultWalk& defaultWalk() {
  static const DefaultWalk walk;
  return walk;
}

} // namespace gaitscope::testing
