// gaitscope: command-line entry point. Thin: subcommands live in cmd_*.cpp.
#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <system_error>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/io/output_target.h"
#include "gaitscope/io/signal_cleanup.h"
#include "gaitscope/params/version.h"
#include "help_texts.h"
#include "parse_errors.h"
#include "standard_output.h"

#if !defined(GAITSCOPE_WITH_VTK)
#error "GAITSCOPE_WITH_VTK must be 0 or 1 (app/CMakeLists.txt)"
#endif
#if GAITSCOPE_WITH_VTK
#include "gaitscope_views/vtk_messages.h"
/// A command that needs VTK: registered in a build with VTK, named as missing without.
#define GAITSCOPE_VTK_COMMAND(add) add
#else
#define GAITSCOPE_VTK_COMMAND(add) nullptr
#endif

using namespace gaitscope::params;
using namespace gaitscope::io;

namespace {

using namespace gaitscope::app;
using namespace gaitscope::solver;

/// Every command, in the order of the help. `add` is null for a command this build lacks
/// (built with GAITSCOPE_WITH_VTK=OFF): typed, it says it needs VTK.
struct CommandEntry {
  const char* name;
  void (*add)(CLI::App&);
};
constexpr CommandEntry kCommands[] = {
    {"simulate", registerSimulateCommand},
    {"check", registerCheckCommand},
    {"render", GAITSCOPE_VTK_COMMAND(registerRenderCommand)},
    {"export", GAITSCOPE_VTK_COMMAND(registerExportCommand)},
    {"view", GAITSCOPE_VTK_COMMAND(registerViewCommand)},
    {"atlas", GAITSCOPE_VTK_COMMAND(registerAtlasCommand)},
    {"keys", registerKeysCommand},
    {"fit", registerFitCommand},
    {"report", GAITSCOPE_VTK_COMMAND(registerReportCommand)},
};

/// The commands of kCommands this build lacks, comma-separated (empty: none).
std::string missingCommands() {
  std::string missing;
  for (const CommandEntry& command : kCommands)
    if (!command.add)
      missing += (missing.empty() ? "" : ", ") + std::string(command.name);
  return missing;
}

/// An installed executable (<prefix>/bin/gaitscope) reads the data installed beside it
/// (<prefix>/share/gaitscope), wherever the prefix was put; a build tree's is not installed.
void useInstalledData() {
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error)
    return;
  if (const auto data = installedDataDirectoryOf(executable))
    setInstalledDataDirectory(*data);
}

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
  for (const CommandEntry& command : kCommands)
    if (command.add)
      command.add(app);
  const std::string missing = missingCommands();
  if (!missing.empty())
    app.footer("Not in this build (it was built without VTK): " + missing + ".");

  // CLI11 would report "A subcommand is required" for a mistyped command: name it instead.
  std::string commands;
  bool known = false;
  for (const auto* command : app.get_subcommands({})) {
    commands += (commands.empty() ? "" : ", ") + command->get_name();
    known = known || (argc > 1 && command->check_name(argv[1]));
  }
  for (const CommandEntry& command : kCommands) {
    if (argc > 1 && !command.add && std::string_view(argv[1]) == command.name) {
      std::cerr << "gaitscope: '" << command.name
                << "' needs a build with VTK (this one was built with GAITSCOPE_WITH_VTK=OFF; "
                   "available: "
                << commands << ")\n";
      return kExitUsage;
    }
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::cerr << "gaitscope: unknown command '" << argv[1] << "' (allowed: " << commands
              << ")\nRun 'gaitscope --help' for usage.\n";
    return kExitUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    fillDeferredHelpTexts();
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    fillDeferredHelpTexts();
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
    std::cerr << "gaitscope: " << outputTargetMessage(e) << "\n";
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
#if GAITSCOPE_WITH_VTK
  gaitscope::views::routeVtkMessages();
#endif
  useInstalledData();
  StandardOutputBuffer out;
  const int status = runCommand(argc, argv);
  return finishStandardOutput(out, status);
}
