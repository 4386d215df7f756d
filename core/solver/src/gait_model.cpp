#include "gaitscope/solver/gait_model.h"

#include "gaitscope/params/units.h"

using namespace gaitscope::params;

namespace gaitscope::solver {
namespace {

/// The built-in variant `parameters.model` names; throws the `model` key's issue (with any
/// other range issue) when there is none.
const ModelVariant& namedVariant(const GaitParameters& parameters) {
  if (const ModelVariant* variant = findVariant(parameters.model))
    return *variant;
  throw ParameterError(rangeIssues(parameters));
}

} // namespace

std::vector<ParameterIssue> validateParameters(const GaitParameters& parameters) {
  if (const ModelVariant* variant = findVariant(parameters.model))
    return variant->validate(parameters);
  return rangeIssues(parameters); // the model key's own issue among them
}

GaitModel::GaitModel(const GaitParameters& parameters)
    : GaitModel(parameters, namedVariant(parameters)) {}

GaitModel::GaitModel(const GaitParameters& parameters, const ModelVariant& variant)
    : parameters_(parameters), variant_(&variant) {
  auto issues = variant.validate(parameters_);
  if (!issues.empty()) {
    throw ParameterError(std::move(issues));
  }
  cycle_ = std::make_shared<const CyclePhases>(variant.cycle(parameters_));
}

double GaitModel::thetaMaxRad() const {
  return radians(parameters_.thetaMaxDeg);
}

int GaitModel::expectedFrameCount() const {
  // Validation keeps the whole walk within an int.
  return static_cast<int>(walkFrameCount(parameters_, *cycle_));
}

} // namespace gaitscope::solver
