#pragma once
// The batch metrics computation that check used before metrics were streamed: every frame in
// memory, one pass per leg, std::hypot for every horizontal distance. Kept as the reference
// the streaming MetricsAccumulator must reproduce bit for bit.
#include <span>

#include "gaitscope/analysis/metrics.h"

namespace gaitscope::test_support {

analysis::GaitMetrics referenceMetrics(const solver::GaitModel& model,
                                       std::span<const solver::FrameData> frames);

} // namespace gaitscope::test_support
