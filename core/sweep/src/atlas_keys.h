#pragma once
// The atlas's view of the configuration keys: find a swept key, know whether it is an
// integer key, set its value, write and read a whole configuration as text. Everything the
// atlas knows about keys goes through here.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gaitscope/params/parameters.h"

namespace gaitscope::sweep::atlas_detail {

/// A configuration key that can be swept (a number or an integer).
struct NumericKey {
  std::string path;
  bool integer = false;
  std::string unit;
};

/// The numeric key at `path`; nullopt otherwise, with `why` saying so and listing the
/// numeric keys.
std::optional<NumericKey> findNumericKey(std::string_view path, std::string& why);

double readNumericKey(const params::GaitParameters& parameters, std::string_view path);
void writeNumericKey(params::GaitParameters& parameters, std::string_view path, double value);

/// Every key of `parameters` as (path, value text), in the key table's order; the text
/// reads back exactly with applyConfigurationEntry.
std::vector<std::pair<std::string, std::string>>
describeConfiguration(const params::GaitParameters& parameters);
/// Sets one key from its text; throws std::invalid_argument naming the key otherwise.
void applyConfigurationEntry(params::GaitParameters& parameters, std::string_view path,
                             std::string_view text);

} // namespace gaitscope::sweep::atlas_detail
