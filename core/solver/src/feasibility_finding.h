#pragma once
// What a model variant's feasibility check found, and which key it blames: every variant
// (variants/*/…_feasibility.cpp) words its refusals this way.
#include <functional>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gaitscope/params/parameters.h"

namespace gaitscope::solver {

/// A failed feasibility check: the keys it involves (its own key first), what is allowed
/// and why the parameters fail it.
struct FeasibilityFinding {
  std::vector<std::string_view> keys;
  std::string allowed, reason;
};

/// The keys of a check: its own first, then the shared groups (each key once, in order).
std::vector<std::string_view>
involving(std::initializer_list<std::string_view> own,
          std::initializer_list<std::span<const std::string_view>> groups = {});

/// A derived quantity for a message (an angle reached, a distance): six significant digits.
std::string formatDerived(double value);

/// The issue of a failed check. The key named first is the likeliest culprit: a key whose
/// default value alone would make the check pass (steps_per_state = 2 is what makes the
/// step unreachable, not step_length); then the other keys changed from their defaults; the
/// check's own key always stays in the list. `passes` says whether the check passes on
/// parameters with one key reset to its default.
params::ParameterIssue
blameFinding(const params::GaitParameters& p, const FeasibilityFinding& finding,
             const std::function<bool(const params::GaitParameters&)>& passes);

} // namespace gaitscope::solver
