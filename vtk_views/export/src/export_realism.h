#pragma once
// The realism files of an export: normalised_cycle.csv and the gait-events section of
// README.txt, from the walk as it streams (the metrics for the speed that chooses the
// reference class, the realism analysis, the events).

#include <filesystem>
#include <string>
#include <vector>

#include "gaitscope/analysis/gait_events.h"
#include "gaitscope/analysis/metrics.h"
#include "gaitscope/analysis/normative.h"
#include "gaitscope/analysis/realism.h"

namespace gaitscope::views::exporting {

class RealismRecorder {
public:
  /// Events and strides listed in the README at most (the means cover all of them).
  static constexpr std::size_t kMaxListed = 60;

  RealismRecorder(const solver::GaitModel& model, const analysis::NormativeReference& reference,
                  std::string referenceClass);
  /// Feeds the next frame of the walk.
  void add(const solver::FrameData& frame);
  /// The report of the frames fed so far.
  analysis::RealismReport report() const;
  /// Writes normalised_cycle.csv (101 rows; empty cells for a leg without a complete stride).
  void writeCycle(const std::filesystem::path& path) const;
  /// The README section: the events, strides and their means, and the scores.
  std::string readmeSection() const;

private:
  const solver::GaitModel& model_;
  std::string referenceClass_;
  analysis::MetricsAccumulator metrics_;
  analysis::RealismAccumulator realism_;
  analysis::GaitEventDetector detector_;
  std::vector<analysis::GaitEvent> events_; ///< the first kMaxListed
  std::vector<analysis::Stride> strides_;   ///< the first kMaxListed
  std::size_t eventCount_ = 0;
  std::size_t strideCount_ = 0;
};

} // namespace gaitscope::views::exporting
