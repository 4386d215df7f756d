// The checks every walking model shares: each key's own range (from the key table) and the
// rules between keys that do not depend on how the model walks.
#include <string>
#include <vector>

#include "gaitscope/params/keys.h"
#include "gaitscope/params/parameters.h"

namespace gaitscope::params {
namespace {

/// An issue about `key` with `other` involved, values read through the key table.
ParameterIssue issueOf(std::string_view key, std::string_view other, const GaitParameters& p,
                       std::string allowed, std::string reason) {
  const auto valueOf = [&](std::string_view path) {
    return formatValue(findConfigKey(path)->get(p));
  };
  return ParameterIssue{std::string(key),
                        valueOf(key),
                        std::move(allowed),
                        std::move(reason),
                        {{std::string(other), valueOf(other)}}};
}

} // namespace

std::vector<ParameterIssue> rangeIssues(const GaitParameters& p) {
  std::vector<ParameterIssue> issues;
  for (const ConfigKey& key : configKeys())
    if (auto issue = checkRange(key, p))
      issues.push_back(std::move(*issue));
  if (p.reverseAtCycle && p.cycles == 1) { // cycles < 1 is out of range already
    issues.push_back(issueOf("cycles", "reverse_at_cycle", p,
                             "at least 2 when reverse_at_cycle is set",
                             "there must be a cycle left to walk back"));
  } else if (p.reverseAtCycle && *p.reverseAtCycle >= 1 && p.cycles >= 2 &&
             *p.reverseAtCycle > p.cycles - 1) {
    issues.push_back(issueOf("reverse_at_cycle", "cycles", p,
                             "integer 1 … " + std::to_string(p.cycles - 1) + ", or null",
                             "out of range: the reversal must leave a cycle to walk back"));
  }
  return issues;
}

} // namespace gaitscope::params
