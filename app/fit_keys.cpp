// The keys `fit` may search: real-valued configuration keys with their allowed ranges.
#include "fit_keys.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "commands.h"
#include "config_schema.h"

namespace gaitscope::app {
namespace {

using P = GaitParameters;

// TRANSITIONAL: the ranges of the real-valued keys, as core's validation checks them. When
// core's key table (gaitscope/keys.h) lands, this table goes: rows come from
// findConfigKey(path) (kind Number, minimum/maximum, numericValue/setNumericValue).
struct NumberRange {
  std::string_view path;
  std::string_view unit;
  double minimum, maximum;
  bool minimumExclusive;
  double (*get)(const P&);
  void (*set)(P&, double);
};

// clang-format off
const NumberRange kNumberKeys[] = {
    {"upper_leg_length", "metres", 0, 3, true,
     [](const P& p) { return p.upperLegLength; }, [](P& p, double v) { p.upperLegLength = v; }},
    {"lower_leg_length", "metres", 0, 3, true,
     [](const P& p) { return p.lowerLegLength; }, [](P& p, double v) { p.lowerLegLength = v; }},
    {"theta_max_deg", "degrees", 0, 80, true,
     [](const P& p) { return p.thetaMaxDeg; }, [](P& p, double v) { p.thetaMaxDeg = v; }},
    {"step_length", "metres", 0, 6, true,
     [](const P& p) { return p.stepLength; }, [](P& p, double v) { p.stepLength = v; }},
    {"lean.c0_deg", "degrees", 90, 90, false,
     [](const P& p) { return p.lean.c0Deg; }, [](P& p, double v) { p.lean.c0Deg = v; }},
    {"lean.c1", "degrees per second", -1e5, 1e5, false,
     [](const P& p) { return p.lean.c1DegPerS; }, [](P& p, double v) { p.lean.c1DegPerS = v; }},
    {"lean.c2", "degrees per second squared", -1e6, 1e6, false,
     [](const P& p) { return p.lean.c2DegPerS2; }, [](P& p, double v) { p.lean.c2DegPerS2 = v; }},
    {"dt", "seconds", 0, 1, true,
     [](const P& p) { return p.timeStep; }, [](P& p, double v) { p.timeStep = v; }},
    {"singular_threshold", "", 0, 0.5, true,
     [](const P& p) { return p.singularThreshold; }, [](P& p, double v) { p.singularThreshold = v; }},
    {"swing_dtheta_deg", "degrees per frame", -10, 10, false,
     [](const P& p) { return p.swingDthetaDeg; }, [](P& p, double v) { p.swingDthetaDeg = v; }},
    {"swing_dzeta_deg", "degrees per frame", 0, 10, false,
     [](const P& p) { return p.swingDzetaDeg; }, [](P& p, double v) { p.swingDzetaDeg = v; }},
    {"body.hip_width", "metres", 0, 2, false,
     [](const P& p) { return p.body.hipWidth; }, [](P& p, double v) { p.body.hipWidth = v; }},
    {"body.torso_length", "metres", 0, 3, true,
     [](const P& p) { return p.body.torsoLength; }, [](P& p, double v) { p.body.torsoLength = v; }},
    {"body.torso_width", "metres", 0, 2, true,
     [](const P& p) { return p.body.torsoWidth; }, [](P& p, double v) { p.body.torsoWidth = v; }},
    {"body.torso_depth", "metres", 0, 2, true,
     [](const P& p) { return p.body.torsoDepth; }, [](P& p, double v) { p.body.torsoDepth = v; }},
    {"body.shoulder_width", "metres", 0, 2, false,
     [](const P& p) { return p.body.shoulderWidth; }, [](P& p, double v) { p.body.shoulderWidth = v; }},
    {"body.arm_length", "metres", 0, 3, true,
     [](const P& p) { return p.body.armLength; }, [](P& p, double v) { p.body.armLength = v; }},
    {"body.neck_length", "metres", 0, 1, false,
     [](const P& p) { return p.body.neckLength; }, [](P& p, double v) { p.body.neckLength = v; }},
    {"body.head_radius", "metres", 0, 1, true,
     [](const P& p) { return p.body.headRadius; }, [](P& p, double v) { p.body.headRadius = v; }},
    {"body.arm_swing", "", 0, 3, false,
     [](const P& p) { return p.body.armSwingGain; }, [](P& p, double v) { p.body.armSwingGain = v; }},
};
// clang-format on

const NumberRange* findNumberKey(std::string_view path) {
  for (const NumberRange& key : kNumberKeys)
    if (key.path == path)
      return &key;
  return nullptr;
}

std::string formatBound(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::string describeRange(const NumberRange& key) {
  std::string text = formatBound(key.minimum) + (key.minimumExclusive ? " < " : " ≤ ") +
                     "value ≤ " + formatBound(key.maximum);
  if (!key.unit.empty())
    text.append(" ").append(key.unit);
  return text;
}

std::string inQuotes(std::string_view text) {
  return "\"" + std::string(text) + "\"";
}

/// The real-valued keys with a range to search, for messages.
std::string searchableKeyList() {
  std::string list;
  for (const NumberRange& key : kNumberKeys)
    if (key.minimum < key.maximum)
      list.append(list.empty() ? "" : ", ").append(key.path);
  return list;
}

[[noreturn]] void badKey(std::string_view path, const std::string& problem) {
  throw UsageError("--keys: " + inQuotes(path) + " " + problem);
}

FitKey resolve(std::string_view path) {
  const NumberRange* key = findNumberKey(path);
  if (!key) {
    if (config::findKey(path))
      badKey(path, "is not a real-valued key (fit searches real numbers; allowed: " +
                       searchableKeyList() + ")");
    std::string message = "is not a configuration key (allowed: " + searchableKeyList() + ")";
    if (const std::string suggestion = closestConfigKey(path); !suggestion.empty())
      message += "; did you mean " + inQuotes(suggestion) + "?";
    badKey(path, message);
  }
  if (!(key->minimum < key->maximum))
    badKey(path, "is fixed (allowed: " + describeRange(*key) + "): there is nothing to search");
  FitKey fit;
  fit.path = std::string(key->path);
  fit.unit = std::string(key->unit);
  fit.allowed = describeRange(*key);
  fit.lower = key->minimumExclusive ? std::nextafter(key->minimum, key->maximum) : key->minimum;
  fit.upper = key->maximum;
  fit.get = key->get;
  fit.set = key->set;
  return fit;
}

std::string trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos)
    return {};
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

} // namespace

const std::vector<std::string>& defaultFitKeyPaths() {
  static const std::vector<std::string> paths = {
      "theta_max_deg", "step_length", "lean.c1", "lean.c2", "swing_dtheta_deg", "swing_dzeta_deg"};
  return paths;
}

std::vector<FitKey> fitKeys(const std::vector<std::string>& paths) {
  std::vector<FitKey> keys;
  for (const std::string& path : paths) {
    if (std::any_of(keys.begin(), keys.end(), [&](const FitKey& k) { return k.path == path; }))
      badKey(path, "is listed twice");
    keys.push_back(resolve(path));
  }
  return keys;
}

std::vector<FitKey> parseFitKeys(std::string_view list) {
  std::vector<std::string> paths;
  std::size_t start = 0;
  while (true) {
    const auto comma = list.find(',', start);
    const std::string entry = trimmed(list.substr(start, comma - start));
    if (entry.empty())
      throw UsageError("--keys " + inQuotes(list) + ": entry " + std::to_string(paths.size() + 1) +
                       " is empty; expected key paths separated by commas, e.g. --keys "
                       "theta_max_deg,lean.c2");
    paths.push_back(entry);
    if (comma == std::string_view::npos)
      break;
    start = comma + 1;
  }
  return fitKeys(paths);
}

} // namespace gaitscope::app
