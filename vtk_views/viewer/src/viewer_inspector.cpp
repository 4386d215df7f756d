// The inspector's words: what is under the cursor, and why it is (or is not) singular.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "gaitscope/solver/kinematics.h"
#include "gaitscope_viewer/viewer_state.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::views {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

std::string format(const char* pattern, auto... values) {
  char text[512];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
}

std::string conditionText(double value) {
  return std::isfinite(value) ? format("%.1f", value) : std::string("inf");
}

std::string legReadout(const FrameData& f, Joint joint, Side side, double threshold) {
  const LegFrame& leg = f.leg(side);
  const bool singular = leg.absSinKnee < threshold;
  std::string text = format("%s (%s leg), frame %d, State %d", kJointNames[index(joint)].data(),
                            side == Side::Right ? "right" : "left", f.frame, f.state);
  if (f.walking())
    text += format(", %.1f %%", f.cyclePercent);
  text += format("\n \xce\xb8 = %.1f\xc2\xb0  \xce\xb6 = %.1f\xc2\xb0  det J = %.4f m\xc2\xb2",
                 leg.hipAngle * kDegPerRad, leg.kneeFlexion * kDegPerRad, leg.detJ);
  text += format("\n |sin \xce\xb6| = %.4f %s %.2f: %s", leg.absSinKnee,
                 singular ? "<" : "\xe2\x89\xa5", threshold, singular ? "SINGULAR" : "regular");
  // The foot velocity ellipse's semi-axes and their ratio, which is the condition number.
  text += format("\n \xcf\x83min = %.4f  \xcf\x83max = %.3f m/rad  "
                 "\xcf\x83max/\xcf\x83min = cond J = %s",
                 leg.sigmaMin, leg.sigmaMax, conditionText(leg.conditionNumber).c_str());
  text += format("\n IK branch: %s  %s", toString(leg.branch), leg.stance ? "stance" : "swing");
  if (singular)
    text += "\n why: knee nearly straight, det J = u\xc2\xb7L\xc2\xb7sin \xce\xb6 \xe2\x86\x92 0"
            " (\xcf\x83min \xe2\x86\x92 0)";
  return text;
}

} // namespace

std::string ViewerState::inspectorText() const {
  const FrameData& f = currentFrame();
  const GaitModel& m = model();
  const double u = m.upperLeg(), lower = m.lowerLeg();
  switch (selection_.kind) {
  case ViewerSelection::Kind::None:
    return "Inspector: hover a hip, knee or foot,\n"
           "the det J field or the workspace map;\n"
           "click the chart to move in the cycle.";
  case ViewerSelection::Kind::Joint: {
    if (const auto side = legOf(selection_.joint))
      return legReadout(f, selection_.joint, *side, threshold_);
    const glm::dvec3& p = f.joint(selection_.joint);
    return format("%s at x = %.2f m, y = %.2f m (frame %d)\n"
                  " not a leg joint: hover a hip, knee or foot for a leg's readout",
                  kJointNames[index(selection_.joint)].data(), p.x, p.y, f.frame);
  }
  case ViewerSelection::Kind::DetJField: {
    const double zeta = selection_.zetaDeg / kDegPerRad;
    const double detJ = jacobianDeterminant(LegGeometry{u, lower}, zeta);
    const double absSin = std::abs(std::sin(zeta));
    std::string text = format("det J field at \xce\xb8 = %.1f\xc2\xb0, \xce\xb6 = %.1f\xc2\xb0\n"
                              " det J = u\xc2\xb7L\xc2\xb7sin \xce\xb6 = %.4f m\xc2\xb2\n"
                              " |sin \xce\xb6| = %.4f",
                              selection_.thetaDeg, selection_.zetaDeg, detJ, absSin);
    if (absSin < threshold_)
      text += format("\n inside the singular band (|sin \xce\xb6| < %.2f):\n knee nearly %s",
                     threshold_, selection_.zetaDeg > 90.0 ? "folded" : "straight");
    else
      text += format("\n outside the band (|sin \xce\xb6| \xe2\x89\xa5 %.2f)", threshold_);
    if (selection_.zetaDeg < 0.0)
      text += "\n \xce\xb6 < 0 is not reachable: the knee bends one way";
    return text;
  }
  case ViewerSelection::Kind::AtlasCell: {
    if (!atlas_ || selection_.atlasCell < 0 || selection_.atlasCell >= atlas_->grid.cellCount())
      return {};
    std::string text = describeAtlasCell(*atlas_, selection_.atlasCell, *atlasMetric_);
    if (atlas_->feasible(selection_.atlasCell))
      text += "\n click: walk with these parameters";
    return text;
  }
  case ViewerSelection::Kind::Workspace: {
    // Law of cosines: |foot − hip|² = u² + L² + 2uL cos ζ.
    const double r = std::hypot(selection_.forward, selection_.up);
    const double cosZeta = (r * r - u * u - lower * lower) / (2.0 * u * lower);
    std::string text = format("workspace: forward %.2f m, up %.2f m from the hip\n r = %.3f m",
                              selection_.forward, selection_.up, r);
    if (std::abs(cosZeta) > 1.0)
      return text + format(": out of reach\n (reachable: %.2f m <= r <= %.2f m)",
                           std::abs(u - lower), u + lower);
    const double absDetJ = u * lower * std::sqrt(std::max(0.0, 1.0 - cosZeta * cosZeta));
    return text + format("\n |det J| = %.4f m\xc2\xb2 (knee at \xce\xb6 = %.1f\xc2\xb0)\n"
                         " 0 on the rings r = u + L and r = |u - L|",
                         absDetJ, std::acos(cosZeta) * kDegPerRad);
  }
  }
  return {};
}

} // namespace gaitscope::views
