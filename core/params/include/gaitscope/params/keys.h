#pragma once
/// @file keys.h
/// The one table of configuration keys. Each row declares a key once: its JSON path, kind,
/// unit, allowed range or words, one-line meaning and the GaitParameters member it reads and
/// writes; its default is that member's own initialiser. Range validation, the app's JSON and
/// `--set` parsing, its messages and `gaitscope keys` (and through it the docs) all read it.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "gaitscope/params/parameters.h"

namespace gaitscope::params {

/// The kind of value a key takes.
enum class KeyKind {
  Number,          ///< a real number (double)
  Integer,         ///< an int
  Word,            ///< one of a fixed list of words
  NullableInteger, ///< an int, or nothing (null)
};

/// A key's value in the type of its kind: double (Number), int (Integer), std::string (Word),
/// std::optional<int> (NullableInteger).
using KeyValue = std::variant<double, int, std::string, std::optional<int>>;

/// One configuration key.
struct ConfigKey {
  std::string_view path; ///< JSON path, e.g. "lean.c2"
  KeyKind kind = KeyKind::Number;
  std::string_view unit;         ///< e.g. "metres"; empty for words and dimensionless numbers
  std::string_view meaning;      ///< one line, for `gaitscope keys` and the docs
  std::optional<double> minimum; ///< lowest allowed value (Number and the integer kinds)
  std::optional<double> maximum; ///< highest allowed value
  bool minimumExclusive = false; ///< minimum itself is not allowed
  bool maximumExclusive = false; ///< maximum itself is not allowed
  std::vector<std::string_view> choices; ///< the allowed words (Word)
  /// Why the range is what it is, when that is not obvious (why lean.c0_deg is fixed);
  /// part of describeAllowed. Empty if none.
  std::string_view rule;
  /// What validation checks beyond the key's own range, together with other keys (e.g.
  /// "reachable with the lean"), for the docs and `gaitscope keys`. Empty if none.
  std::string_view alsoChecked;
  /// The walking model (a word of kModelWords) that alone reads the key; empty when every
  /// model reads it. A key of another model is accepted and range-checked but changes
  /// nothing (the app says so on --set).
  std::string_view model;
  /// Searched by `fit` when the caller names no keys (for walks of its model).
  bool fitByDefault = false;

  /// Reads the key's value from `parameters`.
  KeyValue (*get)(const GaitParameters& parameters) = nullptr;
  /// Writes `value`, which must hold this kind's type (and, for a word, one of `choices`);
  /// throws std::invalid_argument otherwise. Ranges are not checked here.
  void (*set)(GaitParameters& parameters, const KeyValue& value) = nullptr;
};

/// Every key, in documentation order.
std::span<const ConfigKey> configKeys();

/// The key with JSON path `path`, or nullptr.
const ConfigKey* findConfigKey(std::string_view path);

/// The key's default: its value in a default-constructed GaitParameters.
KeyValue defaultValue(const ConfigKey& key);

/// True when walks of `model` (a word of kModelWords) read the key.
bool appliesTo(const ConfigKey& key, std::string_view model);

/// "every model" or the model that alone reads the key, as `gaitscope keys` prints it.
std::string_view modelOf(const ConfigKey& key);

/// "integer", "number", "word" or "integer or null".
std::string_view kindName(KeyKind kind);

/// A number as short, exact text: integers without exponent or decimals ("1000001",
/// "-100000"), other values with the fewest digits that read back to the same double.
std::string formatNumber(double value);

/// A value as text for messages and docs: "0.65", "18", "right", "null".
std::string formatValue(const KeyValue& value);

/// What the range allows, in words: "0 < value ≤ 3 metres", "integer 2 … 10000",
/// "\"right\" or \"left\"", "exactly 90 degrees", "integer ≥ 1, or null"; followed by the
/// key's rule (if any).
std::string describeAllowed(const ConfigKey& key);

/// True when `value` is inside the key's range (and finite).
bool inRange(const ConfigKey& key, double value);

/// The issue when the key's value in `parameters` is outside its range, else nothing.
/// Only the key's own range; rules between keys are checked by validateParameters.
std::optional<ParameterIssue> checkRange(const ConfigKey& key, const GaitParameters& parameters);

/// The value of a Number or Integer key as a double (for sweeps over a key by name).
/// Throws std::invalid_argument for the other kinds.
double numericValue(const ConfigKey& key, const GaitParameters& parameters);

/// Sets a Number or Integer key from a double. An Integer key needs a whole number that fits
/// in an int; throws std::invalid_argument otherwise, or for the other kinds.
void setNumericValue(const ConfigKey& key, GaitParameters& parameters, double value);

} // namespace gaitscope::params
