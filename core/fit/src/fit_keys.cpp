// The keys `fit` may search: the real-valued numeric keys (params::NumericKey) with a range
// to search in.
#include "gaitscope/fit/fit_keys.h"

#include <algorithm>

#include "gaitscope/fit/fit_error.h"
#include "gaitscope/params/keys.h"
#include "gaitscope/params/numeric_key.h"

using namespace gaitscope::params;

namespace gaitscope::fit {
namespace {

std::string inQuotes(std::string_view text) {
  return "\"" + std::string(text) + "\"";
}

/// A key the search can move: a real number with a range that is not a single value.
bool searchable(const NumericKey& key) {
  return !key.integer() && !key.fixed();
}

/// The searchable keys, for messages.
std::string searchableKeyList() {
  std::string list;
  for (const NumericKey& key : NumericKey::all())
    if (searchable(key))
      list.append(list.empty() ? "" : ", ").append(key.path());
  return list;
}

[[noreturn]] void badKey(std::string_view path, const std::string& problem) {
  throw FitError(FitError::Input::Keys, ": " + inQuotes(path) + " " + problem);
}

[[noreturn]] void notRealValued(std::string_view path, const ConfigKey& key) {
  badKey(path, "is not a real-valued key (kind: " + std::string(kindName(key.kind)) +
                   "; fit searches real numbers; allowed: " + searchableKeyList() + ")");
}

NumericKey numericKeyAt(std::string_view path) {
  try {
    return NumericKey::at(path);
  } catch (const NumericKeyError& e) {
    if (e.reason() == NumericKeyError::Reason::NotNumeric)
      notRealValued(path, *e.key());
    std::string message = "is not a configuration key (allowed: " + searchableKeyList() + ")";
    if (!e.suggestion().empty())
      message += "; did you mean " + inQuotes(e.suggestion()) + "?";
    badKey(path, message);
  }
}

FitKey resolve(std::string_view path) {
  const NumericKey key = numericKeyAt(path);
  if (key.integer())
    notRealValued(path, key.key());
  if (key.fixed())
    badKey(path, "is fixed (allowed: " + key.allowed() + "): there is nothing to search");
  const auto bounds = key.bounds();
  if (!bounds)
    badKey(path, "has no bounded range to search (allowed: " + key.allowed() + ")");
  return FitKey{key, bounds->lower, bounds->upper};
}

std::string trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos)
    return {};
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

} // namespace

std::vector<std::string> defaultFitKeyPaths(std::string_view model) {
  std::vector<std::string> paths;
  for (const ConfigKey& key : configKeys())
    if (key.fitByDefault && appliesTo(key, model))
      paths.emplace_back(key.path);
  return paths;
}

std::vector<FitKey> fitKeys(const std::vector<std::string>& paths) {
  std::vector<FitKey> keys;
  for (const std::string& path : paths) {
    if (std::any_of(keys.begin(), keys.end(),
                    [&](const FitKey& k) { return k.key.path() == path; }))
      badKey(path, "is listed twice");
    keys.push_back(resolve(path));
  }
  return keys;
}

void requireKeysOfModel(const std::vector<FitKey>& keys, std::string_view model) {
  for (const FitKey& key : keys) {
    if (appliesTo(key.key.key(), model))
      continue;
    std::string allowed;
    for (const std::string& path : defaultFitKeyPaths(model))
      allowed.append(allowed.empty() ? "" : ", ").append(path);
    throw FitError(FitError::Input::Keys,
                   ": " + inQuotes(key.key.path()) + " has no effect on a walk of model " +
                       inQuotes(model) + " (it belongs to the " +
                       std::string(modelOf(key.key.key())) + " model; allowed: " + allowed +
                       " or another key of this model)");
  }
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
