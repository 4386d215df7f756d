#pragma once
// Private to the app: a parameter set written back as a complete configuration file, one
// that every command reads to exactly the same parameters.

#include <filesystem>

#include <nlohmann/json.hpp>

#include "gaitscope/params/parameters.h"

namespace gaitscope::io {

/// Every key of the configuration, nested by its JSON path, in documentation order; numbers
/// in their shortest round-trip form.
nlohmann::ordered_json configurationJson(const params::GaitParameters& parameters);

/// Writes configurationJson(parameters) to `target` by the output rules (README, "Output
/// conventions": a file is replaced only by a complete one). Throws io::OutputTargetError
/// or io::OutputWriteError.
void writeConfiguration(const std::filesystem::path& target,
                        const params::GaitParameters& parameters);

} // namespace gaitscope::io
