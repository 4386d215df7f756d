// gaitscope: command-line entry point. Thin: subcommands live in cmd_*.cpp.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "gaitscope/version.h"
#include "parse_errors.h"

int main(int argc, char** argv) {
  using namespace gaitscope::app;
  CLI::App app{"gaitscope: kinematics of human walking, with its singularities in view.\n"
               "Run 'gaitscope <command> --help' for a command's options.",
               "gaitscope"};
  app.set_version_flag("--version", std::string("gaitscope ") + gaitscope::kVersion);
  app.require_subcommand(1);
  registerSimulateCommand(app);
  registerCheckCommand(app);
  registerRenderCommand(app);
  registerExportCommand(app);
  registerViewCommand(app);
  registerKeysCommand(app);

  // CLI11 would report "A subcommand is required" for a mistyped command: name it instead.
  std::string commands;
  bool known = false;
  for (const auto* command : app.get_subcommands({})) {
    commands += (commands.empty() ? "" : ", ") + command->get_name();
    known = known || (argc > 1 && command->check_name(argv[1]));
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::cerr << "gaitscope: unknown command '" << argv[1] << "' (allowed: " << commands
              << ")\nRun 'gaitscope --help' for usage.\n";
    return kExitUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "gaitscope: " << describeParseError(app, e) << "\n" << usageHint(app) << "\n";
    return kExitUsage;
  } catch (const UsageError& e) {
    std::cerr << "gaitscope: " << e.what() << "\n";
    return kExitUsage;
  } catch (const RuntimeFailure& e) {
    std::cerr << "gaitscope: " << e.what() << "\n";
    return kExitRuntime;
  } catch (const CheckFailed&) {
    return kExitCheckFailed;
  } catch (const std::exception& e) {
    std::cerr << "gaitscope: error: " << e.what() << "\n";
    return kExitRuntime;
  }
  return kExitOk;
}
