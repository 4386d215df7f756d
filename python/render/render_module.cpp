// gaitscope._render: the pictures and the export folder (VTK), imported by the package on
// first use only, so that `import gaitscope` and the walking calls never load VTK (inside
// ParaView, whose own VTK must be the only one). The pixels are those `gaitscope render`
// writes to its PNG.
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include "config_input.h"
#include "errors.h"
#include "gaitscope/analysis/check.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope_export/export.h"
#include "gaitscope_views/frame_choice.h"
#include "gaitscope_views/offscreen.h"
#include "gaitscope_views/view_options.h"
#include "gaitscope_views/view_registry.h"
#include "interrupt.h"

namespace py = pybind11;
using namespace gaitscope;
using namespace gaitscope::python;

namespace {

/// A view of a walk or of its realism analysis (the view table's subjects; the atlas heat
/// map draws an atlas folder, not a configuration).
views::ViewKind viewOf(const std::string& name) {
  const auto view = views::parseViewKind(name);
  if (!view || views::viewRegistration(*view).subject == views::ViewSubject::Atlas)
    throw py::value_error(
        "view '" + name +
        "': unknown view (allowed: " + views::viewNames(views::ViewSubject::Walk) + "|" +
        views::viewNames(views::ViewSubject::Realism) + "; the atlas heat map is not a walk view)");
  return *view;
}

/// render: an (height, width, 3) uint8 image, top row first, as the PNG of `gaitscope render`.
py::array_t<std::uint8_t> render(const ConfigInput& input, const std::string& viewName,
                                 std::optional<int> frame, std::optional<double> cyclePercent,
                                 int width, int height, const std::string& modeName, bool normative,
                                 const std::string& referenceClass) {
  const views::ViewKind view = viewOf(viewName);
  const auto mode = views::parseDisplayMode(modeName);
  if (!mode)
    throw py::value_error("mode '" + modeName + "': unknown display mode (allowed: " +
                          views::allowedDisplayModes() + ")");
  const views::ViewRegistration& registration = views::viewRegistration(view);
  if (normative && !registration.normativeMode)
    throw py::value_error("normative=True: only view='" +
                          views::normativeViewNames("' and view='") +
                          "' have a normative mode (got view='" + viewName + "')");
  // As `render`: the map view (the walk's realism analysis) needs the analysis too.
  const bool analyse = normative || registration.subject == views::ViewSubject::Realism;
  const solver::GaitModel model = modelOf(input);
  const int walkFrames = solver::expectedFrameCount(model);
  int shown = 0;
  if (frame) {
    if (*frame < 0 || *frame >= walkFrames)
      throw py::value_error("frame " + std::to_string(*frame) + ": expected a frame index in 0.." +
                            std::to_string(walkFrames - 1) + " (this walk has " +
                            std::to_string(walkFrames) + " frames)");
    shown = *frame;
  } else if (cyclePercent) {
    const auto k = views::frameAtCyclePercent(model, *cyclePercent);
    if (!k)
      throw py::value_error("cycle_percent: this walk has no walking cycle");
    shown = *k;
  } else {
    shown = views::firstSingularEntryFrame(model, model.singularThreshold()).value_or(0);
  }
  std::string reason;
  if (!views::displayAvailable(&reason))
    throw py::value_error("render needs an X display (" + reason +
                          "); run Python under Xvfb, e.g.: xvfb-run -a -s \"-screen 0 "
                          "1280x1024x24\" python3 ...");
  const std::vector<solver::FrameData> frames = views::framesForPicture(model, shown);
  std::optional<analysis::RealismReport> report;
  views::SceneOptions sceneOptions;
  if (analyse) {
    const analysis::NormativeReference reference = io::loadDefaultNormativeReference();
    if (!referenceClass.empty() && !reference.find(referenceClass))
      throw py::value_error(
          "reference '" + referenceClass + "': " +
          analysis::UnknownReferenceClassError(referenceClass, reference.classNames()).what());
    report = analysis::analyseWalkRealism(model, reference, referenceClass); // as `render`
    sceneOptions.normative = &*report;
  }
  views::OffscreenScene scene(view, frames, model, width, height, sceneOptions);
  scene.setDisplayMode(*mode);
  scene.setWalkFrameCount(walkFrames);
  scene.setFrame(shown);
  vtkSmartPointer<vtkImageData> image = scene.capture();
  int dims[3];
  image->GetDimensions(dims);
  auto* scalars = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  if (!scalars || scalars->GetNumberOfComponents() < 3)
    throw std::runtime_error("render: the captured image is not RGB");
  const int components = scalars->GetNumberOfComponents();
  py::array_t<std::uint8_t> out({dims[1], dims[0], 3});
  std::uint8_t* to = out.mutable_data();
  const std::uint8_t* from = scalars->GetPointer(0);
  // VTK's rows run bottom-up; a PNG's (and numpy's image convention) top-down.
  for (int row = 0; row < dims[1]; ++row) {
    const std::uint8_t* source = from + std::size_t(dims[1] - 1 - row) * dims[0] * components;
    for (int x = 0; x < dims[0]; ++x)
      std::memcpy(to + (std::size_t(row) * dims[0] + x) * 3, source + std::size_t(x) * components,
                  3);
  }
  return out;
}

/// export: writes the folder; returns (folder, frames, time steps, warning).
py::tuple exportWalk(const ConfigInput& input, const std::string& out, bool force, bool ascii,
                     int every, const std::string& referenceClass) {
  if (every < 1)
    throw py::value_error("every " + std::to_string(every) + ": allowed: an integer ≥ 1");
  const solver::GaitModel model = modelOf(input);
  Interrupt interrupt;
  views::ExportOptions options;
  options.force = force;
  options.ascii = ascii;
  options.every = every;
  options.referenceClass = referenceClass;
  options.progress = [&interrupt](int, int) {
    if (interrupt.poll())
      throw solver::WalkCancelled(); // the export removes its temporary folder
  };
  views::ExportSummary summary;
  try {
    summary = interrupt.run([&] { return views::exportWalk(model, out, options); });
  } catch (const views::ExportTargetError& e) {
    throw py::value_error(std::string("out ") + e.what());
  } catch (const views::ExportWriteError& e) {
    throw std::runtime_error(std::string("export failed: ") + e.what() + "; nothing was written");
  }
  return py::make_tuple(summary.folder.string(), summary.frames, summary.timeSteps,
                        summary.warning);
}

} // namespace

PYBIND11_MODULE(_render, m) {
  m.doc() = "gaitscope's views and export (VTK; private: use gaitscope.render/export)";
  registerErrors(m, "gaitscope._core");
  py::class_<ConfigInput>(m, "ConfigInput", py::module_local())
      .def(py::init([](std::optional<std::string> path, std::optional<std::string> text,
                       std::string name, std::vector<std::string> sets) {
             return ConfigInput{std::move(path), std::move(text), std::move(name), std::move(sets)};
           }),
           py::arg("path"), py::arg("text"), py::arg("text_name"), py::arg("sets"));
  m.def("render", &render, py::arg("config"), py::arg("view"), py::arg("frame"),
        py::arg("cycle_percent"), py::arg("width"), py::arg("height"), py::arg("mode"),
        py::arg("normative"), py::arg("reference"));
  m.def("export", &exportWalk, py::arg("config"), py::arg("out"), py::arg("force"),
        py::arg("ascii"), py::arg("every"), py::arg("reference"));
}
