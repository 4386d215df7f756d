// A parameter set as a complete configuration file: every key of core's table at its path.
#include "gaitscope/io/config_output.h"

#include "gaitscope/io/dotted_json.h"
#include "gaitscope/io/key_json.h"
#include "gaitscope/io/output_target.h"
#include "gaitscope/params/keys.h"

using namespace gaitscope::params;

namespace gaitscope::io {

nlohmann::ordered_json configurationJson(const GaitParameters& parameters) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const ConfigKey& key : configKeys())
    setAtDottedPath(out, key.path, config::toJson(key.get(parameters)));
  return out;
}

void writeConfiguration(const std::filesystem::path& target, const GaitParameters& parameters) {
  io::writeOutputFile(target, configurationJson(parameters).dump(2) + "\n");
}

} // namespace gaitscope::io
