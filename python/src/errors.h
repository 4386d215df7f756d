#pragma once
// The Python exceptions of gaitscope and the translation of the libraries' exceptions into
// them, each with the command line's message (without its "gaitscope: " prefix):
//   io::UsageError (a bad configuration, key or value) -> gaitscope.ConfigError (ValueError)
//   fit::FitError (bad keys, a start that cannot be fitted) -> gaitscope.FitError (ValueError)
//   sweep::AtlasUsageError, an unknown reference class  -> ValueError
//   analysis::NormativeDataError (the shipped data)     -> gaitscope.NormativeDataError
//   (RuntimeError) solver::ReachLostError (a leg lost reach mid-walk)  -> gaitscope.WalkError
//   (RuntimeError)

#include <stdexcept>

#include <pybind11/pybind11.h>

namespace gaitscope::python {

/// An unknown normative reference class asked for by name.
class ReferenceClassError : public std::invalid_argument {
public:
  using std::invalid_argument::invalid_argument;
};

/// Creates the exception classes on `module` and registers the translator; with `owner`,
/// the name of a module that created them already, uses that module's classes (so that
/// gaitscope._render raises the same gaitscope.ConfigError as gaitscope._core).
void registerErrors(pybind11::module_& module, const char* owner = nullptr);

} // namespace gaitscope::python
