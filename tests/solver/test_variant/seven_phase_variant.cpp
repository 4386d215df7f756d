#include "seven_phase_variant.h"

#include <algorithm>

namespace gaitscope::test_support {
namespace {

using solver::Contact;
using solver::Side;

const solver::ModelVariant& seed() {
  return *solver::findVariant("seed");
}

/// The seed's stepper for the walking phases; the hold moves nothing.
class SevenPhaseStepper final : public solver::PhaseStepper {
public:
  explicit SevenPhaseStepper(std::unique_ptr<solver::PhaseStepper> seed) : seed_(std::move(seed)) {}
  SevenPhaseStepper(const SevenPhaseStepper& other) : seed_(other.seed_->clone()) {}
  std::unique_ptr<solver::PhaseStepper> clone() const override {
    return std::make_unique<SevenPhaseStepper>(*this);
  }
  void step(solver::WalkBody& body, int phase, int frameInPhase) override {
    const int seedPhase = SevenPhaseVariant::seedPhaseOf(phase);
    if (seedPhase != 0)
      seed_->step(body, seedPhase, frameInPhase);
  }

private:
  std::unique_ptr<solver::PhaseStepper> seed_;
};

} // namespace

solver::CyclePhases SevenPhaseVariant::cycle(const params::GaitParameters& p) const {
  using enum Contact;
  const int n = p.stepsPerState;
  return solver::CyclePhases({
      {"lift right", "Lift R", "LR", n, {Swing, Planted}, {}},
      {"step right", "Step R", "SR", n, {Landing, Planted}, {}},
      {"hold on both feet", "Hold", "H", holdFrames(p), {Planted, Planted}, {}},
      {"pivot on right", "Pivot R", "PR", n, {Planted, Swing}, Side::Left},
      {"lift left", "Lift L", "LL", n, {Planted, Swing}, {}},
      {"step left", "Step L", "SL", n, {Planted, Landing}, {}},
      {"pivot on left", "Pivot L", "PL", n, {Swing, Planted}, Side::Right},
  });
}

std::unique_ptr<solver::PhaseStepper>
SevenPhaseVariant::stepper(const solver::GaitModel& model) const {
  return std::make_unique<SevenPhaseStepper>(seed().stepper(model));
}

std::vector<params::ParameterIssue>
SevenPhaseVariant::feasibilityIssues(const params::GaitParameters& p) const {
  // The same targets as the seed's (the hold adds none).
  return seed().validate(p);
}

const SevenPhaseVariant& sevenPhaseVariant() {
  static const SevenPhaseVariant variant;
  return variant;
}

solver::GaitModel sevenPhaseModel(const params::GaitParameters& parameters) {
  return solver::GaitModel(parameters, sevenPhaseVariant());
}

} // namespace gaitscope::test_support
