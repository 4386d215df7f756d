#pragma once
// The seed model: the paper's seven states (States 1–6 the gait cycle, State 0 the rest,
// stop and turn every variant shares), with the corrected and the paper solver. Private to
// the solver library; users reach it through the registry (findVariant("seed")).

#include <memory>
#include <vector>

#include <glm/vec2.hpp>

#include "gaitscope/solver/gait_model.h"
#include "gaitscope/solver/model_variant.h"
#include "walk_body.h"

namespace gaitscope::solver::seed {

/// The variant (one instance, for the registry).
const ModelVariant& seedVariant();

/// What each phase of the seed does, for both solvers: lift (1/4), step (2/5), pivot (3/6).
class SeedStepper final : public PhaseStepper {
public:
  explicit SeedStepper(const params::GaitParameters& p);
  std::unique_ptr<PhaseStepper> clone() const override {
    return std::make_unique<SeedStepper>(*this);
  }
  void step(WalkBody& body, int phase, int frameInPhase) override;

private:
  static constexpr int R = WalkBody::R;
  static constexpr int L = WalkBody::L;

  /// States 1/4: lift `swing` to θmax with the shank vertical; the hip stays.
  void lift(WalkBody& body, int swing, int k) const;
  /// States 2/5: the stance leg leans by α(t), the swing foot steps to s ahead.
  void takeStep(WalkBody& body, int swing, int k) const;
  /// States 3/6: pivot over the landed foot while it straightens; pull the other leg.
  void pivot(WalkBody& body, int stance, int k) const;
  /// Paper solver: one open-loop inverse-Jacobian update, no correction.
  void paperStep(WalkBody& body, int side, glm::dvec2 tipDelta,
                 glm::dvec2 commandedFootOverHip) const;

  int n_;      ///< steps_per_state, frames of every phase
  bool paper_; ///< solver = paper
  // Tables of States 2/5, indexed by the frame in the state (0…N): the lean and the
  // stepping path do not depend on where the body is.
  std::vector<glm::dvec2> stepHipOverStance_;
  std::vector<glm::dvec2> stepFootOverStance_;
  std::vector<LegAngles> stepStanceAngles_;
  std::vector<detail::LegTrig> stepStanceTrig_;
  glm::dvec2 liftedFoot_{0.0}; ///< foot over hip in the lifted pose
};

/// Every planned target of one cycle in reach, above the ground and within the knee's
/// limit: the first check that fails (seed_feasibility.cpp).
std::vector<params::ParameterIssue> feasibilityIssues(const params::GaitParameters& p);

} // namespace gaitscope::solver::seed
