#include "gaitscope/params/suggestion.h"

#include <algorithm>

#include "gaitscope/params/keys.h"

namespace gaitscope::params {

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string closestName(std::string_view typed, const std::vector<std::string>& candidates,
                        std::size_t minimumAllowed) {
  std::string best;
  std::size_t bestDistance = std::max(minimumAllowed, typed.size() / 3) + 1;
  for (const std::string& candidate : candidates) {
    // A name typed without its unit suffix ("theta_max" for "theta_max_deg") is one edit off.
    const bool unitLeftOut = typed.size() >= 3 && candidate.size() > typed.size() + 1 &&
                             candidate.starts_with(typed) && candidate[typed.size()] == '_';
    const std::size_t distance = unitLeftOut ? 1 : editDistance(typed, candidate);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = candidate;
    }
  }
  return best;
}

namespace {

std::string lastSegment(std::string_view path) {
  const auto dot = path.rfind('.');
  return std::string(dot == std::string_view::npos ? path : path.substr(dot + 1));
}

} // namespace

bool isKeyGroup(std::string_view path) {
  if (path.empty())
    return true;
  const std::string prefix = std::string(path) + ".";
  const auto keys = configKeys();
  return std::any_of(keys.begin(), keys.end(),
                     [&](const ConfigKey& key) { return key.path.starts_with(prefix); });
}

std::vector<std::string> keyGroupChildren(std::string_view group) {
  const std::string prefix = group.empty() ? std::string() : std::string(group) + ".";
  std::vector<std::string> children;
  for (const ConfigKey& key : configKeys()) {
    if (!key.path.starts_with(prefix))
      continue;
    const std::string_view rest = key.path.substr(prefix.size());
    const std::string child(rest.substr(0, rest.find('.')));
    if (std::find(children.begin(), children.end(), child) == children.end())
      children.push_back(child);
  }
  return children;
}

std::string joinKeyPath(std::string_view group, std::string_view key) {
  return group.empty() ? std::string(key) : std::string(group) + "." + std::string(key);
}

std::string closestConfigKey(std::string_view unknownPath) {
  const auto dot = unknownPath.rfind('.');
  const std::string_view group =
      dot == std::string_view::npos ? std::string_view() : unknownPath.substr(0, dot);
  return closestKeyIn(isKeyGroup(group) ? group : std::string_view(), unknownPath);
}

std::string closestKeyIn(std::string_view group, std::string_view unknownPath) {
  const std::string name = lastSegment(unknownPath);
  for (const ConfigKey& key : configKeys())
    if (lastSegment(key.path) == name)
      return std::string(key.path);
  const std::string child = closestName(name, keyGroupChildren(group));
  return child.empty() ? child : joinKeyPath(group, child);
}

} // namespace gaitscope::params
