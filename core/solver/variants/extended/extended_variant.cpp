// The extended model as a variant: its cycle (double and single support of each foot), its
// start and stop, its feasibility (extended_feasibility.cpp) and its stepper
// (extended_stepper.cpp).
#include "extended_variant.h"

#include <algorithm>
#include <array>
#include <string_view>

namespace gaitscope::solver::extended {
namespace {

/// The keys only the extended model reads (rows of the key table).
constexpr std::array<std::string_view, 11> kOwnedKeys = {
    "extended.double_support_percent",  "extended.double_support_speed_percent",
    "extended.strike_knee_deg",         "extended.loading_knee_deg",
    "extended.midstance_knee_deg",      "extended.midstance_percent",
    "extended.trailing_knee_deg",       "extended.swing_knee_deg",
    "extended.swing_knee_peak_percent", "extended.swing_thigh_percent",
    "extended.swing_thigh_launch"};

class ExtendedVariant final : public ModelVariant {
public:
  std::string_view name() const override { return "extended"; }
  std::string_view meaning() const override {
    return "double support after each foot strike (the pelvis moving on, the leading knee "
           "flexing into loading response), single support on Hermite curves, its own start "
           "and stop";
  }
  std::span<const std::string_view> ownedKeys() const override { return kOwnedKeys; }

  CyclePhases cycle(const params::GaitParameters& p) const override {
    using enum Contact;
    const Timing t = timingOf(p);
    // Called before feasibility: a timing out of its bounds still makes a table (validation
    // then names the keys).
    const int d = std::clamp(t.doubleSupport, 1, std::max(1, t.half - 2));
    const int s = std::max(2, t.half - d);
    CycleEnds ends;
    ends.start = PhaseSpec{"start: right steps out", "Start", "St", s, {Landing, Planted}, {}};
    ends.stopFrames = s;
    // Contacts by (right, left); the walk may stop after each foot strike, the trailing leg
    // then swinging to beside the leading one.
    return CyclePhases(
        {
            {"double support, right leads", "Double support R", "DR", d, {Planted, Planted}, {}},
            {"single support on right", "Stance R", "SR", s, {Planted, Landing}, Side::Right},
            {"double support, left leads", "Double support L", "DL", d, {Planted, Planted}, {}},
            {"single support on left", "Stance L", "SL", s, {Landing, Planted}, Side::Left},
        },
        std::move(ends));
  }

  std::unique_ptr<PhaseStepper> stepper(const GaitModel& model) const override {
    return std::make_unique<ExtendedStepper>(model.parameters());
  }

protected:
  std::vector<params::ParameterIssue>
  feasibilityIssues(const params::GaitParameters& p) const override {
    return extended::feasibilityIssues(p);
  }
};

} // namespace

const ModelVariant& extendedVariant() {
  static const ExtendedVariant variant;
  return variant;
}

} // namespace gaitscope::solver::extended
