#include "gaitscope_config/suggestion.h"

#include <algorithm>

namespace gaitscope::app {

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

} // namespace gaitscope::app
