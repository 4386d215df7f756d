// Placeholder until the export command lands; registered so main.cpp stays stable.
#include "commands.h"

namespace gaitscope::app {
void registerExportCommand(CLI::App& app) {
  auto* command = app.add_subcommand("export", "(not available yet in this build)");
  command->callback([] { throw UsageError("'export' is not available in this build yet"); });
}
} // namespace gaitscope::app
