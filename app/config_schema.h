#pragma once
// Private to the app: the table of configuration keys (JSON paths), their types, units and
// where each lands in gaitscope::GaitParameters. Type checks live here, at the user's edge;
// ranges and feasibility are checked by core (GaitModel).

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "gaitscope/parameters.h"

namespace gaitscope::app::config {

/// The JSON types a key accepts.
enum class ValueKind {
  Number,          ///< any JSON number
  Integer,         ///< a JSON integer that fits in an int
  OptionalInteger, ///< an integer or null
  Choice,          ///< one of a fixed set of strings
};

/// One leaf key of the configuration.
struct KeySpec {
  std::string_view path; ///< JSON path, e.g. "lean.c2"
  ValueKind kind = ValueKind::Number;
  std::string_view unit;                 ///< for messages, e.g. "metres"
  std::vector<std::string_view> choices; ///< for ValueKind::Choice
  /// Stores an already type-checked value; `choiceIndex` is used for Choice keys.
  void (*store)(GaitParameters& parameters, const nlohmann::ordered_json& value,
                std::size_t choiceIndex) = nullptr;
};

/// Every leaf key, in documentation order.
std::span<const KeySpec> configKeys();

/// The leaf key at `path`, or nullptr.
const KeySpec* findKey(std::string_view path);

/// True when `path` names a group of keys ("" is the top level, "lean", "body").
bool isGroup(std::string_view path);

/// The direct children (last path segment) of a group, in documentation order.
std::vector<std::string> childrenOf(std::string_view group);

/// Type-checks `value` for `key` and stores it. Throws UsageError whose message starts
/// with `source` ("config file \"x.json\"" or "--set k=v").
void assignValue(const KeySpec& key, const nlohmann::ordered_json& value,
                 GaitParameters& parameters, const std::string& source);

/// The value as compact JSON text for messages, shortened when long.
std::string describeValue(const nlohmann::ordered_json& value);

} // namespace gaitscope::app::config
