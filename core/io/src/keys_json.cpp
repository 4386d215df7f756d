// The key table as JSON (`gaitscope keys --json`).
#include <optional>

#include "gaitscope/io/key_json.h"

using namespace gaitscope::params;

namespace gaitscope::io {
namespace {

using Json = nlohmann::ordered_json;

/// A bound as JSON: an integer for the integer kinds, a number otherwise, null when none.
Json boundJson(const ConfigKey& key, const std::optional<double>& bound) {
  if (!bound)
    return nullptr;
  if (key.kind == KeyKind::Integer || key.kind == KeyKind::NullableInteger)
    return static_cast<int>(*bound);
  return *bound;
}

std::string_view jsonKind(KeyKind kind) {
  return kind == KeyKind::NullableInteger ? "nullable_integer" : kindName(kind);
}

} // namespace

std::string keyAllowedText(const ConfigKey& key) {
  std::string text = describeAllowed(key);
  if (!key.alsoChecked.empty())
    text.append(", and ").append(key.alsoChecked);
  return text;
}

Json keysJson() {
  Json keys = Json::array();
  for (const ConfigKey& key : configKeys()) {
    Json choices = nullptr;
    if (key.kind == KeyKind::Word) {
      choices = Json::array();
      for (std::string_view choice : key.choices)
        choices.push_back(choice);
    }
    keys.push_back({{"key", key.path},
                    {"kind", jsonKind(key.kind)},
                    {"unit", key.unit},
                    {"default", config::toJson(defaultValue(key))},
                    {"minimum", boundJson(key, key.minimum)},
                    {"maximum", boundJson(key, key.maximum)},
                    {"minimum_exclusive", key.minimumExclusive},
                    {"maximum_exclusive", key.maximumExclusive},
                    {"choices", choices},
                    {"meaning", key.meaning},
                    {"allowed", keyAllowedText(key)}});
  }
  return keys;
}

} // namespace gaitscope::io
