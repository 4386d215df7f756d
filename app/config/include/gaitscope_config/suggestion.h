#pragma once
// "Did you mean …?" for every name a user types: options, configuration keys, metrics.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace gaitscope::app {

/// Levenshtein distance (insertions, deletions, substitutions each cost 1).
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `typed`, or "" when none is within a third of its letters
/// (at least `minimumAllowed` edits); a candidate that is `typed` with a suffix after '_'
/// (a unit left out: "theta_max" for "theta_max_deg") counts as one edit. Ties go to the
/// earlier candidate.
std::string closestName(std::string_view typed, const std::vector<std::string>& candidates,
                        std::size_t minimumAllowed = 1);

} // namespace gaitscope::app
