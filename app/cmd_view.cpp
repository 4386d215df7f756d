// Placeholder until the view command lands; registered so main.cpp stays stable.
#include "commands.h"

namespace gaitscope::app {
void registerViewCommand(CLI::App& app) {
  auto* command = app.add_subcommand("view", "(not available yet in this build)");
  command->callback([] { throw UsageError("'view' is not available in this build yet"); });
}
} // namespace gaitscope::app
