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

/// Tells Python (a RuntimeWarning) each override that the walk's model does not read, as
/// the command line tells it on standard error (io::ineffectiveKeyNotices). Needs the GIL;
/// throws pybind11::error_already_set when warnings are errors.
void warnIneffectiveOverrides(const ConfigInput& input, const params::GaitParameters& parameters);

/// The validated model; throws io::UsageError with the command line's message.
inline solver::GaitModel modelOf(const ConfigInput& input) {
  solver::GaitModel model =
      input.path ? io::loadModel({*input.path, input.sets, kOverridesLabel, {}})
                 : io::loadModelFromText(input.text, input.textName, input.sets, kOverridesLabel);
  warnIneffectiveOverrides(input, model.parameters());
  return model;
}

/// The parameters without validation (an atlas's base).
inline params::GaitParameters parametersOf(const ConfigInput& input) {
  params::GaitParameters parameters =
      input.path
          ? io::loadParameters({*input.path, input.sets, kOverridesLabel, {}})
          : io::loadParametersFromText(input.text, input.textName, input.sets, kOverridesLabel);
  warnIneffectiveOverrides(input, parameters);
  return parameters;
}

} // namespace gaitscope::python
