#pragma once
// Nested JSON from dotted paths ("legs.right.stances"): the one way a flat list of named
// values (the metric table) becomes the objects `check --json` prints.

#include <string_view>

#include <nlohmann/json.hpp>

namespace gaitscope::io {

/// Sets `document` at the dotted `path` to `value`, creating the objects on the way. With
/// an ordered_json, keys keep the order in which paths are first set.
void setAtDottedPath(nlohmann::ordered_json& document, std::string_view path,
                     nlohmann::ordered_json value);

} // namespace gaitscope::io
