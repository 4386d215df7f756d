#include "feasibility_finding.h"

#include <algorithm>
#include <cstdio>

#include "gaitscope/params/keys.h"

namespace gaitscope::solver {

using params::ConfigKey;

std::vector<std::string_view>
involving(std::initializer_list<std::string_view> own,
          std::initializer_list<std::span<const std::string_view>> groups) {
  std::vector<std::string_view> keys(own);
  for (const auto& group : groups)
    for (std::string_view key : group)
      if (std::find(keys.begin(), keys.end(), key) == keys.end())
        keys.push_back(key);
  return keys;
}

std::string formatDerived(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

params::ParameterIssue
blameFinding(const params::GaitParameters& p, const FeasibilityFinding& finding,
             const std::function<bool(const params::GaitParameters&)>& passes) {
  std::vector<const ConfigKey*> fixers, changed, unchanged;
  for (std::string_view path : finding.keys) {
    const ConfigKey& key = *params::findConfigKey(path);
    const params::KeyValue original = params::defaultValue(key);
    if (key.get(p) == original) {
      if (path == finding.keys.front())
        unchanged.push_back(&key);
      continue;
    }
    params::GaitParameters reset = p;
    key.set(reset, original);
    (passes(reset) ? fixers : changed).push_back(&key);
  }
  std::vector<const ConfigKey*> order = fixers;
  order.insert(order.end(), changed.begin(), changed.end());
  order.insert(order.end(), unchanged.begin(), unchanged.end());
  params::ParameterIssue issue{std::string(order.front()->path),
                               params::formatValue(order.front()->get(p)),
                               finding.allowed,
                               finding.reason,
                               {}};
  for (std::size_t i = 1; i < order.size(); ++i)
    issue.alsoInvolved.push_back(
        {std::string(order[i]->path), params::formatValue(order[i]->get(p))});
  return issue;
}

} // namespace gaitscope::solver
