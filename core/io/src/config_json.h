#pragma once
// Private to the app: JSON text to a document, with what nlohmann's plain parse does not
// give: duplicate keys are errors (naming the key and both positions), a number too large
// for a double names its key and position, and integer literals beyond 64 bits keep their
// text so messages can show them exactly. Every error is a UsageError starting with
// `source`.

#include <map>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace gaitscope::io::config {

/// A parsed JSON text.
struct JsonDocument {
  nlohmann::ordered_json value;
  /// Integer literals too large for 64 bits (stored in `value` as doubles), by JSON path
  /// ("cycles", "body.arm_length"), with their text as written.
  std::map<std::string, std::string> hugeIntegers;
};

/// Parses `text`. `basePath` is the key path of the whole text ("" for a file, the key of a
/// `--set`). Throws UsageError: "<source>: malformed JSON at line L, column C: …", a
/// duplicate key, a number out of the range of a double, or nesting deeper than any
/// configuration needs.
JsonDocument parseJson(std::string_view text, const std::string& source,
                       const std::string& basePath = "");

/// For `--set key=VALUE`: the value as JSON, or nothing when it is not JSON (a bare word
/// such as `left`). Duplicate keys and numbers out of range still throw UsageError.
std::optional<JsonDocument> parseJsonValue(std::string_view text, const std::string& source,
                                           const std::string& basePath);

} // namespace gaitscope::io::config
