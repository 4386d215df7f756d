// The overrides' notices as Python warnings (config_input.h).
#include "config_input.h"

#include <pybind11/pybind11.h>

namespace gaitscope::python {

void warnIneffectiveOverrides(const ConfigInput& input, const params::GaitParameters& parameters) {
  std::vector<std::string> paths; // the keys the overrides name, as the command line's --set
  paths.reserve(input.sets.size());
  for (const std::string& set : input.sets)
    paths.push_back(set.substr(0, set.find('=')));
  for (const std::string& line : io::ineffectiveKeyNotices(parameters, paths, kOverridesLabel))
    // Stack level 2: the caller of the gaitscope function that called into the module.
    if (PyErr_WarnEx(PyExc_RuntimeWarning, line.c_str(), 2) != 0)
      throw pybind11::error_already_set();
}

} // namespace gaitscope::python
