#pragma once
// The default walk, computed once per test program, for the view tests.
#include <vector>

#include "atlas_support.h"
#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope/solver/walk.h"

namespace gaitscope::testing {

struct DefaultWalk {
  solver::GaitModel model{params::GaitParameters{}};
  std::vector<solver::FrameData> frames = solver::simulateWalk(model);
};

inline const DefaultWalk& defaultWalk() {
  static const DefaultWalk walk;
  return walk;
}

} // namespace gaitscope::testing
