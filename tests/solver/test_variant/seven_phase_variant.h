#pragma once
// A walking model for tests only, not registered for users: the seed's kinematics with a
// seventh phase, a hold on both feet after the right foot lands, shorter than the others.
// It has phases of unequal length, another number of them, other names and labels and a
// double support the seed lacks, so whatever runs it right (check, metrics, gait events,
// the chart's bands, the viewer's timeline) knows no phase number of the seed.

#include <algorithm>
#include <memory>
#include <string_view>
#include <vector>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope/solver/model_variant.h"

namespace gaitscope::test_support {

class SevenPhaseVariant final : public solver::ModelVariant {
public:
  std::string_view name() const override { return "seven-phase-test"; }
  std::string_view meaning() const override {
    return "the seed with a hold on both feet after the right foot lands (tests only)";
  }
  solver::CyclePhases cycle(const params::GaitParameters& p) const override;
  std::unique_ptr<solver::PhaseStepper> stepper(const solver::GaitModel& model) const override;

  /// Frames of the hold (phase 3): a third of steps_per_state, at least one.
  static int holdFrames(const params::GaitParameters& p) {
    return std::max(1, p.stepsPerState / 3);
  }
  /// The seed's phase (State 1–6) that a phase of this variant walks, 0 for the hold.
  static int seedPhaseOf(int phase) { return phase < 3 ? phase : phase == 3 ? 0 : phase - 1; }

protected:
  std::vector<params::ParameterIssue>
  feasibilityIssues(const params::GaitParameters& p) const override;
};

/// The one instance the tests share (a variant must outlive its models).
const SevenPhaseVariant& sevenPhaseVariant();

/// A validated model of `parameters` walked by the test variant.
solver::GaitModel sevenPhaseModel(const params::GaitParameters& parameters = {});

} // namespace gaitscope::test_support
