#pragma once
// Private to the app: the configuration keys `fit` may search over, read from core's key
// table (path, kind, range: gaitscope/keys.h), and the parsing of `--keys K1,K2,...`.

#include <string>
#include <string_view>
#include <vector>

#include "gaitscope/params/keys.h"
#include "gaitscope/params/parameters.h"

namespace gaitscope::fit {

/// One real-valued configuration key as the search sees it.
struct FitKey {
  const params::ConfigKey* key = nullptr; ///< its row of core's key table
  std::string path;                       ///< JSON path, e.g. "lean.c2"
  std::string unit;                       ///< e.g. "degrees per second"
  std::string allowed;                    ///< the allowed range in words, for messages
  double lower = 0.0;                     ///< lowest value the search may try (inside the range)
  double upper = 0.0;                     ///< highest value the search may try

  double get(const params::GaitParameters& parameters) const;
  void set(params::GaitParameters& parameters, double value) const;
};

/// The keys searched when --keys is not given.
const std::vector<std::string>& defaultFitKeyPaths();

/// The keys of a comma-separated list, in its order. Throws FitError naming the entry for
/// an empty entry, an unknown key (with the closest known key), a key that is not a real
/// number (a word, an integer) or has nothing to search (a fixed value), or a repeated key.
std::vector<FitKey> parseFitKeys(std::string_view list);

/// The keys of `paths` (see parseFitKeys).
std::vector<FitKey> fitKeys(const std::vector<std::string>& paths);

} // namespace gaitscope::fit
