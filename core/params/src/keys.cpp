// The table of configuration keys: one row per key, declared once. Defaults are not
// repeated here: each key's default is read from a default-constructed GaitParameters.
#include "gaitscope/params/keys.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace gaitscope::params {
namespace {

/// The member a key reads and writes, reached through a chain of member pointers
/// (`&GaitParameters::lean, &LeanCoefficients::c1DegPerS`).
template <auto... Member> auto& field(GaitParameters& p) {
  return (p.*....*Member);
}
template <auto... Member> const auto& field(const GaitParameters& p) {
  return (p.*....*Member);
}

template <typename T> const T& holding(const KeyValue& value, std::string_view kind) {
  if (const T* held = std::get_if<T>(&value))
    return *held;
  throw std::invalid_argument("a " + std::string(kind) + " key needs a value of its kind");
}

/// The allowed interval of a numeric key.
struct Bounds {
  std::optional<double> minimum, maximum;
  bool minimumExclusive = false, maximumExclusive = false;
};
/// lower < value ≤ upper
constexpr Bounds aboveUpTo(double lower, double upper) {
  return {lower, upper, true, false};
}
/// lower ≤ value ≤ upper
constexpr Bounds between(double lower, double upper) {
  return {lower, upper, false, false};
}
/// lower ≤ value
constexpr Bounds atLeast(double lower) {
  return {lower, std::nullopt, false, false};
}

/// The words of a key, ordered as its enum's values (0, 1, …).
constexpr std::array<std::string_view, 2> kDirectionWords = {"right", "left"};
constexpr std::array<std::string_view, 2> kSolverWords = {"corrected", "paper"};
static_assert(static_cast<int>(WalkDirection::Right) == 0 &&
              static_cast<int>(WalkDirection::Left) == 1);
static_assert(static_cast<int>(SolverMode::Corrected) == 0 &&
              static_cast<int>(SolverMode::Paper) == 1);

/// The words of a row, for the docs and messages: unit, meaning, then optional rules.
struct Words {
  std::string_view unit;
  std::string_view meaning;
  std::string_view rule = {};
  std::string_view alsoChecked = {};
};

ConfigKey row(std::string_view path, KeyKind kind, const Bounds& bounds, const Words& words) {
  ConfigKey key;
  key.path = path;
  key.kind = kind;
  key.unit = words.unit;
  key.meaning = words.meaning;
  key.minimum = bounds.minimum;
  key.maximum = bounds.maximum;
  key.minimumExclusive = bounds.minimumExclusive;
  key.maximumExclusive = bounds.maximumExclusive;
  key.rule = words.rule;
  key.alsoChecked = words.alsoChecked;
  return key;
}

template <auto... Member>
ConfigKey number(std::string_view path, const Bounds& bounds, const Words& words) {
  ConfigKey key = row(path, KeyKind::Number, bounds, words);
  key.get = [](const GaitParameters& p) -> KeyValue { return field<Member...>(p); };
  key.set = [](GaitParameters& p, const KeyValue& v) {
    field<Member...>(p) = holding<double>(v, "number");
  };
  return key;
}

template <auto... Member>
ConfigKey integer(std::string_view path, const Bounds& bounds, const Words& words) {
  ConfigKey key = row(path, KeyKind::Integer, bounds, words);
  key.get = [](const GaitParameters& p) -> KeyValue { return field<Member...>(p); };
  key.set = [](GaitParameters& p, const KeyValue& v) {
    field<Member...>(p) = holding<int>(v, "integer");
  };
  return key;
}

template <auto... Member>
ConfigKey nullableInteger(std::string_view path, const Bounds& bounds, const Words& words) {
  ConfigKey key = row(path, KeyKind::NullableInteger, bounds, words);
  key.get = [](const GaitParameters& p) -> KeyValue { return field<Member...>(p); };
  key.set = [](GaitParameters& p, const KeyValue& v) {
    field<Member...>(p) = holding<std::optional<int>>(v, "nullable integer");
  };
  return key;
}

template <const auto& Choices, auto... Member>
ConfigKey word(std::string_view path, const Words& words) {
  ConfigKey key = row(path, KeyKind::Word, {}, words);
  key.choices.assign(Choices.begin(), Choices.end());
  key.get = [](const GaitParameters& p) -> KeyValue {
    return std::string(Choices.at(static_cast<std::size_t>(field<Member...>(p))));
  };
  key.set = [](GaitParameters& p, const KeyValue& v) {
    const std::string& text = holding<std::string>(v, "word");
    const auto match = std::find(Choices.begin(), Choices.end(), text);
    if (match == Choices.end())
      throw std::invalid_argument("\"" + text + "\" is not one of the key's words");
    using Enum = std::remove_cvref_t<decltype(field<Member...>(p))>;
    field<Member...>(p) = static_cast<Enum>(match - Choices.begin());
  };
  return key;
}

/// A word key held as text (the `model` key: its words are the solver's variants).
template <const auto& Choices, auto... Member>
ConfigKey textWord(std::string_view path, const Words& words) {
  ConfigKey key = row(path, KeyKind::Word, {}, words);
  key.choices.assign(Choices.begin(), Choices.end());
  key.get = [](const GaitParameters& p) -> KeyValue { return field<Member...>(p); };
  key.set = [](GaitParameters& p, const KeyValue& v) {
    const std::string& text = holding<std::string>(v, "word");
    if (std::find(Choices.begin(), Choices.end(), text) == Choices.end())
      throw std::invalid_argument("\"" + text + "\" is not one of the key's words");
    field<Member...>(p) = text;
  };
  return key;
}

using P = GaitParameters;
using Lean = LeanCoefficients;
using Body = BodyDimensions;
using Ext = ExtendedParameters;

/// A row only the model `model` reads.
ConfigKey of(std::string_view model, ConfigKey key) {
  key.model = model;
  return key;
}
ConfigKey seedOnly(ConfigKey key) {
  return of(kModelWords[0], std::move(key));
}
ConfigKey extendedOnly(ConfigKey key) {
  return of(kModelWords[1], std::move(key));
}
/// A row `fit` searches when told no keys.
ConfigKey fitted(ConfigKey key) {
  key.fitByDefault = true;
  return key;
}

// clang-format off
const std::vector<ConfigKey>& table() {
  static const std::vector<ConfigKey> keys = {
    textWord<kModelWords, &P::model>("model",
        {"", "the walking model (docs/model.md): seed is the paper's seven states; extended "
             "adds double support, a loaded stance knee and a pelvis that never stops"}),
    number<&P::upperLegLength>("upper_leg_length", aboveUpTo(0, 3),
        {"metres", "thigh length u (hip to knee)"}),
    number<&P::lowerLegLength>("lower_leg_length", aboveUpTo(0, 3),
        {"metres", "shank length L (knee to the foot point)"}),
    fitted(seedOnly(number<&P::thetaMaxDeg>("theta_max_deg", aboveUpTo(0, 80),
        {"degrees", "thigh angle θ from the downward vertical reached when the leg is lifted "
                    "(States 1/4)"}))),
    fitted(number<&P::stepLength>("step_length", aboveUpTo(0, 6),
        {"metres", "s, distance from the stance foot to where the stepping foot lands "
                   "(stride = 2 s)", {}, "reachable with the lean (see Feasibility)"})),
    seedOnly(number<&P::lean, &Lean::c0Deg>("lean.c0_deg", between(90, 90),
        {"degrees", "c0 of the lean α(t) = c2·t² + c1·t + c0 of the stance leg in States 2/5, "
                    "from the ground (90 = upright); t restarts at 0 in each stepping state",
         "the stance leg is vertical when a step starts; any other α(0) makes the hip jump"})),
    fitted(seedOnly(number<&P::lean, &Lean::c1DegPerS>("lean.c1", between(-1e5, 1e5),
        {"degrees per second", "c1 of the lean"}))),
    fitted(seedOnly(number<&P::lean, &Lean::c2DegPerS2>("lean.c2", between(-1e6, 1e6),
        {"degrees per second²", "c2 of the lean", {},
         "α stays in (10°, 90°] during the step (see Feasibility)"}))),
    number<&P::timeStep>("dt", aboveUpTo(0, 1),
        {"seconds", "Δt, time per frame"}),
    integer<&P::stepsPerState>("steps_per_state", between(2, 10000),
        {"frames", "N, frames per state (a cycle is 6 N frames; a stepping state lasts N·dt)"}),
    number<&P::singularThreshold>("singular_threshold", aboveUpTo(0, 0.5),
        {"", "the knee is in the singular band when |sin ζ| is below this"}),
    fitted(seedOnly(number<&P::swingDthetaDeg>("swing_dtheta_deg", between(-10, 10),
        {"degrees per frame", "States 3/6: thigh angle added to the swing leg per frame (ΔθL)",
         {}, "the swing foot stays above the ground (see Feasibility)"}))),
    fitted(seedOnly(number<&P::swingDzetaDeg>("swing_dzeta_deg", between(0, 10),
        {"degrees per frame", "States 3/6: knee flexion added to the swing leg per frame (ΔζL)",
         "the knee bends backward only", "the swing foot stays above the ground (see Feasibility)"}))),
    integer<&P::cycles>("cycles", between(1, 1000000),
        {"cycles", "walking cycles (States 1–6 each, or the extended model's four phases), both directions together; the viewer walks on until quit unless given --cycles N or an explicit --set cycles=N", {},
         "at least 2 with reverse_at_cycle; the whole walk at most 2147483647 frames"}),
    word<kDirectionWords, &P::direction>("direction",
        {"", "initial walking direction: right walks toward +x, left toward −x"}),
    nullableInteger<&P::reverseAtCycle>("reverse_at_cycle", atLeast(1),
        {"cycles", "after this many cycles stop (State 0), turn 180° in the world and walk "
                   "back; null = never", {}, "at most cycles − 1"}),
    integer<&P::turnFrames>("turn_frames", between(1, 100000),
        {"frames", "frames of the 180° turn"}),
    word<kSolverWords, &P::solver>("solver",
        {"", "corrected: the paper's inverse-Jacobian steps with the errata fixed and a "
             "closed-loop correction (no foot slip); paper: the paper's open-loop update, "
             "faithfully (shows the landing shift)", {}, "the extended model needs corrected"}),
    fitted(extendedOnly(number<&P::extended, &Ext::doubleSupportPercent>(
        "extended.double_support_percent", aboveUpTo(0, 40),
        {"percent", "each double-support phase (both feet planted after a foot strike), % of "
                    "the cycle; rounded to whole frames", {},
         "at least one frame, and single support at least 2 frames (see Feasibility)"}))),
    fitted(extendedOnly(number<&P::extended, &Ext::doubleSupportSpeedPercent>(
        "extended.double_support_speed_percent", between(30, 200),
        {"percent", "the pelvis's forward speed in double support (constant), % of its mean "
                    "speed", "the pelvis never slows below 30 % of its mean",
         "single support never slower than 30 % (see Feasibility)"}))),
    fitted(extendedOnly(number<&P::extended, &Ext::strikeKneeDeg>("extended.strike_knee_deg",
        between(0, 45), {"degrees", "knee flexion of the leading leg at foot strike"}))),
    fitted(extendedOnly(number<&P::extended, &Ext::loadingKneeDeg>("extended.loading_knee_deg",
        between(0, 60),
        {"degrees", "the stance knee's peak flexion in loading response, reached at the end "
                    "of double support (the pelvis dips)", {},
         "a trailing leg that can reach (see Feasibility)"}))),
    fitted(extendedOnly(number<&P::extended, &Ext::midstanceKneeDeg>("extended.midstance_knee_deg",
        between(0, 45), {"degrees", "the stance knee's least flexion in single support"}))),
    fitted(extendedOnly(number<&P::extended, &Ext::midstancePercent>("extended.midstance_percent",
        aboveUpTo(0, 50),
        {"percent", "when the stance knee is least flexed, % of the cycle from its foot strike",
         {}, "after the double support (see Feasibility)"}))),
    fitted(extendedOnly(number<&P::extended, &Ext::trailingKneeDeg>("extended.trailing_knee_deg",
        between(0, 60),
        {"degrees", "the stance knee at the other foot's strike, where it becomes the "
                    "trailing leg of double support"}))),
    fitted(extendedOnly(number<&P::extended, &Ext::swingKneeDeg>("extended.swing_knee_deg",
        between(0, 130), {"degrees", "the swing knee's peak flexion", {},
                          "the swing foot stays above the ground (see Feasibility)"}))),
    fitted(extendedOnly(number<&P::extended, &Ext::swingKneePeakPercent>(
        "extended.swing_knee_peak_percent", aboveUpTo(50, 100),
        {"percent", "when the swing knee peaks, % of the cycle", {},
         "after foot off and before 100 (see Feasibility)"}))),
    fitted(extendedOnly(number<&P::extended, &Ext::swingThighPercent>("extended.swing_thigh_percent",
        aboveUpTo(50, 100),
        {"percent", "when the swing thigh reaches its landing angle (and holds it), % of the "
                    "cycle", {}, "after foot off (see Feasibility)"}))),
    fitted(extendedOnly(number<&P::extended, &Ext::swingThighLaunch>("extended.swing_thigh_launch",
        between(0, 3),
        {"", "the swing thigh's forward rate at foot off, as a multiple of its mean rate to "
             "the landing angle", {}, "the swing foot stays above the ground (see Feasibility)"}))),
    number<&P::body, &Body::hipWidth>("body.hip_width", between(0, 2),
        {"metres", "distance between the two hip joints"}),
    number<&P::body, &Body::torsoLength>("body.torso_length", aboveUpTo(0, 3),
        {"metres", "pelvis to neck"}),
    number<&P::body, &Body::torsoWidth>("body.torso_width", aboveUpTo(0, 2),
        {"metres", "torso box, lateral"}),
    number<&P::body, &Body::torsoDepth>("body.torso_depth", aboveUpTo(0, 2),
        {"metres", "torso box, front to back"}),
    number<&P::body, &Body::shoulderWidth>("body.shoulder_width", between(0, 2),
        {"metres", "distance between the shoulders"}),
    number<&P::body, &Body::armLength>("body.arm_length", aboveUpTo(0, 3),
        {"metres", "shoulder to hand, straight arm"}),
    number<&P::body, &Body::neckLength>("body.neck_length", between(0, 1),
        {"metres", "neck joint to the bottom of the head sphere"}),
    number<&P::body, &Body::headRadius>("body.head_radius", aboveUpTo(0, 1),
        {"metres", "head sphere radius"}),
    number<&P::body, &Body::armSwingGain>("body.arm_swing", between(0, 3),
        {"", "gain: arm angle = gain × the opposite thigh's angle"}),
  };
  return keys;
}
// clang-format on

std::string withUnit(std::string text, std::string_view unit) {
  return unit.empty() ? text : text + " " + std::string(unit);
}

/// "0 < value ≤ 3", "value ≥ 1", "exactly 90", or "any number".
std::string describeInterval(const ConfigKey& key) {
  if (key.minimum && key.maximum && *key.minimum == *key.maximum)
    return "exactly " + formatNumber(*key.minimum);
  std::string text;
  if (key.minimum)
    text = formatNumber(*key.minimum) + (key.minimumExclusive ? " < " : " ≤ ");
  text += "value";
  if (key.maximum)
    text += (key.maximumExclusive ? " < " : " ≤ ") + formatNumber(*key.maximum);
  if (!key.minimum && !key.maximum)
    return "any finite number";
  return text;
}

/// "integer 2 … 10000", "integer ≥ 1" (integer bounds are inclusive).
std::string describeIntegers(const ConfigKey& key) {
  const auto bound = [](double value, bool exclusive, int step) {
    return formatNumber(exclusive ? value + step : value);
  };
  if (key.minimum && key.maximum)
    return "integer " + bound(*key.minimum, key.minimumExclusive, 1) + " … " +
           bound(*key.maximum, key.maximumExclusive, -1);
  if (key.minimum)
    return "integer ≥ " + bound(*key.minimum, key.minimumExclusive, 1);
  if (key.maximum)
    return "integer ≤ " + bound(*key.maximum, key.maximumExclusive, -1);
  return "any integer";
}

} // namespace

std::span<const ConfigKey> configKeys() {
  return table();
}

const ConfigKey* findConfigKey(std::string_view path) {
  for (const ConfigKey& key : table())
    if (key.path == path)
      return &key;
  return nullptr;
}

KeyValue defaultValue(const ConfigKey& key) {
  return key.get(GaitParameters{});
}

bool appliesTo(const ConfigKey& key, std::string_view model) {
  return key.model.empty() || key.model == model;
}

std::string_view modelOf(const ConfigKey& key) {
  return key.model.empty() ? std::string_view("every model") : key.model;
}

std::string_view kindName(KeyKind kind) {
  switch (kind) {
  case KeyKind::Number:
    return "number";
  case KeyKind::Integer:
    return "integer";
  case KeyKind::Word:
    return "word";
  case KeyKind::NullableInteger:
    return "integer or null";
  }
  return "?";
}

std::string formatNumber(double value) {
  char text[64];
  if (std::isfinite(value) && value == std::trunc(value) && std::abs(value) < 1e15) {
    std::snprintf(text, sizeof text, "%.0f", value);
    return text;
  }
  const auto [end, error] = std::to_chars(text, text + sizeof text, value);
  return error == std::errc() ? std::string(text, end) : std::string("?");
}

std::string formatValue(const KeyValue& value) {
  struct Visitor {
    std::string operator()(double number) const { return formatNumber(number); }
    std::string operator()(int number) const { return std::to_string(number); }
    std::string operator()(const std::string& word) const { return word; }
    std::string operator()(const std::optional<int>& number) const {
      return number ? std::to_string(*number) : "null";
    }
  };
  return std::visit(Visitor{}, value);
}

std::string describeAllowed(const ConfigKey& key) {
  std::string text;
  switch (key.kind) {
  case KeyKind::Number:
    text = withUnit(describeInterval(key), key.unit);
    break;
  case KeyKind::Integer:
    text = describeIntegers(key);
    break;
  case KeyKind::NullableInteger:
    text = describeIntegers(key) + ", or null";
    break;
  case KeyKind::Word:
    for (std::size_t i = 0; i < key.choices.size(); ++i) {
      if (i > 0)
        text += i + 1 == key.choices.size() ? " or " : ", ";
      text.append("\"").append(key.choices[i]).append("\""); // append: GCC 12 -Wrestrict
    }
    break;
  }
  if (!key.rule.empty())
    text.append("; ").append(key.rule);
  return text;
}

bool inRange(const ConfigKey& key, double value) {
  if (!std::isfinite(value))
    return false;
  if (key.minimum && (key.minimumExclusive ? value <= *key.minimum : value < *key.minimum))
    return false;
  if (key.maximum && (key.maximumExclusive ? value >= *key.maximum : value > *key.maximum))
    return false;
  return true;
}

std::optional<ParameterIssue> checkRange(const ConfigKey& key, const GaitParameters& parameters) {
  const KeyValue value = key.get(parameters);
  double number = 0.0;
  switch (key.kind) {
  case KeyKind::Number:
    number = std::get<double>(value);
    break;
  case KeyKind::Integer:
    number = std::get<int>(value);
    break;
  case KeyKind::NullableInteger:
    if (!std::get<std::optional<int>>(value))
      return std::nullopt;
    number = *std::get<std::optional<int>>(value);
    break;
  case KeyKind::Word: {
    // An enum is always one of its words; a word held as text may be any text.
    const std::string& word = std::get<std::string>(value);
    if (std::find(key.choices.begin(), key.choices.end(), word) != key.choices.end())
      return std::nullopt;
    return ParameterIssue{std::string(key.path), word, describeAllowed(key), "unknown word", {}};
  }
  }
  if (inRange(key, number))
    return std::nullopt;
  return ParameterIssue{std::string(key.path),
                        formatValue(value),
                        describeAllowed(key),
                        std::isfinite(number) ? "out of range" : "not a finite number",
                        {}};
}

double numericValue(const ConfigKey& key, const GaitParameters& parameters) {
  const KeyValue value = key.get(parameters);
  if (key.kind == KeyKind::Number)
    return std::get<double>(value);
  if (key.kind == KeyKind::Integer)
    return std::get<int>(value);
  throw std::invalid_argument(std::string(key.path) + " is a " + std::string(kindName(key.kind)) +
                              " key, not a numeric one");
}

void setNumericValue(const ConfigKey& key, GaitParameters& parameters, double value) {
  if (key.kind == KeyKind::Number) {
    key.set(parameters, value);
    return;
  }
  if (key.kind == KeyKind::Integer) {
    if (!(value == std::trunc(value) && value >= INT_MIN && value <= INT_MAX))
      throw std::invalid_argument(std::string(key.path) + " = " + formatNumber(value) +
                                  ": an integer key needs a whole number that fits in an int");
    key.set(parameters, static_cast<int>(value));
    return;
  }
  throw std::invalid_argument(std::string(key.path) + " is a " + std::string(kindName(key.kind)) +
                              " key, not a numeric one");
}

} // namespace gaitscope::params
