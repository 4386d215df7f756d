// gaitscope: command-line entry point. Thin: subcommands live in cmd_*.cpp.
#include <cerrno>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "gaitscope/io/output_target.h"
#include "gaitscope/io/signal_cleanup.h"
#include "gaitscope/params/version.h"
#include "gaitscope_views/vtk_messages.h"
#include "parse_errors.h"
#include "standard_output.h"

using namespace gaitscope::params;
using namespace gaitscope::io;

namespace {

using namespace gaitscope::app;
using namespace gaitscope::solver;

/// The exit status once the command is done: whatever it printed must have reached standard
/// output (`check > /dev/full` fails with exit 3 and the reason). A reader that closed the
/// pipe early (`| head`) is not a failure.
int finishStandardOutput(StandardOutputBuffer& out, int status) {
  std::cout.flush();
  const int error = out.finish();
  if (error == 0 || error == EPIPE)
    return status;
  std::cerr << "gaitscope: cannot write the results to standard output: " << std::strerror(error)
            << "\n";
  return kExitRuntime;
}

int runCommand(int argc, char** argv) {
  CLI::App app{"gaitscope: kinematics of human walking, with its singularities in view.\n"
               "Run 'gaitscope <command> --help' for a command's options.",
               "gaitscope"};
  app.set_version_flag("--version", std::string("gaitscope ") + gaitscope::params::kVersion);
  app.require_subcommand(1);
  registerSimulateCommand(app);
  registerCheckCommand(app);
  registerRenderCommand(app);
  registerExportCommand(app);
  registerViewCommand(app);
  registerAtlasCommand(app);
  registerKeysCommand(app);
  registerFitCommand(app);
  registerReportCommand(app);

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
  } catch (const FlagError& e) {
    std::cerr << "gaitscope: " << e.what() << "\n" << usageHint(app) << "\n";
    return kExitUsage;
  } catch (const UsageError& e) {
    std::cerr << "gaitscope: " << e.what() << "\n";
    return kExitUsage;
  } catch (const RuntimeFailure& e) {
    std::cerr << "gaitscope: " << e.what() << "\n";
    return kExitRuntime;
  } catch (const CheckFailed&) {
    return kExitCheckFailed;
  } catch (const QuietExit& exit) {
    return exit.code;
  } catch (const gaitscope::io::OutputReaderClosed&) {
    return kExitOk; // the consumer took what it wanted (README, "Output conventions")
  } catch (const gaitscope::io::OutputTargetError& e) {
    std::cerr << "gaitscope: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "gaitscope: error: " << e.what() << "\n";
    return kExitRuntime;
  }
  return kExitOk;
}

} // namespace

int main(int argc, char** argv) {
  // Interrupts remove unfinished outputs; VTK speaks in gaitscope's messages.
  gaitscope::io::installSignalCleanup();
  gaitscope::views::routeVtkMessages();
  StandardOutputBuffer out;
  const int status = runCommand(argc, argv);
  return finishStandardOutput(out, status);
}
