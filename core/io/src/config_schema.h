#pragma once
// Private to the app: the configuration keys seen from JSON. The keys themselves (paths,
// kinds, units, ranges, the member each sets) are core's table (gaitscope/keys.h); this is
// the edge that turns JSON values into key values, with the type checks and their messages.
// Ranges and feasibility are checked by core (GaitModel).

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "gaitscope/params/keys.h"
#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/gait_model.h"

namespace gaitscope::io::config {

/// Type-checks `value` for `key` and stores it. Throws UsageError whose message starts
/// with `source` ("config file \"x.json\"" or "--set k=v").
void assignValue(const params::ConfigKey& key, const nlohmann::ordered_json& value,
                 params::GaitParameters& parameters, const std::string& source);

/// The value as compact JSON text for messages, shortened when long (at a character
/// boundary); bytes that are not UTF-8 are shown as U+FFFD.
std::string describeValue(const nlohmann::ordered_json& value);

} // namespace gaitscope::io::config
