#pragma once
/// @file suggestion.h
/// "Did you mean …?" for every name a user types (options, configuration keys, metrics), and
/// the key table seen as a tree of groups ("lean", "body") for the messages about keys.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace gaitscope::params {

/// Levenshtein distance (insertions, deletions, substitutions each cost 1).
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `typed`, or "" when none is within a third of its letters
/// (at least `minimumAllowed` edits); a candidate that is `typed` with a suffix after '_'
/// (a unit left out: "theta_max" for "theta_max_deg") counts as one edit. Ties go to the
/// earlier candidate.
std::string closestName(std::string_view typed, const std::vector<std::string>& candidates,
                        std::size_t minimumAllowed = 1);

/// True when `path` names a group of keys ("" is the top level, "lean", "body").
bool isKeyGroup(std::string_view path);

/// The direct children (last path segment) of a group, in documentation order.
std::vector<std::string> keyGroupChildren(std::string_view group);

/// `group` + "." + `key`, or `key` at the top level.
std::string joinKeyPath(std::string_view group, std::string_view key);

/// The known key path closest to an unknown one (the same name in another group, else a
/// near miss at the same level), or empty: the "did you mean" of every message about a key.
std::string closestConfigKey(std::string_view unknownPath);

/// The known key closest to `unknownPath` typed inside `group` (a key of that name in any
/// group, else a near miss among the group's children), or empty.
std::string closestKeyIn(std::string_view group, std::string_view unknownPath);

} // namespace gaitscope::params
