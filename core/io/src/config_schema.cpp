// The configuration keys seen from JSON: groups, and the type checks at the user's edge.
#include "config_schema.h"
#include "gaitscope/io/key_json.h"

#include <algorithm>
#include <climits>
#include <cstdint>

#include "gaitscope/io/config.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace gaitscope::io::config {
namespace {

using Json = nlohmann::ordered_json;

std::string inQuotes(std::string_view text) {
  return "\"" + std::string(text) + "\"";
}

/// "a number (metres)", "an integer (frames)".
std::string kindWithUnit(std::string_view kind, const ConfigKey& key) {
  std::string text(kind);
  if (!key.unit.empty())
    text.append(" (").append(key.unit).append(")");
  return text;
}

[[noreturn]] void typeError(const ConfigKey& key, const Json& value, const std::string& source,
                            std::string_view problem, const std::string& allowed) {
  throw UsageError(source + ": key " + inQuotes(key.path) + " = " + describeValue(value) + " " +
                   std::string(problem) + "; allowed: " + allowed);
}

// Integers must be JSON integers (no decimal point) that fit in an int.
int integerValue(const ConfigKey& key, const Json& value, const std::string& source) {
  if (!value.is_number_integer()) {
    const char* problem = value.is_number() ? "is not an integer" : "is not a number";
    typeError(key, value, source, problem,
              kindWithUnit("an integer", key) +
                  (key.kind == KeyKind::NullableInteger ? " or null for none" : ""));
  }
  if (value.is_number_unsigned() && value.get<std::uint64_t>() > std::uint64_t{INT_MAX})
    typeError(key, value, source, "is too large", describeAllowed(key));
  if (value.is_number_integer() && !value.is_number_unsigned()) {
    const std::int64_t number = value.get<std::int64_t>();
    if (number < INT_MIN)
      typeError(key, value, source, "is too small", describeAllowed(key));
    if (number > INT_MAX)
      typeError(key, value, source, "is too large", describeAllowed(key));
  }
  return value.get<int>();
}

} // namespace

std::string describeValue(const Json& value) {
  constexpr std::size_t kMaxShown = 60;
  // A bare --set word can be any bytes: invalid UTF-8 is shown as U+FFFD instead of making
  // dump() throw nlohmann's type_error 316 (found by fuzz_config).
  std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > kMaxShown) {
    std::size_t cut = kMaxShown - 3;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
      --cut; // never split a UTF-8 sequence
    text = text.substr(0, cut) + "...";
  }
  return text;
}

Json toJson(const KeyValue& value) {
  struct Visitor {
    Json operator()(double number) const { return number; }
    Json operator()(int number) const { return number; }
    Json operator()(const std::string& word) const { return word; }
    Json operator()(const std::optional<int>& number) const {
      return number ? Json(*number) : Json(nullptr);
    }
  };
  return std::visit(Visitor{}, value);
}

void assignValue(const ConfigKey& key, const Json& value, GaitParameters& parameters,
                 const std::string& source) {
  switch (key.kind) {
  case KeyKind::Number:
    if (!value.is_number())
      typeError(key, value, source, "is not a number", kindWithUnit("a number", key));
    key.set(parameters, value.get<double>());
    return;
  case KeyKind::Integer:
    key.set(parameters, integerValue(key, value, source));
    return;
  case KeyKind::NullableInteger:
    key.set(parameters, value.is_null() ? std::optional<int>()
                                        : std::optional<int>(integerValue(key, value, source)));
    return;
  case KeyKind::Word: {
    const bool allowed =
        value.is_string() && std::find(key.choices.begin(), key.choices.end(),
                                       value.get<std::string>()) != key.choices.end();
    if (!allowed)
      typeError(key, value, source, "is not one of the allowed words", describeAllowed(key));
    key.set(parameters, value.get<std::string>());
    return;
  }
  }
}

} // namespace gaitscope::io::config
