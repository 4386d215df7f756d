#pragma once
// A whole configuration as key=value text, as the atlas stores it (its numeric keys go
// through params::NumericKey).

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gaitscope/params/parameters.h"

namespace gaitscope::sweep::atlas_detail {

/// Every key of `parameters` as (path, value text), in the key table's order; the text
/// reads back exactly with applyConfigurationEntry.
std::vector<std::pair<std::string, std::string>>
describeConfiguration(const params::GaitParameters& parameters);
/// Sets one key from its text; throws std::invalid_argument naming the key otherwise.
void applyConfigurationEntry(params::GaitParameters& parameters, std::string_view path,
                             std::string_view text);

} // namespace gaitscope::sweep::atlas_detail
