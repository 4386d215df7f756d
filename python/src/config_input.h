#pragma once
// How the Python layer hands a configuration to the C++ calls: a file path, a JSON text
// (from a dict) or nothing (the defaults), then the overrides as `--set` texts.

#include <optional>
#include <string>
#include <vector>

#include "gaitscope/io/config.h"

namespace gaitscope::python {

struct ConfigInput {
  std::optional<std::string> path; ///< a configuration file
  std::optional<std::string> text; ///< a configuration document (a dict as JSON)
  std::string textName;            ///< what messages call the document
  std::vector<std::string> sets;   ///< "key=value", applied after the file or document
};

/// How messages name an entry of `overrides`: "overrides lean.c2=x: …" (the command line
/// says "--set").
inline const std::string kOverridesLabel = "overrides";

/// The validated model; throws io::UsageError with the command line's message.
inline solver::GaitModel modelOf(const ConfigInput& input) {
  if (input.path)
    return io::loadModel({*input.path, input.sets, kOverridesLabel});
  return io::loadModelFromText(input.text, input.textName, input.sets, kOverridesLabel);
}

/// The parameters without validation (an atlas's base).
inline params::GaitParameters parametersOf(const ConfigInput& input) {
  if (input.path)
    return io::loadParameters({*input.path, input.sets, kOverridesLabel});
  return io::loadParametersFromText(input.text, input.textName, input.sets, kOverridesLabel);
}

} // namespace gaitscope::python
