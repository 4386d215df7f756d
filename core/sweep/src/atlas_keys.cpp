// The atlas's use of the key table (gaitscope/keys.h): numeric keys to sweep, and a whole
// configuration as key=value text.
#include "atlas_keys.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "gaitscope/params/keys.h"

using namespace gaitscope::params;

namespace gaitscope::sweep::atlas_detail {
namespace {

const ConfigKey& numericKey(std::string_view path) {
  const ConfigKey* key = findConfigKey(path);
  if (!key || (key->kind != KeyKind::Number && key->kind != KeyKind::Integer))
    throw std::invalid_argument("\"" + std::string(path) + "\" is not a numeric configuration key");
  return *key;
}

template <typename Number> std::optional<Number> parse(std::string_view text) {
  Number value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    return std::nullopt;
  return value;
}

} // namespace

std::optional<NumericKey> findNumericKey(std::string_view path, std::string& why) {
  const ConfigKey* key = findConfigKey(path);
  if (key && (key->kind == KeyKind::Number || key->kind == KeyKind::Integer))
    return NumericKey{std::string(key->path), key->kind == KeyKind::Integer,
                      std::string(key->unit)};
  // Built with append(): GCC 12 warns falsely (-Wrestrict) on chains of operator+ here.
  why.clear();
  if (key)
    why.append("takes ")
        .append(kindName(key->kind))
        .append(" values (")
        .append(describeAllowed(*key))
        .append("), not a range of numbers");
  else
    why.append("unknown configuration key");
  why.append("; allowed: a number or integer key:");
  for (const ConfigKey& candidate : configKeys())
    if (candidate.kind == KeyKind::Number || candidate.kind == KeyKind::Integer)
      why.append(" ").append(candidate.path);
  return std::nullopt;
}

double readNumericKey(const GaitParameters& parameters, std::string_view path) {
  return numericValue(numericKey(path), parameters);
}

void writeNumericKey(GaitParameters& parameters, std::string_view path, double value) {
  setNumericValue(numericKey(path), parameters, value);
}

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
