// The atlas grid: --sweep texts, cell numbering, a cell's parameters.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <tuple>

#include "atlas_keys.h"
#include "gaitscope/params/keys.h"
#include "gaitscope/params/numeric_key.h"
#include "gaitscope/sweep/atlas.h"

using namespace gaitscope::params;

namespace gaitscope::sweep {
namespace {

// The input's own name, in a sentence that names it again (AtlasUsageError::message).
const std::string kSweep(1, AtlasUsageError::kInputName);
const std::string kSweepForm = "KEY=MIN:MAX:COUNT, e.g. " + kSweep + " theta_max_deg=10:40:31";

[[noreturn]] void sweepError(std::string_view text, const std::string& problem) {
  throw AtlasUsageError(AtlasUsageError::Input::Sweep, " '" + std::string(text) + "': " + problem);
}

[[noreturn]] void gridError(const std::string& sentence) {
  throw AtlasUsageError(AtlasUsageError::Input::Grid, sentence);
}

/// Why a --sweep key cannot be swept, listing the keys that can.
std::string whyNotSweepable(const NumericKeyError& error) {
  std::string why; // built with append(): GCC 12 warns falsely (-Wrestrict) on chains of +
  if (error.reason() == NumericKeyError::Reason::NotNumeric)
    why.append("takes ")
        .append(kindName(error.key()->kind))
        .append(" values (")
        .append(describeAllowed(*error.key()))
        .append("), not a range of numbers");
  else
    why.append("unknown configuration key");
  why.append("; allowed: a number or integer key:");
  for (const NumericKey& candidate : NumericKey::all())
    why.append(" ").append(candidate.path());
  return why;
}

std::optional<double> parseReal(std::string_view text) {
  if (!text.empty() && text.front() == '+')
    text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::optional<int> parseInteger(std::string_view text) {
  if (!text.empty() && text.front() == '+')
    text.remove_prefix(1);
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    return std::nullopt;
  return value;
}

bool isWholeInt(double value) {
  return std::floor(value) == value && value >= std::numeric_limits<int>::min() &&
         value <= std::numeric_limits<int>::max();
}

__extension__ typedef __int128 Int128; // GCC and Clang; plenty for 17-digit decimals

/// A finite double as the decimal of its shortest text: mantissa · 10^exponent.
struct Decimal {
  Int128 mantissa = 0;
  int exponent = 0;
};

Decimal toDecimal(double value) {
  char text[64];
  const auto end =
      std::to_chars(text, text + sizeof text, value, std::chars_format::scientific).ptr;
  // "-d.ddddde-XX": digits before 'e' (without the point), then the exponent.
  Decimal decimal;
  const char* c = text;
  const bool negative = *c == '-';
  if (negative)
    ++c;
  int fractionDigits = 0;
  bool afterPoint = false;
  for (; c < end && *c != 'e'; ++c) {
    if (*c == '.') {
      afterPoint = true;
      continue;
    }
    decimal.mantissa = decimal.mantissa * 10 + (*c - '0');
    fractionDigits += afterPoint;
  }
  int exponent = 0;
  std::from_chars(c + 1 + (c[1] == '+'), end, exponent);
  decimal.exponent = exponent - fractionDigits;
  if (negative)
    decimal.mantissa = -decimal.mantissa;
  return decimal;
}

/// (a·(n−index) + b·index) / n computed exactly in decimal from the shortest texts of a and
/// b and rounded once (so 0.5:0.8:4 gives 0.6 and 0.7, as a user reads the range); nullopt
/// when the numbers are too far apart in magnitude for 128-bit integers.
std::optional<double> decimalLerp(double a, double b, int index, int n) {
  Decimal x = toDecimal(a), y = toDecimal(b);
  const int exponent = std::min(x.exponent, y.exponent);
  constexpr Int128 kLimit = static_cast<Int128>(1) << 100;
  for (Decimal* d : {&x, &y})
    for (; d->exponent > exponent; --d->exponent) {
      if (d->mantissa > kLimit / 10 || d->mantissa < -kLimit / 10)
        return std::nullopt;
      d->mantissa *= 10;
    }
  Int128 numerator = x.mantissa * (n - index) + y.mantissa * index;
  std::string text = numerator < 0 ? "-" : "";
  if (numerator < 0)
    numerator = -numerator;
  const Int128 whole = numerator / n;
  Int128 rest = numerator % n;
  std::string digits;
  for (Int128 w = whole; w > 0; w /= 10)
    digits += static_cast<char>('0' + static_cast<int>(w % 10));
  std::reverse(digits.begin(), digits.end());
  text += digits.empty() ? "0" : digits;
  text += '.';
  for (int i = 0; i < 24; ++i) { // far beyond the 17 digits a double holds
    rest *= 10;
    text += static_cast<char>('0' + static_cast<int>(rest / n));
    rest %= n;
  }
  text.append("e").append(std::to_string(exponent)); // append: GCC 12 warns falsely on +
  return std::strtod(text.c_str(), nullptr);
}

} // namespace

double SweepAxis::value(int index) const {
  if (count <= 1 || index <= 0)
    return minimum;
  if (index >= count - 1)
    return maximum;
  if (integer) // exact: parseSweep checked that the step is a whole number
    return minimum + static_cast<double>(index) * ((maximum - minimum) / (count - 1));
  if (const auto exact = decimalLerp(minimum, maximum, index, count - 1))
    return *exact;
  const long double n = count - 1;
  const auto lerp = static_cast<double>((static_cast<long double>(minimum) * (n - index) +
                                         static_cast<long double>(maximum) * index) /
                                        n);
  return std::isfinite(lerp) ? lerp : minimum + (maximum - minimum) * (index / (count - 1.0));
}

double SweepAxis::step() const {
  return count > 1 ? (maximum - minimum) / (count - 1) : 1.0;
}

SweepAxis parseSweep(std::string_view text) {
  const auto equals = text.find('=');
  if (equals == std::string_view::npos || equals == 0)
    sweepError(text, std::string("expected ") + kSweepForm);
  const std::string_view key = text.substr(0, equals);
  const std::string_view range = text.substr(equals + 1);
  const auto colon1 = range.find(':');
  const auto colon2 = colon1 == std::string_view::npos ? colon1 : range.find(':', colon1 + 1);
  if (colon2 == std::string_view::npos || range.find(':', colon2 + 1) != std::string_view::npos)
    sweepError(text, std::string("expected ") + kSweepForm);

  std::optional<NumericKey> numeric;
  try {
    numeric = NumericKey::at(key);
  } catch (const NumericKeyError& e) {
    sweepError(text, "key \"" + std::string(key) + "\": " + whyNotSweepable(e));
  }
  SweepAxis axis;
  axis.key = std::string(numeric->path());
  axis.integer = numeric->integer();
  axis.unit = std::string(numeric->unit());

  const std::string_view minText = range.substr(0, colon1);
  const std::string_view maxText = range.substr(colon1 + 1, colon2 - colon1 - 1);
  const std::string_view countText = range.substr(colon2 + 1);
  const auto minimum = parseReal(minText);
  if (!minimum)
    sweepError(text, "MIN '" + std::string(minText) + "' is not a finite number");
  const auto maximum = parseReal(maxText);
  if (!maximum)
    sweepError(text, "MAX '" + std::string(maxText) + "' is not a finite number");
  const auto count = parseInteger(countText);
  const std::string countAllowed = "allowed: an integer from 1 to " +
                                   std::to_string(kMaxSweepCount) + " (values from MIN to MAX)";
  if (!count || *count < 1 || *count > kMaxSweepCount)
    sweepError(text, "COUNT '" + std::string(countText) + "' is not allowed; " + countAllowed);
  if (*minimum > *maximum)
    sweepError(text, "MIN " + std::string(minText) + " is greater than MAX " +
                         std::string(maxText) + "; allowed: MIN <= MAX");
  if (*minimum == *maximum && *count > 1)
    sweepError(text, "MIN = MAX gives one value: use COUNT 1 (or widen the range)");
  if (*minimum < *maximum && *count == 1)
    sweepError(text, "COUNT 1 gives one value: use MIN = MAX (or COUNT >= 2)");
  axis.minimum = *minimum;
  axis.maximum = *maximum;
  axis.count = *count;

  if (axis.integer) {
    const std::string integerRule = "key \"" + axis.key +
                                    "\" takes integers: MIN and MAX must be whole numbers and "
                                    "(MAX - MIN) a multiple of COUNT - 1";
    for (const auto& [value, valueText, name] :
         {std::tuple{axis.minimum, minText, "MIN"}, std::tuple{axis.maximum, maxText, "MAX"}}) {
      if (std::floor(value) != value)
        sweepError(text, integerRule);
      if (!isWholeInt(value)) // whole, but beyond what the key can hold
        sweepError(text, std::string(name) + " " + std::string(valueText) +
                             " does not fit the integer range of key \"" + axis.key + "\" (" +
                             std::to_string(std::numeric_limits<int>::min()) + " to " +
                             std::to_string(std::numeric_limits<int>::max()) + ")");
    }
    if (axis.count > 1) {
      const double span = axis.maximum - axis.minimum;
      if (std::fmod(span, axis.count - 1) != 0.0)
        sweepError(text, integerRule + " (" + std::to_string(axis.count) +
                             " values from MIN to MAX would not all be integers)");
    }
  }
  return axis;
}

std::vector<SweepAxis> parseSweeps(std::span<const std::string> texts) {
  if (texts.empty())
    throw AtlasUsageError(AtlasUsageError::Input::Sweep, ": give 1 to " +
                                                             std::to_string(kMaxSweepAxes) +
                                                             " swept keys, each as " + kSweepForm);
  if (texts.size() > static_cast<std::size_t>(kMaxSweepAxes))
    sweepError(texts[kMaxSweepAxes], std::to_string(texts.size()) + " " + kSweep +
                                         " options given; allowed: 1 to " +
                                         std::to_string(kMaxSweepAxes) + " swept keys");
  std::vector<SweepAxis> axes;
  std::int64_t cells = 1;
  for (const std::string& text : texts) {
    SweepAxis axis = parseSweep(text);
    for (const SweepAxis& earlier : axes)
      if (earlier.key == axis.key)
        sweepError(text, "key \"" + axis.key + "\" is already swept by an earlier " + kSweep +
                             "; "
                             "allowed: each key once");
    if (cells > kMaxAtlasCells / axis.count)
      sweepError(text, "the atlas would have more than " + std::to_string(kMaxAtlasCells) +
                           " cells (a 64-bit cell index); allowed: at most that many (lower a "
                           "COUNT)");
    cells *= axis.count;
    axes.push_back(std::move(axis));
  }
  return axes;
}

AtlasGrid::AtlasGrid(GaitParameters base, std::vector<SweepAxis> axes)
    : base_(std::move(base)), axes_(std::move(axes)) {
  if (axes_.empty() || axes_.size() > static_cast<std::size_t>(kMaxSweepAxes))
    gridError("an atlas sweeps 1 to " + std::to_string(kMaxSweepAxes) + " keys, not " +
              std::to_string(axes_.size()));
  cellCount_ = 1;
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    for (std::size_t b = 0; b < a; ++b)
      if (axes_[a].key == axes_[b].key)
        gridError("key \"" + axes_[a].key + "\" is swept twice");
    if (axes_[a].count < 1)
      gridError("key \"" + axes_[a].key + "\": COUNT must be at least 1");
    dimensions_[a] = axes_[a].count;
    if (cellCount_ > kMaxAtlasCells / axes_[a].count)
      gridError("the atlas has more than " + std::to_string(kMaxAtlasCells) + " cells");
    cellCount_ *= axes_[a].count;
    auto& values = values_.emplace_back(static_cast<std::size_t>(axes_[a].count));
    for (int i = 0; i < axes_[a].count; ++i)
      values[static_cast<std::size_t>(i)] = axes_[a].value(i);
  }
}

void requireSweepsOfModel(const GaitParameters& base, std::span<const SweepAxis> axes) {
  for (const SweepAxis& axis : axes) {
    const ConfigKey& key = NumericKey::at(axis.key).key();
    if (appliesTo(key, base.model))
      continue;
    throw AtlasUsageError(
        AtlasUsageError::Input::Sweep,
        " '" + axis.key + "': the key belongs to the " + std::string(modelOf(key)) +
            " model and has no effect on a walk of model \"" + base.model +
            "\": every cell along it would be the same walk (sweep a key of this model; "
            "gaitscope keys lists each key's model; or set model = \"" +
            std::string(modelOf(key)) + "\")");
  }
}

AtlasIndices AtlasGrid::indicesOf(std::int64_t cell) const {
  AtlasIndices indices{};
  for (int a = 0; a < kMaxSweepAxes; ++a) {
    indices[a] = static_cast<int>(cell % dimensions_[a]);
    cell /= dimensions_[a];
  }
  return indices;
}

std::int64_t AtlasGrid::cellAt(const AtlasIndices& indices) const {
  std::int64_t cell = 0;
  for (int a = kMaxSweepAxes - 1; a >= 0; --a)
    cell = cell * dimensions_[a] + indices[a];
  return cell;
}

GaitParameters AtlasGrid::parametersOf(std::int64_t cell) const {
  GaitParameters parameters = base_;
  const auto indices = indicesOf(cell);
  for (std::size_t a = 0; a < axes_.size(); ++a)
    NumericKey::at(axes_[a].key).set(parameters, value(a, indices[a]));
  return parameters;
}

double sweptValueOf(const GaitParameters& parameters, std::string_view key) {
  return NumericKey::at(key).get(parameters);
}

std::vector<std::string> configurationLines(const GaitParameters& parameters) {
  std::vector<std::string> lines;
  for (const auto& [key, value] : atlas_detail::describeConfiguration(parameters))
    lines.push_back(key + "=" + value);
  return lines;
}

GaitParameters parametersFromLines(std::span<const std::string> lines) {
  GaitParameters parameters;
  for (const std::string& line : lines) {
    const auto equals = line.find('=');
    if (equals == std::string::npos || equals == 0)
      gridError("configuration line '" + line + "': expected key=value");
    try {
      atlas_detail::applyConfigurationEntry(parameters, std::string_view(line).substr(0, equals),
                                            std::string_view(line).substr(equals + 1));
    } catch (const std::invalid_argument& e) {
      gridError("configuration line '" + line + "': " + e.what());
    }
  }
  return parameters;
}

} // namespace gaitscope::sweep
