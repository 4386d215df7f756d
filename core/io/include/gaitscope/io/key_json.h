#pragma once
/// @file key_json.h
/// Key values as JSON, for `gaitscope keys --json`.

#include <nlohmann/json.hpp>

#include "gaitscope/params/keys.h"

namespace gaitscope::io::config {

/// A key value as JSON: a number, an integer, a string or null.
nlohmann::ordered_json toJson(const params::KeyValue& value);

} // namespace gaitscope::io::config
