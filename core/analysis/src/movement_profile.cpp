#include "gaitscope/analysis/movement_profile.h"

#include <cmath>
#include <cstddef>

using namespace gaitscope::solver;

namespace gaitscope::analysis {

double typicalScoreDeg(const CycleCurve& sdDeg) {
  // The curves hold 0, 1, …, 100 %; the data's own samples are the even percents.
  double sum = 0.0;
  int count = 0;
  for (std::size_t percent = 0; percent < sdDeg.size(); percent += 2, ++count)
    sum += sdDeg[percent] * sdDeg[percent];
  return std::sqrt(sum / count);
}

MovementProfile movementProfile(const RealismReport& report) {
  const SagittalScores& s = report.scores;
  const double thigh = typicalScoreDeg(report.cycle.referenceThighSdDeg);
  const double knee = typicalScoreDeg(report.cycle.referenceKneeSdDeg);
  const int right = static_cast<int>(Side::Right), left = static_cast<int>(Side::Left);
  MovementProfile profile;
  profile.bars = {{
      {"thigh", "Thigh (θ)", true, Side::Right, s.gvsThighDeg[right], thigh, "gvs_thigh_right_deg"},
      {"thigh", "Thigh (θ)", true, Side::Left, s.gvsThighDeg[left], thigh, "gvs_thigh_left_deg"},
      {"knee", "Knee (ζ)", true, Side::Right, s.gvsKneeDeg[right], knee, "gvs_knee_right_deg"},
      {"knee", "Knee (ζ)", true, Side::Left, s.gvsKneeDeg[left], knee, "gvs_knee_left_deg"},
      {"gps", "GPS", false, Side::Right, s.gpsDeg, std::sqrt((thigh * thigh + knee * knee) / 2.0),
       "gps_sagittal_deg"},
  }};
  return profile;
}

} // namespace gaitscope::analysis
