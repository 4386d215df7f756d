#include "viewer_normative.h"

#include "gaitscope/analysis/metrics.h"
#include "gaitscope/analysis/normative.h"
#include "gaitscope/io/data_paths.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

namespace gaitscope::views::detail {

std::optional<RealismReport> viewerRealism(const GaitModel& model,
                                           std::span<const FrameData> frames, std::string& error) {
  static std::optional<NormativeReference> reference;
  static std::string loadError;
  if (!reference && loadError.empty()) {
    try {
      reference = loadDefaultNormativeReference();
    } catch (const NormativeDataError& e) {
      loadError = std::string("normative chart: cannot read the normative data: ") + e.what();
    }
  }
  if (!reference) {
    error = loadError;
    return std::nullopt;
  }
  return computeRealism(*reference, frames, computeMetrics(model, frames).speed, model.legLength());
}

} // namespace gaitscope::views::detail
