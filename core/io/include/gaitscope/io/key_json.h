#pragma once
/// @file key_json.h
/// Key values and the key table as JSON: `gaitscope keys --json`, `gaitscope.keys()` in Python.

#include <string>

#include <nlohmann/json.hpp>

#include "gaitscope/params/keys.h"

namespace gaitscope::io::config {

/// A key value as JSON: a number, an integer, a string or null.
nlohmann::ordered_json toJson(const params::KeyValue& value);

} // namespace gaitscope::io::config

namespace gaitscope::io {

/// What a key allows, then what validation checks with other keys: the `allowed` text of
/// `gaitscope keys` ("0 < value ≤ 3 metres, and reachable with the lean").
std::string keyAllowedText(const params::ConfigKey& key);

/// `gaitscope keys --json`: one object per key of the key table, in its order (key, kind,
/// unit, default, minimum, maximum, minimum_exclusive, maximum_exclusive, choices, meaning,
/// allowed).
nlohmann::ordered_json keysJson();

} // namespace gaitscope::io
