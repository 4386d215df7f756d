// One parameter set through validation, the walk, check's limits and the realism analysis.
#include "walk_score.h"

#include "gaitscope/metrics.h"
#include "gaitscope/walk.h"

namespace gaitscope::app {

WalkScore scoreWalk(const GaitParameters& parameters, const NormativeReference& reference,
                    std::string_view referenceClass) {
  WalkScore score;
  if (const auto issues = validateParameters(parameters); !issues.empty()) {
    score.problem = issues.front().message();
    return score;
  }
  score.feasible = true;
  const GaitModel model(parameters);
  std::vector<FrameData> frames;
  frames.reserve(static_cast<std::size_t>(expectedFrameCount(model)));
  RealismAccumulator realism(reference);
  try {
    simulateWalk(model, [&](const FrameData& frame) {
      frames.push_back(frame);
      realism.add(frame);
    });
  } catch (const ReachLostError& e) {
    score.problem = e.what();
    return score;
  }
  const GaitMetrics metrics = computeMetrics(model, frames);
  score.realism = realism.report(metrics.speed, model.legLength(), referenceClass);
  for (const NormativeClass& cls : reference.classes)
    score.gpsByClassDeg.push_back(
        realism.report(metrics.speed, model.legLength(), cls.name).scores.gpsDeg);
  score.passed = metrics.meetsLimits();
  if (!score.passed)
    score.problem = "the walk misses check's limits (stance slip, ground penetration or landing "
                    "float above 1e-06 m)";
  return score;
}

} // namespace gaitscope::app
