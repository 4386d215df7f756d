// A whole configuration as key=value text (gaitscope/params/keys.h), for atlas files.
#include "atlas_keys.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "gaitscope/params/keys.h"

using namespace gaitscope::params;

namespace gaitscope::sweep::atlas_detail {
namespace {

template <typename Number> std::optional<Number> parse(std::string_view text) {
  Number value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    return std::nullopt;
  return value;
}

} // namespace

std::vector<std::pair<std::string, std::string>>
describeConfiguration(const GaitParameters& parameters) {
  std::vector<std::pair<std::string, std::string>> entries;
  for (const ConfigKey& key : configKeys())
    entries.emplace_back(std::string(key.path), formatValue(key.get(parameters)));
  return entries;
}

void applyConfigurationEntry(GaitParameters& parameters, std::string_view path,
                             std::string_view text) {
  const ConfigKey* key = findConfigKey(path);
  if (!key)
    throw std::invalid_argument("unknown configuration key \"" + std::string(path) + "\"");
  const auto fail = [&] {
    throw std::invalid_argument("key \"" + std::string(path) + "\" cannot be '" +
                                std::string(text) + "' (allowed: " + describeAllowed(*key) + ")");
  };
  KeyValue value;
  switch (key->kind) {
  case KeyKind::Number:
    if (const auto number = parse<double>(text))
      value = *number;
    else
      fail();
    break;
  case KeyKind::Integer:
    if (const auto number = parse<int>(text))
      value = *number;
    else
      fail();
    break;
  case KeyKind::NullableInteger:
    if (text == "null")
      value = std::optional<int>();
    else if (const auto number = parse<int>(text))
      value = std::optional<int>(*number);
    else
      fail();
    break;
  case KeyKind::Word:
    if (std::find(key->choices.begin(), key->choices.end(), text) == key->choices.end())
      fail();
    value = std::string(text);
    break;
  }
  key->set(parameters, value);
}

} // namespace gaitscope::sweep::atlas_detail
