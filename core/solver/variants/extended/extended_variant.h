#pragma once
// The extended model: per half cycle a double support (both feet planted, the pelvis moving
// on while the leading knee flexes into loading response) and a single support (the stance
// leg on Hermite curves, the other leg swinging through its knee peak), with its own start
// from rest and stop (docs/model.md, "The extended model"). Private to the solver library;
// users reach it through the registry (findVariant("extended")).

#include <memory>
#include <vector>

#include "extended_plan.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope/solver/model_variant.h"
#include "walk_body.h"

namespace gaitscope::solver::extended {

/// The variant (one instance, for the registry).
const ModelVariant& extendedVariant();

/// The phases of the cycle, FrameData::state while walking.
enum PhaseNumber : int {
  kRightLeads = 1,  ///< double support, the right foot leading (it has just struck)
  kRightStance = 2, ///< single support on the right foot, the left one swinging
  kLeftLeads = 3,   ///< double support, the left foot leading
  kLeftStance = 4,  ///< single support on the left foot, the right one swinging
};

/// The legs in each phase, the start from rest and the stop, tracking the plan's targets.
class ExtendedStepper final : public PhaseStepper {
public:
  /// `p` must be validated for the extended model.
  explicit ExtendedStepper(const params::GaitParameters& p);
  std::unique_ptr<PhaseStepper> clone() const override {
    return std::make_unique<ExtendedStepper>(*this);
  }
  void step(WalkBody& body, int phase, int frameInPhase) override;
  void start(WalkBody& body, int frameInStart) override;
  void stop(WalkBody& body, int settling, int frameInStop) override;

private:
  /// Double support: the hip on its planned path over the leading foot, both legs solved.
  void doubleSupport(WalkBody& body, int lead, int k) const;
  /// Single support: the stance leg on its curves, the hip on it, the swing foot tracked.
  void singleSupport(WalkBody& body, int stance, int j) const;

  std::shared_ptr<const ExtendedPlan> plan_; ///< immutable, shared by copies
};

/// The first planned target of a cycle, start or stop that is out of reach, through the
/// ground, too fast or bends a knee backward (extended_feasibility.cpp); empty when none.
std::vector<params::ParameterIssue> feasibilityIssues(const params::GaitParameters& p);

} // namespace gaitscope::solver::extended
