#pragma once
/// @file config.h
/// The configuration reading: a JSON document and `key=value` overrides into a validated
/// GaitModel, with every message naming the key, the value and what is allowed. Core +
/// nlohmann-json only (no VTK, no CLI11), so the `gaitscope` executable and the fuzz
/// target `fuzz_config` run the same code. Messages name an override by `setLabel` (the
/// command line passes its flag, "--set").

#include <functional>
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

/// A configuration file and overrides (the command line's `[CONFIG] [--set key=value]…`).
struct ConfigOptions {
  std::string configPath;        ///< empty: the built-in defaults (= data/default.json)
  std::vector<std::string> sets; ///< "key=value", applied after the file, in order
  /// How messages name an override, before its text: "set lean.c2=x: …".
  std::string setLabel = "set";
  /// Told one line (without the "gaitscope: " prefix) for each override of a key that the
  /// walk's model does not read (an `extended.*` key on a seed walk, a seed-only key on an
  /// extended one): it is accepted and has no effect. Nothing when empty.
  std::function<void(const std::string&)> notice;
};

/// The notices of ConfigOptions::notice for overrides of the keys `fromSets` on a walk of
/// `parameters`: one line per key its model does not read, in order, each key once.
std::vector<std::string> ineffectiveKeyNotices(const params::GaitParameters& parameters,
                                               const std::vector<std::string>& fromSets,
                                               const std::string& setLabel);

/// Reads the configuration file and the overrides into parameters and validates them.
/// Throws UsageError naming the key, the value and what is allowed.
solver::GaitModel loadModel(const ConfigOptions& options);
/// The same parameters without the validation (types are checked; ranges and feasibility
/// are not): the base of an atlas, whose cells are validated one by one.
params::GaitParameters loadParameters(const ConfigOptions& options);
/// True when a file or an override was given.
inline bool hasConfiguration(const ConfigOptions& options) {
  return !options.configPath.empty() || !options.sets.empty();
}

/// loadModel() on a configuration document already in memory: `configText` is what the
/// file would contain (nothing: no file, the built-in defaults), `fileName` the name its
/// messages give it ("config file \"<fileName>\": …"), `sets` the overrides, named by
/// `setLabel` as in ConfigOptions.
solver::GaitModel loadModelFromText(const std::optional<std::string_view>& configText,
                                    const std::string& fileName,
                                    const std::vector<std::string>& sets,
                                    const std::string& setLabel = "set");
/// loadParameters() on a configuration document already in memory (see loadModelFromText).
params::GaitParameters loadParametersFromText(const std::optional<std::string_view>& configText,
                                              const std::string& fileName,
                                              const std::vector<std::string>& sets,
                                              const std::string& setLabel = "set");

} // namespace gaitscope::io
