// A parameter set as a complete configuration file.
#include "config_output.h"

#include <fstream>

#include "commands.h"
#include "gaitscope_views/atomic_file.h"

namespace gaitscope::app {

// TRANSITIONAL: when core's key table (gaitscope/keys.h) lands, this is one loop over
// configKeys() setting each key's get() at its dotted path.
nlohmann::ordered_json configurationJson(const GaitParameters& p) {
  using Json = nlohmann::ordered_json;
  Json out;
  out["upper_leg_length"] = p.upperLegLength;
  out["lower_leg_length"] = p.lowerLegLength;
  out["theta_max_deg"] = p.thetaMaxDeg;
  out["step_length"] = p.stepLength;
  out["lean"] = {{"c0_deg", p.lean.c0Deg}, {"c1", p.lean.c1DegPerS}, {"c2", p.lean.c2DegPerS2}};
  out["dt"] = p.timeStep;
  out["steps_per_state"] = p.stepsPerState;
  out["singular_threshold"] = p.singularThreshold;
  out["swing_dtheta_deg"] = p.swingDthetaDeg;
  out["swing_dzeta_deg"] = p.swingDzetaDeg;
  out["cycles"] = p.cycles;
  out["direction"] = toString(p.direction);
  out["reverse_at_cycle"] = p.reverseAtCycle ? Json(*p.reverseAtCycle) : Json(nullptr);
  out["turn_frames"] = p.turnFrames;
  out["solver"] = toString(p.solver);
  const BodyDimensions& b = p.body;
  out["body"] = {{"hip_width", b.hipWidth},           {"torso_length", b.torsoLength},
                 {"torso_width", b.torsoWidth},       {"torso_depth", b.torsoDepth},
                 {"shoulder_width", b.shoulderWidth}, {"arm_length", b.armLength},
                 {"neck_length", b.neckLength},       {"head_radius", b.headRadius},
                 {"arm_swing", b.armSwingGain}};
  return out;
}

void writeConfiguration(const std::filesystem::path& target, const GaitParameters& parameters) {
  const std::string text = configurationJson(parameters).dump(2) + "\n";
  try {
    views::writeAtomically(target, ".json", [&](const std::filesystem::path& temporary) {
      std::ofstream out(temporary, std::ios::binary);
      out << text;
      out.close();
      if (!out)
        throw std::runtime_error("cannot write " + temporary.string());
    });
  } catch (const std::exception& e) {
    throw RuntimeFailure("cannot write the configuration \"" + target.string() + "\": " + e.what());
  }
}

} // namespace gaitscope::app
