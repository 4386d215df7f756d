// `[CONFIG] [--set key=value]...` on a command; reading them is gaitscope_config's job.
#include <iostream>

#include "commands.h"

using namespace gaitscope::params;
using namespace gaitscope::io;
using namespace gaitscope::solver;

namespace gaitscope::app {

void addConfigOptions(CLI::App& command, ConfigOptions& options) {
  options.setLabel = "--set"; // the library's messages name an override by its flag
  options.notice = [](const std::string& line) { std::cerr << "gaitscope: " << line << "\n"; };
  command
      .add_option("config", options.configPath,
                  "JSON configuration file; keys left out keep their defaults (the built-in "
                  "defaults are data/default.json)")
      ->type_name("CONFIG");
  command
      .add_option("--set", options.sets,
                  "Override one key after CONFIG, by JSON path: --set lean.c2=-500, "
                  "--set direction=left (repeatable, applied in order)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

} // namespace gaitscope::app
