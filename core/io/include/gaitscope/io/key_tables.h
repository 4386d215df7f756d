#pragma once
/// @file key_tables.h
/// The key table (params/keys.h) as `gaitscope keys` prints it: an aligned text table, one
/// JSON array and the Markdown table of docs/configuration.md (a test checks that the docs
/// hold exactly this text).

#include <string>

#include <nlohmann/json.hpp>

namespace gaitscope::io {

/// KEY, KIND, DEFAULT, ALLOWED, MEANING, columns aligned for a terminal (UTF-8 aware).
std::string keysText();

/// One object per key: key, kind, unit, default, minimum, maximum, minimum_exclusive,
/// maximum_exclusive, choices, meaning, allowed.
nlohmann::ordered_json keysJson();

/// | Key | Meaning | Kind | Unit | Default | Allowed |, one row per key; each line ends in
/// '\n'.
std::string keysMarkdown();

} // namespace gaitscope::io
