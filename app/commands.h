#pragma once
// The gaitscope subcommands. Each lives in its own cmd_*.cpp and registers itself on the
// top-level CLI11 app; main.cpp only wires them up and maps errors to exit codes.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "gaitscope/parameters.h"

namespace gaitscope::app {

/// Exit codes shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1; ///< `check`: the walk misses its limits
inline constexpr int kExitUsage = 2;       ///< bad flags, config files, keys or values
inline constexpr int kExitRuntime = 3;     ///< the run failed (reach lost, I/O error)

/// A usage or configuration error: printed as "gaitscope: <message>", exit code 2.
class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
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

/// `[CONFIG] [--set key=value]…`, shared by every command that runs a walk.
struct ConfigOptions {
  std::string configPath;        ///< empty: the built-in defaults (= data/default.json)
  std::vector<std::string> sets; ///< "key=value", applied after the file, in order
};
void addConfigOptions(CLI::App& command, ConfigOptions& options);

/// Reads the configuration file and the --set overrides into parameters and validates
/// them. Throws UsageError naming the key, the value and what is allowed.
GaitModel loadModel(const ConfigOptions& options);
/// The same parameters without the validation (types are checked; ranges and feasibility
/// are not): the base of an atlas, whose cells are validated one by one.
GaitParameters loadParameters(const ConfigOptions& options);
/// True when CONFIG or a --set was given.
inline bool hasConfiguration(const ConfigOptions& options) {
  return !options.configPath.empty() || !options.sets.empty();
}

/// The known key path closest to an unknown one (the same name in another group, else a
/// near miss), or empty: the "did you mean" of every message about a key.
std::string closestConfigKey(std::string_view unknownPath);

void registerSimulateCommand(CLI::App& app);
void registerCheckCommand(CLI::App& app);
void registerRenderCommand(CLI::App& app);
void registerExportCommand(CLI::App& app);
void registerViewCommand(CLI::App& app);
void registerAtlasCommand(CLI::App& app);
void registerKeysCommand(CLI::App& app);
void registerFitCommand(CLI::App& app);

} // namespace gaitscope::app
