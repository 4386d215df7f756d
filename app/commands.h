#pragma once
// The gaitscope subcommands. Each lives in its own cmd_*.cpp and registers itself on the
// top-level CLI11 app; main.cpp only wires them up and maps errors to exit codes.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "gaitscope/io/config.h" // UsageError, ConfigOptions, loadModel, loadParameters
#include "gaitscope/io/output_target.h"
#include "gaitscope/params/parameters.h"

namespace gaitscope::app {

/// Exit codes shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1; ///< `check`: the walk misses its limits
inline constexpr int kExitUsage = 2;       ///< bad flags, config files, keys or values
inline constexpr int kExitRuntime = 3;     ///< the run failed (reach lost, I/O error)

/// A bad flag or flag value (the message names the flag, the value given and what is
/// allowed): exit code 2, and the command's usage hint follows the message, as it follows
/// CLI11's parse errors ("Run 'gaitscope atlas --help' for usage.").
class FlagError : public io::UsageError {
public:
  using io::UsageError::UsageError;
};

/// A run-time failure (reach lost, unwritable output): exit code 3.
class RuntimeFailure : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Thrown by `check` after printing, to exit with code 1.
struct CheckFailed {};

/// Exit with `code` without printing: an MPI rank other than 0 whose failure rank 0 reports.
struct QuietExit {
  int code = kExitRuntime;
};

/// Call inside a catch block: turns the output error being handled into the command's
/// error with `flag` in front of its message ("--csv 'x.csv': cannot write: No space left
/// on device"): OutputTargetError -> UsageError, OutputWriteError -> RuntimeFailure; a
/// closed reader (OutputReaderClosed) and every other exception propagate unchanged.
[[noreturn]] void rethrowOutputError(const std::string& flag);

/// The message of an output target error with the command line's remedy ("; pass --force
/// to replace it" for a folder that --force would replace).
std::string outputTargetMessage(const io::OutputTargetError& error);

/// Adds `[CONFIG] [--set key=value]…` to a command that runs a walk.
void addConfigOptions(CLI::App& command, io::ConfigOptions& options);

void registerSimulateCommand(CLI::App& app);
void registerCheckCommand(CLI::App& app);
void registerRenderCommand(CLI::App& app);
void registerExportCommand(CLI::App& app);
void registerViewCommand(CLI::App& app);
void registerAtlasCommand(CLI::App& app);
void registerKeysCommand(CLI::App& app);
void registerFitCommand(CLI::App& app);
void registerReportCommand(CLI::App& app);

} // namespace gaitscope::app
