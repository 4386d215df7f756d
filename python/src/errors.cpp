#include "errors.h"

#include <string>
#include <utility>

#include "gaitscope/analysis/normative.h"
#include "gaitscope/fit/fit_error.h"
#include "gaitscope/io/config.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope/sweep/atlas.h"

namespace py = pybind11;

namespace gaitscope::python {
namespace {

PyObject* configError = nullptr;
PyObject* fitError = nullptr;
PyObject* normativeDataError = nullptr;
PyObject* walkError = nullptr;

PyObject* newException(py::module_& module, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("gaitscope.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (!type)
    throw py::error_already_set();
  module.add_object(name, py::handle(type));
  return type;
}

void createErrors(py::module_& module);
void registerTranslator();

} // namespace

void registerErrors(py::module_& module, const char* owner) {
  if (owner) {
    const py::module_ source = py::module_::import(owner);
    for (auto [name, type] : {std::pair{"ConfigError", &configError},
                              {"FitError", &fitError},
                              {"NormativeDataError", &normativeDataError},
                              {"WalkError", &walkError}}) {
      *type = py::object(source.attr(name)).release().ptr(); // kept for the process
      module.add_object(name, py::handle(*type));
    }
  } else {
    createErrors(module);
  }
  registerTranslator();
}

namespace {

void createErrors(py::module_& module) {
  configError = newException(
      module, "ConfigError", PyExc_ValueError,
      "A configuration that cannot be walked: an unknown key (with the nearest known key as a "
      "suggestion), a value of the wrong kind or out of its range, or keys that together give "
      "an infeasible walk. The message is the command line's.");
  fitError = newException(module, "FitError", PyExc_ValueError,
                          "fit cannot run: unknown or unsuitable keys, or a start that fails "
                          "check or has no complete stride of each leg.");
  normativeDataError = newException(module, "NormativeDataError", PyExc_RuntimeError,
                                    "The shipped normative gait data cannot be read.");
  walkError = newException(module, "WalkError", PyExc_RuntimeError,
                           "The walk stopped: a leg lost reach of its target mid-walk.");
}

void registerTranslator() {
  py::register_exception_translator([](std::exception_ptr pointer) {
    try {
      if (pointer)
        std::rethrow_exception(pointer);
    } catch (const io::UsageError& e) {
      PyErr_SetString(configError, e.what());
    } catch (const fit::FitError& e) {
      PyErr_SetString(fitError, e.what());
    } catch (const sweep::AtlasUsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const ReferenceClassError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const analysis::UnknownReferenceClassError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const analysis::NormativeDataError& e) {
      PyErr_SetString(normativeDataError, e.what());
    } catch (const solver::ReachLostError& e) {
      PyErr_SetString(walkError,
                      (std::string("the walk stopped: ") + e.what() +
                       ". Try a shorter step_length, or run gaitscope.check() with the same "
                       "configuration")
                          .c_str());
    }
  });
}

} // namespace

} // namespace gaitscope::python
