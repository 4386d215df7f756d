// The keys `fit` may search: the real-valued keys of core's key table (gaitscope/keys.h)
// with a range to search in.
#include "gaitscope/fit/fit_keys.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "gaitscope/fit/fit_error.h"
#include "gaitscope/params/keys.h"
#include "gaitscope/params/suggestion.h"

using namespace gaitscope::params;

namespace gaitscope::fit {
namespace {

std::string inQuotes(std::string_view text) {
  return "\"" + std::string(text) + "\"";
}

/// A key the search can move: a real number with a range that is not a single value.
bool searchable(const ConfigKey& key) {
  return key.kind == KeyKind::Number &&
         !(key.minimum && key.maximum && *key.minimum == *key.maximum);
}

/// The searchable keys, for messages.
std::string searchableKeyList() {
  std::string list;
  for (const ConfigKey& key : configKeys())
    if (searchable(key))
      list.append(list.empty() ? "" : ", ").append(key.path);
  return list;
}

[[noreturn]] void badKey(std::string_view path, const std::string& problem) {
  throw FitError(FitError::Input::Keys, ": " + inQuotes(path) + " " + problem);
}

/// The closed interval the search may try: the allowed range, an open end moved to the
/// nearest double inside it. Every searchable key has both bounds.
std::pair<double, double> searchBounds(const ConfigKey& key) {
  double lower = *key.minimum, upper = *key.maximum;
  if (key.minimumExclusive)
    lower = std::nextafter(lower, upper);
  if (key.maximumExclusive)
    upper = std::nextafter(upper, lower);
  return {lower, upper};
}

FitKey resolve(std::string_view path) {
  const ConfigKey* key = findConfigKey(path);
  if (!key) {
    std::string message = "is not a configuration key (allowed: " + searchableKeyList() + ")";
    if (const std::string suggestion = closestConfigKey(path); !suggestion.empty())
      message += "; did you mean " + inQuotes(suggestion) + "?";
    badKey(path, message);
  }
  if (key->kind != KeyKind::Number)
    badKey(path, "is not a real-valued key (kind: " + std::string(kindName(key->kind)) +
                     "; fit searches real numbers; allowed: " + searchableKeyList() + ")");
  if (!searchable(*key))
    badKey(path, "is fixed (allowed: " + describeAllowed(*key) + "): there is nothing to search");
  if (!key->minimum || !key->maximum)
    badKey(path, "has no bounded range to search (allowed: " + describeAllowed(*key) + ")");
  FitKey fit;
  fit.key = key;
  fit.path = std::string(key->path);
  fit.unit = std::string(key->unit);
  fit.allowed = describeAllowed(*key);
  std::tie(fit.lower, fit.upper) = searchBounds(*key);
  return fit;
}

std::string trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos)
    return {};
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

} // namespace

double FitKey::get(const GaitParameters& parameters) const {
  return numericValue(*key, parameters);
}

void FitKey::set(GaitParameters& parameters, double value) const {
  setNumericValue(*key, parameters, value);
}

const std::vector<std::string>& defaultFitKeyPaths() {
  static const std::vector<std::string> paths = {
      "theta_max_deg", "step_length", "lean.c1", "lean.c2", "swing_dtheta_deg", "swing_dzeta_deg"};
  return paths;
}

std::vector<FitKey> fitKeys(const std::vector<std::string>& paths) {
  std::vector<FitKey> keys;
  for (const std::string& path : paths) {
    if (std::any_of(keys.begin(), keys.end(), [&](const FitKey& k) { return k.path == path; }))
      badKey(path, "is listed twice");
    keys.push_back(resolve(path));
  }
  return keys;
}

std::vector<FitKey> parseFitKeys(std::string_view list) {
  std::vector<std::string> paths;
  std::size_t start = 0;
  while (true) {
    const auto comma = list.find(',', start);
    const std::string entry = trimmed(list.substr(start, comma - start));
    if (entry.empty())
      throw FitError(FitError::Input::Keys,
                     " " + inQuotes(list) + ": entry " + std::to_string(paths.size() + 1) +
                         " is empty; expected key paths separated by commas, e.g. "
                         "theta_max_deg,lean.c2");
    paths.push_back(entry);
    if (comma == std::string_view::npos)
      break;
    start = comma + 1;
  }
  return fitKeys(paths);
}

} // namespace gaitscope::fit
