#include "gaitscope/solver/gait_model.h"

#include "gaitscope/params/units.h"

using namespace gaitscope::params;

namespace gaitscope::solver {

GaitModel::GaitModel(const params::GaitParameters& parameters) : parameters_(parameters) {
  auto issues = validateParameters(parameters_);
  if (!issues.empty()) {
    throw params::ParameterError(std::move(issues));
  }
}

double GaitModel::thetaMaxRad() const {
  return params::radians(parameters_.thetaMaxDeg);
}

} // namespace gaitscope::solver
