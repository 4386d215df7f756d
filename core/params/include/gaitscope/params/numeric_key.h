#pragma once
/// @file numeric_key.h
/// A Number or Integer key of the key table (keys.h) seen as one real number: found by its
/// path (with a did-you-mean when unknown), read and written as a double with the integer
/// rules, and the closed interval a search or a slider may move it in. The one view of
/// numeric keys for the atlas's sweeps, fit's search and the viewer's sliders.

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "gaitscope/params/keys.h"
#include "gaitscope/params/parameters.h"

namespace gaitscope::params {

/// A closed interval of a key's values, lower ≤ upper, in the key's unit.
struct NumericBounds {
  double lower = 0.0;
  double upper = 0.0;
};

/// A numeric key (KeyKind::Number or KeyKind::Integer). Cheap to copy: it refers to a row
/// of the key table, which lives for the whole program.
class NumericKey {
public:
  /// `key` must be a Number or Integer key; throws std::invalid_argument otherwise.
  explicit NumericKey(const ConfigKey& key);

  /// The numeric key at `path`. Throws NumericKeyError when there is no key of that path
  /// (with the closest known key) or it takes other values (words, null).
  static NumericKey at(std::string_view path);

  /// Every numeric key, in the key table's order.
  static std::vector<NumericKey> all();

  const ConfigKey& key() const { return *key_; }
  std::string_view path() const { return key_->path; }
  std::string_view unit() const { return key_->unit; }
  /// True for an Integer key: set() takes whole numbers only.
  bool integer() const { return key_->kind == KeyKind::Integer; }
  /// The allowed range in words (describeAllowed): "0 < value ≤ 3 metres".
  std::string allowed() const { return describeAllowed(*key_); }
  /// True when the range allows one value only (lean.c0_deg): nothing to search or slide.
  bool fixed() const;

  /// The key's value in `parameters`.
  double get(const GaitParameters& parameters) const;
  /// Sets the key; an Integer key needs a whole number that fits in an int (throws
  /// std::invalid_argument otherwise). Ranges are not checked here (GaitModel does).
  void set(GaitParameters& parameters, double value) const;

  /// The closed interval of allowed values: the range, an open end moved to the nearest
  /// double inside it (an Integer key's to the nearest whole number). Nothing when a side
  /// is unbounded.
  std::optional<NumericBounds> bounds() const;
  /// `preferred` (a slider's or a search's own interval) cut to the allowed values; a side
  /// without a bound keeps the preferred value. Empty allowed ∩ preferred gives the allowed
  /// bound nearest to `preferred`, twice.
  NumericBounds boundsWithin(NumericBounds preferred) const;

private:
  std::optional<double> lowest() const;  ///< the smallest allowed value, if bounded below
  std::optional<double> highest() const; ///< the largest allowed value, if bounded above

  const ConfigKey* key_;
};

/// A path that is not a numeric key, said in the key table's own terms; callers put their
/// own name for the input (a flag, an argument) in front, or reword it from reason().
class NumericKeyError : public std::invalid_argument {
public:
  enum class Reason {
    Unknown,    ///< no key of that path
    NotNumeric, ///< a key that takes words or null
  };
  NumericKeyError(Reason reason, std::string path, const ConfigKey* key, std::string suggestion);

  Reason reason() const { return reason_; }
  const std::string& path() const { return path_; }
  /// The key of another kind at that path (NotNumeric), else nullptr.
  const ConfigKey* key() const { return key_; }
  /// The closest known key path (Unknown), or empty when none is close.
  const std::string& suggestion() const { return suggestion_; }

private:
  Reason reason_;
  std::string path_;
  const ConfigKey* key_;
  std::string suggestion_;
};

} // namespace gaitscope::params
