// Numeric keys as doubles (numeric_key.h): the one wrapper the atlas, fit and the viewer use.
#include "gaitscope/params/numeric_key.h"

#include <algorithm>
#include <cmath>

#include "gaitscope/params/suggestion.h"

namespace gaitscope::params {
namespace {

bool isNumeric(const ConfigKey& key) {
  return key.kind == KeyKind::Number || key.kind == KeyKind::Integer;
}

std::string inQuotes(std::string_view text) {
  return "\"" + std::string(text) + "\"";
}

std::string messageOf(NumericKeyError::Reason reason, const std::string& path, const ConfigKey* key,
                      const std::string& suggestion) {
  std::string message = inQuotes(path);
  if (reason == NumericKeyError::Reason::NotNumeric && key)
    return message.append(" takes ")
        .append(kindName(key->kind))
        .append(" values (")
        .append(describeAllowed(*key))
        .append("), not numbers");
  message.append(" is not a configuration key");
  if (!suggestion.empty())
    message.append("; did you mean ").append(inQuotes(suggestion)).append("?");
  return message;
}

} // namespace

NumericKeyError::NumericKeyError(Reason reason, std::string path, const ConfigKey* key,
                                 std::string suggestion)
    : std::invalid_argument(messageOf(reason, path, key, suggestion)), reason_(reason),
      path_(std::move(path)), key_(key), suggestion_(std::move(suggestion)) {}

NumericKey::NumericKey(const ConfigKey& key) : key_(&key) {
  if (!isNumeric(key))
    throw NumericKeyError(NumericKeyError::Reason::NotNumeric, std::string(key.path), &key, {});
}

NumericKey NumericKey::at(std::string_view path) {
  const ConfigKey* key = findConfigKey(path);
  if (!key)
    throw NumericKeyError(NumericKeyError::Reason::Unknown, std::string(path), nullptr,
                          closestConfigKey(path));
  return NumericKey(*key);
}

std::vector<NumericKey> NumericKey::all() {
  std::vector<NumericKey> keys;
  for (const ConfigKey& key : configKeys())
    if (isNumeric(key))
      keys.emplace_back(key);
  return keys;
}

bool NumericKey::fixed() const {
  return key_->minimum && key_->maximum && *key_->minimum == *key_->maximum;
}

double NumericKey::get(const GaitParameters& parameters) const {
  return numericValue(*key_, parameters);
}

void NumericKey::set(GaitParameters& parameters, double value) const {
  setNumericValue(*key_, parameters, value);
}

std::optional<double> NumericKey::lowest() const {
  if (!key_->minimum)
    return std::nullopt;
  const double minimum = *key_->minimum;
  if (integer())
    return key_->minimumExclusive ? std::floor(minimum) + 1.0 : std::ceil(minimum);
  return key_->minimumExclusive ? std::nextafter(minimum, HUGE_VAL) : minimum;
}

std::optional<double> NumericKey::highest() const {
  if (!key_->maximum)
    return std::nullopt;
  const double maximum = *key_->maximum;
  if (integer())
    return key_->maximumExclusive ? std::ceil(maximum) - 1.0 : std::floor(maximum);
  return key_->maximumExclusive ? std::nextafter(maximum, -HUGE_VAL) : maximum;
}

std::optional<NumericBounds> NumericKey::bounds() const {
  const auto lower = lowest(), upper = highest();
  if (!lower || !upper)
    return std::nullopt;
  return NumericBounds{*lower, *upper};
}

NumericBounds NumericKey::boundsWithin(NumericBounds preferred) const {
  const double lower = lowest().value_or(-HUGE_VAL), upper = highest().value_or(HUGE_VAL);
  return {std::clamp(preferred.lower, lower, upper), std::clamp(preferred.upper, lower, upper)};
}

} // namespace gaitscope::params
