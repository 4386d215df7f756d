// PLACEHOLDER until the key table (branch `keys`) lands in main: a hand-written copy of the
// numeric keys. Replaced by calls into gaitscope/keys.h at the merge.
#include "atlas_vocabulary.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>


namespace gaitscope::atlas_detail {
namespace {

using P = GaitParameters;

struct KeyRow {
  const char* path;
  bool integer;
  const char* unit;
  double (*get)(const P&);
  void (*set)(P&, double);
};

const std::vector<KeyRow>& keyRows() {
  static const std::vector<KeyRow> rows = {
      {"upper_leg_length", false, "metres", [](const P& p) { return p.upperLegLength; },
       [](P& p, double v) { p.upperLegLength = v; }},
      {"lower_leg_length", false, "metres", [](const P& p) { return p.lowerLegLength; },
       [](P& p, double v) { p.lowerLegLength = v; }},
      {"theta_max_deg", false, "degrees", [](const P& p) { return p.thetaMaxDeg; },
       [](P& p, double v) { p.thetaMaxDeg = v; }},
      {"step_length", false, "metres", [](const P& p) { return p.stepLength; },
       [](P& p, double v) { p.stepLength = v; }},
      {"lean.c0_deg", false, "degrees", [](const P& p) { return p.lean.c0Deg; },
       [](P& p, double v) { p.lean.c0Deg = v; }},
      {"lean.c1", false, "degrees per second", [](const P& p) { return p.lean.c1DegPerS; },
       [](P& p, double v) { p.lean.c1DegPerS = v; }},
      {"lean.c2", false, "degrees per second squared", [](const P& p) { return p.lean.c2DegPerS2; },
       [](P& p, double v) { p.lean.c2DegPerS2 = v; }},
      {"dt", false, "seconds per frame", [](const P& p) { return p.timeStep; },
       [](P& p, double v) { p.timeStep = v; }},
      {"steps_per_state", true, "frames per state",
       [](const P& p) { return double(p.stepsPerState); },
       [](P& p, double v) { p.stepsPerState = static_cast<int>(v); }},
      {"singular_threshold", false, "", [](const P& p) { return p.singularThreshold; },
       [](P& p, double v) { p.singularThreshold = v; }},
      {"swing_dtheta_deg", false, "degrees per frame", [](const P& p) { return p.swingDthetaDeg; },
       [](P& p, double v) { p.swingDthetaDeg = v; }},
      {"swing_dzeta_deg", false, "degrees per frame", [](const P& p) { return p.swingDzetaDeg; },
       [](P& p, double v) { p.swingDzetaDeg = v; }},
      {"cycles", true, "walking cycles", [](const P& p) { return double(p.cycles); },
       [](P& p, double v) { p.cycles = static_cast<int>(v); }},
      {"turn_frames", true, "frames", [](const P& p) { return double(p.turnFrames); },
       [](P& p, double v) { p.turnFrames = static_cast<int>(v); }},
      {"body.hip_width", false, "metres", [](const P& p) { return p.body.hipWidth; },
       [](P& p, double v) { p.body.hipWidth = v; }},
      {"body.torso_length", false, "metres", [](const P& p) { return p.body.torsoLength; },
       [](P& p, double v) { p.body.torsoLength = v; }},
      {"body.arm_swing", false, "", [](const P& p) { return p.body.armSwingGain; },
       [](P& p, double v) { p.body.armSwingGain = v; }},
  };
  return rows;
}

const KeyRow* findRow(std::string_view path) {
  for (const KeyRow& row : keyRows())
    if (path == row.path)
      return &row;
  return nullptr;
}

std::string shortest(double value) {
  char text[64];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

} // namespace

std::optional<NumericKey> findNumericKey(std::string_view path, std::string& why) {
  if (path == "direction" || path == "solver" || path == "reverse_at_cycle") {
    why = "takes words, not numbers";
    return std::nullopt;
  }
  const KeyRow* row = findRow(path);
  if (!row) {
    why = "unknown configuration key; numeric keys:";
    for (const KeyRow& r : keyRows())
      why += std::string(" ") + r.path;
    return std::nullopt;
  }
  return NumericKey{row->path, row->integer, row->unit};
}

double readNumericKey(const GaitParameters& parameters, std::string_view path) {
  const KeyRow* row = findRow(path);
  if (!row)
    throw std::invalid_argument("not a numeric key: " + std::string(path));
  return row->get(parameters);
}

void writeNumericKey(GaitParameters& parameters, std::string_view path, double value) {
  const KeyRow* row = findRow(path);
  if (!row)
    throw std::invalid_argument("not a numeric key: " + std::string(path));
  row->set(parameters, value);
}

std::vector<std::pair<std::string, std::string>> describeConfiguration(const GaitParameters& p) {
  std::vector<std::pair<std::string, std::string>> entries;
  for (const KeyRow& row : keyRows())
    entries.emplace_back(row.path, shortest(row.get(p)));
  entries.emplace_back("direction", toString(p.direction));
  entries.emplace_back("reverse_at_cycle",
                       p.reverseAtCycle ? std::to_string(*p.reverseAtCycle) : "null");
  entries.emplace_back("solver", toString(p.solver));
  return entries;
}

void applyConfigurationEntry(GaitParameters& p, std::string_view path, std::string_view text) {
  if (path == "direction") {
    p.direction = text == "left" ? WalkDirection::Left : WalkDirection::Right;
    return;
  }
  if (path == "solver") {
    p.solver = text == "paper" ? SolverMode::Paper : SolverMode::Corrected;
    return;
  }
  if (path == "reverse_at_cycle") {
    p.reverseAtCycle =
        text == "null" ? std::nullopt : std::optional<int>(std::stoi(std::string(text)));
    return;
  }
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size())
    throw std::invalid_argument("key " + std::string(path) + ": cannot read '" + std::string(text) +
                                "'");
  writeNumericKey(p, path, value);
}

} // namespace gaitscope::atlas_detail
