#include "gaitscope/parameters.h"

#include <numbers>

namespace gaitscope {

std::string ParameterIssue::message() const {
  return field + " = " + value + ": " + reason + " (allowed: " + allowed + ")";
}

namespace {
std::string joinMessages(const std::vector<ParameterIssue>& issues) {
  std::string text = "invalid parameters:";
  for (const auto& issue : issues) {
    text += "\n  " + issue.message();
  }
  return text;
}
} // namespace

ParameterError::ParameterError(std::vector<ParameterIssue> issues)
    : std::invalid_argument(joinMessages(issues)), issues_(std::move(issues)) {}

GaitModel::GaitModel(const GaitParameters& parameters) : parameters_(parameters) {
  auto issues = validateParameters(parameters_);
  if (!issues.empty()) {
    throw ParameterError(std::move(issues));
  }
}

double GaitModel::thetaMaxRad() const {
  return parameters_.thetaMaxDeg * std::numbers::pi / 180.0;
}

const char* toString(WalkDirection direction) {
  return direction == WalkDirection::Left ? "left" : "right";
}

const char* toString(SolverMode mode) {
  return mode == SolverMode::Paper ? "paper" : "corrected";
}

} // namespace gaitscope
