#pragma once
/// @file fit_keys.h
/// The configuration keys `fit` may search over (real-valued numeric keys with a range,
/// params::NumericKey), and the parsing of a list of them ("theta_max_deg,lean.c2").

#include <string>
#include <string_view>
#include <vector>

#include "gaitscope/params/numeric_key.h"
#include "gaitscope/params/parameters.h"

namespace gaitscope::fit {

/// One real-valued configuration key as the search sees it.
struct FitKey {
  params::NumericKey key; ///< path, unit, allowed range, get and set
  double lower = 0.0;     ///< lowest value the search may try (inside the range)
  double upper = 0.0;     ///< highest value the search may try

  double get(const params::GaitParameters& parameters) const { return key.get(parameters); }
  void set(params::GaitParameters& parameters, double value) const { key.set(parameters, value); }
};

/// The keys searched when the caller names none, for walks of `model` (a word of the
/// `model` key): the key table's rows marked fitByDefault that the model reads, in table
/// order.
std::vector<std::string> defaultFitKeyPaths(std::string_view model = params::kModelWords[0]);

/// The keys of a comma-separated list, in its order. Throws FitError naming the entry for
/// an empty entry, an unknown key (with the closest known key), a key that is not a real
/// number (a word, an integer) or has nothing to search (a fixed value), or a repeated key.
std::vector<FitKey> parseFitKeys(std::string_view list);

/// The keys of `paths` (see parseFitKeys).
std::vector<FitKey> fitKeys(const std::vector<std::string>& paths);

/// Throws FitError naming the first of `keys` that walks of `model` do not read (a key of
/// another model changes nothing there), with the model's default keys as the allowed ones.
void requireKeysOfModel(const std::vector<FitKey>& keys, std::string_view model);

} // namespace gaitscope::fit
