// A parameter set as a complete configuration file: every key of core's table at its path.
#include "config_output.h"

#include <fstream>

#include "commands.h"
#include "config_schema.h"
#include "dotted_json.h"
#include "gaitscope/keys.h"
#include "gaitscope_views/atomic_file.h"

namespace gaitscope::app {

nlohmann::ordered_json configurationJson(const GaitParameters& parameters) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const ConfigKey& key : configKeys())
    setAtDottedPath(out, key.path, config::toJson(key.get(parameters)));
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
