// The configuration key table and the type checks at the user's edge.
#include "config_schema.h"

#include <algorithm>
#include <climits>
#include <cstdint>

#include "commands.h"

namespace gaitscope::app::config {
namespace {

using Json = nlohmann::ordered_json;
using P = GaitParameters;

// One line per key: path, kind, unit, choices, where it lands.
const std::vector<KeySpec>& keyTable() {
  static const std::vector<KeySpec> table = {
      {"upper_leg_length",
       ValueKind::Number,
       "metres",
       {},
       [](P& p, const Json& v, std::size_t) { p.upperLegLength = v.get<double>(); }},
      {"lower_leg_length",
       ValueKind::Number,
       "metres",
       {},
       [](P& p, const Json& v, std::size_t) { p.lowerLegLength = v.get<double>(); }},
      {"theta_max_deg",
       ValueKind::Number,
       "degrees",
       {},
       [](P& p, const Json& v, std::size_t) { p.thetaMaxDeg = v.get<double>(); }},
      {"step_length",
       ValueKind::Number,
       "metres",
       {},
       [](P& p, const Json& v, std::size_t) { p.stepLength = v.get<double>(); }},
      {"lean.c0_deg",
       ValueKind::Number,
       "degrees",
       {},
       [](P& p, const Json& v, std::size_t) { p.lean.c0Deg = v.get<double>(); }},
      {"lean.c1",
       ValueKind::Number,
       "degrees per second",
       {},
       [](P& p, const Json& v, std::size_t) { p.lean.c1DegPerS = v.get<double>(); }},
      {"lean.c2",
       ValueKind::Number,
       "degrees per second squared",
       {},
       [](P& p, const Json& v, std::size_t) { p.lean.c2DegPerS2 = v.get<double>(); }},
      {"dt",
       ValueKind::Number,
       "seconds per frame",
       {},
       [](P& p, const Json& v, std::size_t) { p.timeStep = v.get<double>(); }},
      {"steps_per_state",
       ValueKind::Integer,
       "frames per state",
       {},
       [](P& p, const Json& v, std::size_t) { p.stepsPerState = v.get<int>(); }},
      {"singular_threshold",
       ValueKind::Number,
       "on |sin zeta|, dimensionless",
       {},
       [](P& p, const Json& v, std::size_t) { p.singularThreshold = v.get<double>(); }},
      {"swing_dtheta_deg",
       ValueKind::Number,
       "degrees per frame",
       {},
       [](P& p, const Json& v, std::size_t) { p.swingDthetaDeg = v.get<double>(); }},
      {"swing_dzeta_deg",
       ValueKind::Number,
       "degrees per frame",
       {},
       [](P& p, const Json& v, std::size_t) { p.swingDzetaDeg = v.get<double>(); }},
      {"cycles",
       ValueKind::Integer,
       "walking cycles",
       {},
       [](P& p, const Json& v, std::size_t) { p.cycles = v.get<int>(); }},
      {"direction",
       ValueKind::Choice,
       "",
       {"right", "left"},
       [](P& p, const Json&, std::size_t i) {
         p.direction = i == 0 ? WalkDirection::Right : WalkDirection::Left;
       }},
      {"reverse_at_cycle",
       ValueKind::OptionalInteger,
       "cycle number",
       {},
       [](P& p, const Json& v, std::size_t) {
         p.reverseAtCycle = v.is_null() ? std::nullopt : std::optional<int>(v.get<int>());
       }},
      {"turn_frames",
       ValueKind::Integer,
       "frames",
       {},
       [](P& p, const Json& v, std::size_t) { p.turnFrames = v.get<int>(); }},
      {"solver",
       ValueKind::Choice,
       "",
       {"corrected", "paper"},
       [](P& p, const Json&, std::size_t i) {
         p.solver = i == 0 ? SolverMode::Corrected : SolverMode::Paper;
       }},
      {"body.hip_width",
       ValueKind::Number,
       "metres",
       {},
       [](P& p, const Json& v, std::size_t) { p.body.hipWidth = v.get<double>(); }},
      {"body.torso_length",
       ValueKind::Number,
       "metres",
       {},
       [](P& p, const Json& v, std::size_t) { p.body.torsoLength = v.get<double>(); }},
      {"body.torso_width",
       ValueKind::Number,
       "metres",
       {},
       [](P& p, const Json& v, std::size_t) { p.body.torsoWidth = v.get<double>(); }},
      {"body.torso_depth",
       ValueKind::Number,
       "metres",
       {},
       [](P& p, const Json& v, std::size_t) { p.body.torsoDepth = v.get<double>(); }},
      {"body.shoulder_width",
       ValueKind::Number,
       "metres",
       {},
       [](P& p, const Json& v, std::size_t) { p.body.shoulderWidth = v.get<double>(); }},
      {"body.arm_length",
       ValueKind::Number,
       "metres",
       {},
       [](P& p, const Json& v, std::size_t) { p.body.armLength = v.get<double>(); }},
      {"body.neck_length",
       ValueKind::Number,
       "metres",
       {},
       [](P& p, const Json& v, std::size_t) { p.body.neckLength = v.get<double>(); }},
      {"body.head_radius",
       ValueKind::Number,
       "metres",
       {},
       [](P& p, const Json& v, std::size_t) { p.body.headRadius = v.get<double>(); }},
      {"body.arm_swing",
       ValueKind::Number,
       "gain: arm angle per opposite thigh angle",
       {},
       [](P& p, const Json& v, std::size_t) { p.body.armSwingGain = v.get<double>(); }},
  };
  return table;
}

std::string inQuotes(std::string_view text) {
  return "\"" + std::string(text) + "\"";
}

std::string choiceList(const KeySpec& key) {
  std::string list;
  for (std::size_t i = 0; i < key.choices.size(); ++i) {
    if (i > 0)
      list += i + 1 == key.choices.size() ? " or " : ", ";
    list += inQuotes(key.choices[i]);
  }
  return list;
}

[[noreturn]] void typeError(const KeySpec& key, const Json& value, const std::string& source,
                            std::string_view problem, const std::string& allowed) {
  throw UsageError(source + ": key " + inQuotes(key.path) + " = " + describeValue(value) + " " +
                   std::string(problem) + "; allowed: " + allowed);
}

// Integers must be JSON integers (no decimal point) that fit in an int.
void checkInteger(const KeySpec& key, const Json& value, const std::string& source) {
  const std::string allowed = "an integer (" + std::string(key.unit) + ")";
  if (!value.is_number_integer()) {
    const char* problem = value.is_number() ? "is not an integer" : "is not a number";
    typeError(key, value, source, problem, allowed);
  }
  const bool fits =
      value.is_number_unsigned()
          ? value.get<std::uint64_t>() <= static_cast<std::uint64_t>(INT_MAX)
          : value.get<std::int64_t>() >= INT_MIN && value.get<std::int64_t>() <= INT_MAX;
  if (!fits)
    typeError(key, value, source, "is too large for an integer",
              allowed + " between " + std::to_string(INT_MIN) + " and " + std::to_string(INT_MAX));
}

} // namespace

std::span<const KeySpec> configKeys() {
  return keyTable();
}

const KeySpec* findKey(std::string_view path) {
  for (const KeySpec& key : keyTable())
    if (key.path == path)
      return &key;
  return nullptr;
}

bool isGroup(std::string_view path) {
  if (path.empty())
    return true;
  const std::string prefix = std::string(path) + ".";
  return std::any_of(keyTable().begin(), keyTable().end(),
                     [&](const KeySpec& key) { return key.path.starts_with(prefix); });
}

std::vector<std::string> childrenOf(std::string_view group) {
  const std::string prefix = group.empty() ? std::string() : std::string(group) + ".";
  std::vector<std::string> children;
  for (const KeySpec& key : keyTable()) {
    if (!key.path.starts_with(prefix))
      continue;
    const std::string_view rest = key.path.substr(prefix.size());
    const std::string child(rest.substr(0, rest.find('.')));
    if (std::find(children.begin(), children.end(), child) == children.end())
      children.push_back(child);
  }
  return children;
}

std::string describeValue(const Json& value) {
  constexpr std::size_t kMaxShown = 60;
  std::string text = value.dump();
  if (text.size() > kMaxShown)
    text = text.substr(0, kMaxShown - 3) + "...";
  return text;
}

void assignValue(const KeySpec& key, const Json& value, GaitParameters& parameters,
                 const std::string& source) {
  std::size_t choiceIndex = 0;
  switch (key.kind) {
  case ValueKind::Number:
    if (!value.is_number())
      typeError(key, value, source, "is not a number", "a number (" + std::string(key.unit) + ")");
    break;
  case ValueKind::Integer:
    checkInteger(key, value, source);
    break;
  case ValueKind::OptionalInteger:
    if (!value.is_null()) {
      if (!value.is_number_integer())
        typeError(key, value, source, "is not an integer or null",
                  "an integer (" + std::string(key.unit) + ") or null for none");
      checkInteger(key, value, source);
    }
    break;
  case ValueKind::Choice: {
    const auto match = value.is_string() ? std::find(key.choices.begin(), key.choices.end(),
                                                     value.get<std::string>())
                                         : key.choices.end();
    if (match == key.choices.end())
      typeError(key, value, source, "is not one of the allowed words", choiceList(key));
    choiceIndex = static_cast<std::size_t>(match - key.choices.begin());
    break;
  }
  }
  key.store(parameters, value, choiceIndex);
}

} // namespace gaitscope::app::config
