// A parameter set as a complete configuration file: every key of core's table at its path.
#include "config_output.h"

#include "dotted_json.h"
#include "gaitscope/keys.h"
#include "gaitscope_config/key_json.h"
#include "gaitscope_views/output_target.h"

namespace gaitscope::app {

nlohmann::ordered_json configurationJson(const GaitParameters& parameters) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const ConfigKey& key : configKeys())
    setAtDottedPath(out, key.path, config::toJson(key.get(parameters)));
  return out;
}

void writeConfiguration(const std::filesystem::path& target, const GaitParameters& parameters) {
  views::writeOutputFile(target, configurationJson(parameters).dump(2) + "\n");
}

} // namespace gaitscope::app
