// Placeholder until the render command lands; registered so main.cpp stays stable.
#include "commands.h"

namespace gaitscope::app {
void registerRenderCommand(CLI::App& app) {
  auto* command = app.add_subcommand("render", "(not available yet in this build)");
  command->callback([] { throw UsageError("'render' is not available in this build yet"); });
}
} // namespace gaitscope::app
