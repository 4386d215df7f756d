#include "gaitscope/check.h"

#include "gaitscope/walk.h"

namespace gaitscope {

CheckResult checkWalk(const GaitModel& model) {
  CheckResult result;
  result.singularThreshold = model.singularThreshold();
  MetricsAccumulator accumulator(model);
  WalkSimulator simulator(model);
  accumulator.add(simulator.current());
  try {
    while (!simulator.finished()) {
      accumulator.add(simulator.advance());
    }
  } catch (const ReachLostError& e) {
    result.stopReason = e.what();
  }
  result.metrics = accumulator.result();
  return result;
}

} // namespace gaitscope
