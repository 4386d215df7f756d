// The seed model as a variant: its cycle (States 1–6 of the paper, N frames each), its
// feasibility (seed_feasibility.cpp) and its stepper (seed_states.cpp).
#include "seed_variant.h"

#include <string>

namespace gaitscope::solver::seed {
namespace {

class SeedVariant final : public ModelVariant {
public:
  std::string_view name() const override { return "seed"; }
  std::string_view meaning() const override {
    return "the paper's seven states: lift, step and pivot on each leg (States 1-6, "
           "steps_per_state frames each), the rest, stop and turn (State 0)";
  }

  CyclePhases cycle(const params::GaitParameters& p) const override {
    using enum Contact;
    const int n = p.stepsPerState;
    // States 4–6 mirror States 1–3 with the legs swapped; the contacts by (right, left).
    return CyclePhases({
        {"lift right", "State 1", "S1", n, {Swing, Planted}, {}},
        {"step right", "State 2", "S2", n, {Landing, Planted}, {}},
        {"pivot on right", "State 3", "S3", n, {Planted, Swing}, Side::Left},
        {"lift left", "State 4", "S4", n, {Planted, Swing}, {}},
        {"step left", "State 5", "S5", n, {Planted, Landing}, {}},
        {"pivot on left", "State 6", "S6", n, {Swing, Planted}, Side::Right},
    });
  }

  std::unique_ptr<PhaseStepper> stepper(const GaitModel& model) const override {
    return std::make_unique<SeedStepper>(model.parameters());
  }

protected:
  std::vector<params::ParameterIssue>
  feasibilityIssues(const params::GaitParameters& p) const override {
    return seed::feasibilityIssues(p);
  }
};

} // namespace

const ModelVariant& seedVariant() {
  static const SeedVariant variant;
  return variant;
}

} // namespace gaitscope::solver::seed
