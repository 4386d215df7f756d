// The key table as `gaitscope keys` prints it (key_tables.h).
#include "gaitscope/io/key_tables.h"

#include <algorithm>
#include <string_view>
#include <vector>

#include "gaitscope/io/key_json.h"
#include "gaitscope/params/keys.h"
#include "markdown.h"

using namespace gaitscope::params;

namespace gaitscope::io {
namespace {

using Json = nlohmann::ordered_json;

/// describeAllowed, then what validation checks with other keys.
std::string allowedAndChecked(const ConfigKey& key) {
  std::string text = describeAllowed(key);
  if (!key.alsoChecked.empty())
    text.append(", and ").append(key.alsoChecked);
  return text;
}

/// The default as the user writes it: 0.46, 18, "right", null.
std::string defaultText(const ConfigKey& key) {
  const KeyValue value = defaultValue(key);
  return key.kind == KeyKind::Word ? "\"" + formatValue(value) + "\"" : formatValue(value);
}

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

/// Columns on a terminal: UTF-8 continuation bytes take no column.
std::size_t displayWidth(std::string_view text) {
  std::size_t width = 0;
  for (unsigned char c : text)
    width += (c & 0xC0) != 0x80 ? 1 : 0;
  return width;
}

} // namespace

nlohmann::ordered_json keysJson() {
  Json keys = Json::array();
  for (const ConfigKey& key : configKeys()) {
    Json choices = nullptr;
    if (key.kind == KeyKind::Word) {
      choices = Json::array();
      for (std::string_view choice : key.choices)
        choices.push_back(choice);
    }
    keys.push_back({{"key", key.path},
                    {"model", modelOf(key)},
                    {"kind", jsonKind(key.kind)},
                    {"unit", key.unit},
                    {"default", config::toJson(defaultValue(key))},
                    {"minimum", boundJson(key, key.minimum)},
                    {"maximum", boundJson(key, key.maximum)},
                    {"minimum_exclusive", key.minimumExclusive},
                    {"maximum_exclusive", key.maximumExclusive},
                    {"choices", choices},
                    {"meaning", key.meaning},
                    {"allowed", allowedAndChecked(key)}});
  }
  return keys;
}

std::string keysMarkdown() {
  std::string text = "| Key | Model | Meaning | Kind | Unit | Default | Allowed "
                     "|\n|---|---|---|---|---|---|---|\n";
  for (const ConfigKey& key : configKeys()) {
    text.append("| `")
        .append(key.path)
        .append("` | ")
        .append(modelOf(key))
        .append(" | ")
        .append(detail::markdownCell(key.meaning))
        .append(" | ")
        .append(kindName(key.kind))
        .append(" | ")
        .append(key.unit.empty() ? "—" : key.unit)
        .append(" | `")
        .append(defaultText(key))
        .append("` | ")
        .append(detail::markdownCell(allowedAndChecked(key)))
        .append(" |\n");
  }
  return text;
}

std::string keysText() {
  std::vector<std::vector<std::string>> rows = {
      {"KEY", "MODEL", "KIND", "DEFAULT", "ALLOWED", "MEANING"}};
  for (const ConfigKey& key : configKeys())
    rows.push_back({std::string(key.path), std::string(modelOf(key)),
                    std::string(kindName(key.kind)), defaultText(key), allowedAndChecked(key),
                    std::string(key.meaning)});
  std::vector<std::size_t> widths(rows.front().size(), 0);
  for (const auto& row : rows)
    for (std::size_t i = 0; i < row.size(); ++i)
      widths[i] = std::max(widths[i], displayWidth(row[i]));
  std::string text;
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      text += row[i];
      if (i + 1 < row.size())
        text.append(widths[i] - displayWidth(row[i]) + 2, ' ');
    }
    text += '\n';
  }
  return text;
}

} // namespace gaitscope::io
