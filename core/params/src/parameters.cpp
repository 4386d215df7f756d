#include "gaitscope/params/parameters.h"

#include <algorithm>

namespace gaitscope::params {

std::string ParameterIssue::message() const {
  std::string text = field + " = " + value;
  for (std::size_t i = 0; i < alsoInvolved.size(); ++i)
    text += (i == 0 ? " (with " : ", ") + alsoInvolved[i].field + " = " + alsoInvolved[i].value;
  if (!alsoInvolved.empty())
    text += ")";
  return text + ": " + reason + " (allowed: " + allowed + ")";
}

void ParameterIssue::preferKeys(const std::vector<std::string>& preferred) {
  std::vector<KeySetting> keys = {{field, value}};
  keys.insert(keys.end(), alsoInvolved.begin(), alsoInvolved.end());
  // The last preferred key first to the front, so the first preferred ends up first.
  for (auto key = preferred.rbegin(); key != preferred.rend(); ++key) {
    const auto found = std::find_if(
        keys.begin(), keys.end(), [&](const KeySetting& setting) { return setting.field == *key; });
    if (found != keys.end())
      std::rotate(keys.begin(), found, found + 1);
  }
  field = keys.front().field;
  value = keys.front().value;
  alsoInvolved.assign(keys.begin() + 1, keys.end());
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

const char* toString(WalkDirection direction) {
  return direction == WalkDirection::Left ? "left" : "right";
}

const char* toString(SolverMode mode) {
  return mode == SolverMode::Paper ? "paper" : "corrected";
}

} // namespace gaitscope::params
