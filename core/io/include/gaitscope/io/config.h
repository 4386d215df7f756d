#pragma once
/// @file config.h
/// The app's configuration reading as a library (gaitscope_config): a JSON document and
/// `--set key=value` overrides into a validated GaitModel, with every message naming the
/// key, the value and what is allowed. Core + nlohmann-json only (no VTK, no CLI11), so the
/// `gaitscope` executable and the fuzz target `fuzz_config` run the same code.

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/gait_model.h"

namespace gaitscope::io {

/// A usage or configuration error: printed as "gaitscope: <message>", exit code 2.
class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// `[CONFIG] [--set key=value]…`, shared by every command that runs a walk.
struct ConfigOptions {
  std::string configPath;        ///< empty: the built-in defaults (= data/default.json)
  std::vector<std::string> sets; ///< "key=value", applied after the file, in order
};

/// Reads the configuration file and the --set overrides into parameters and validates
/// them. Throws UsageError naming the key, the value and what is allowed.
solver::GaitModel loadModel(const ConfigOptions& options);
/// The same parameters without the validation (types are checked; ranges and feasibility
/// are not): the base of an atlas, whose cells are validated one by one.
params::GaitParameters loadParameters(const ConfigOptions& options);
/// True when CONFIG or a --set was given.
inline bool hasConfiguration(const ConfigOptions& options) {
  return !options.configPath.empty() || !options.sets.empty();
}

/// loadModel() on a configuration document already in memory: `configText` is what the
/// file would contain (nothing: no file, the built-in defaults), `fileName` the name its
/// messages give it ("config file \"<fileName>\": …"), `sets` the --set overrides.
solver::GaitModel loadModelFromText(const std::optional<std::string_view>& configText,
                                    const std::string& fileName,
                                    const std::vector<std::string>& sets);
/// loadParameters() on a configuration document already in memory (see loadModelFromText).
params::GaitParameters loadParametersFromText(const std::optional<std::string_view>& configText,
                                              const std::string& fileName,
                                              const std::vector<std::string>& sets);

} // namespace gaitscope::io
