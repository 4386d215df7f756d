// gaitscope._core: the walking part of the Python module (no VTK). A thin skin over the
// libraries: the key table, the walk into one numpy block (the frame-column table's
// columns), check's JSON, the atlas's cells and fit. The Python package (gaitscope/) checks
// the arguments and shapes the results; every call that runs long releases the GIL and
// stops on Ctrl-C (interrupt.h).
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "config_input.h"
#include "errors.h"
#include "gaitscope/analysis/check.h"
#include "gaitscope/analysis/normative.h"
#include "gaitscope/fit/fit_keys.h"
#include "gaitscope/fit/fit_search.h"
#include "gaitscope/io/check_report.h"
#include "gaitscope/io/config_output.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/io/key_tables.h"
#include "gaitscope/params/version.h"
#include "gaitscope/solver/frame_columns.h"
#include "gaitscope/solver/frame_row_writer.h"
#include "gaitscope/solver/kinematics.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope/sweep/atlas.h"
#include "gaitscope/sweep/atlas_cell.h"
#include "gaitscope/sweep/atlas_cells.h"
#include "gaitscope/sweep/atlas_compute.h"
#include "interrupt.h"

namespace py = pybind11;
using namespace gaitscope;
using namespace gaitscope::python;

namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846; // as the export's field

ConfigInput configInput(std::optional<std::string> path, std::optional<std::string> text,
                        std::string textName, std::vector<std::string> sets) {
  return {std::move(path), std::move(text), std::move(textName), std::move(sets)};
}

/// The walk's columns: the CSV's in its order (solver::csvColumns), or with `extra` the ones
/// only an export's frame files carry (the ParaView plugin's extra arrays), in table order.
std::vector<const solver::FrameColumn*> walkColumns(bool extra) {
  if (!extra) {
    const auto csv = solver::csvColumns();
    return {csv.begin(), csv.end()};
  }
  std::vector<const solver::FrameColumn*> chosen;
  for (const solver::FrameColumn& column : solver::frameColumns())
    if (column.fieldData && !column.csv)
      chosen.push_back(&column);
  return chosen;
}

/// walkColumns as (name, kind) pairs, kind "integer", "real" or "text".
py::list frameColumnList(bool extra) {
  py::list out;
  for (const solver::FrameColumn* column : walkColumns(extra))
    out.append(py::make_tuple(column->name, std::string(solver::columnKindName(column->kind))));
  return out;
}

/// The row writer of walkColumns(extra): the CSV's numbers, or the frame files' for the
/// extra columns (angles in degrees either way; the IK branch as 0 regular, 1 singular).
const solver::FrameRowWriter& rowWriter(bool extra) {
  static const solver::FrameRowWriter csv(walkColumns(false), solver::FrameRowWriter::Values::Csv);
  static const solver::FrameRowWriter field(walkColumns(true),
                                            solver::FrameRowWriter::Values::Field);
  return extra ? field : csv;
}

/// The whole walk as an (frames, columns) float64 block, one row per frame in walkColumns'
/// order. Frames are written straight into the array, each row by the row writer (one block
/// copy for the joints, no reader calls).
py::array_t<double> simulate(const ConfigInput& input, bool extra) {
  const solver::GaitModel model = modelOf(input);
  const solver::FrameRowWriter& writer = rowWriter(extra);
  const auto frames = static_cast<py::ssize_t>(solver::expectedFrameCount(model));
  const auto width = static_cast<py::ssize_t>(writer.width());
  py::array_t<double> block({frames, width});
  double* out = block.mutable_data();
  Interrupt interrupt;
  interrupt.run([&] {
    solver::WalkSimulator simulator(model);
    int untilPoll = solver::kCancelPollFrames;
    for (py::ssize_t row = 0;; ++row) {
      const solver::FrameData& frame = row == 0 ? simulator.current() : simulator.advance();
      if (row >= frames)
        throw std::logic_error("gaitscope: the walk has more frames than expectedFrameCount");
      writer.write(frame, out + row * width);
      if (simulator.finished()) {
        if (row + 1 != frames)
          throw std::logic_error("gaitscope: the walk has fewer frames than expectedFrameCount");
        break;
      }
      if (--untilPoll == 0) {
        untilPoll = solver::kCancelPollFrames;
        if (interrupt.poll())
          throw solver::WalkCancelled();
      }
    }
  });
  return block;
}

/// The det J field of the export (detj_field.vti) at the given θ and ζ values (degrees):
/// (detJ, abs_sin_zeta, singular) as (len(zeta), len(theta)) arrays, from core's describeLeg
/// for the model's legs and singular threshold.
py::tuple detJField(const ConfigInput& input, const std::vector<double>& thetaDeg,
                    const std::vector<double>& zetaDeg) {
  const solver::GaitModel model = modelOf(input);
  const solver::LegGeometry leg{model.upperLeg(), model.lowerLeg()};
  const auto rows = static_cast<py::ssize_t>(zetaDeg.size());
  const auto cols = static_cast<py::ssize_t>(thetaDeg.size());
  py::array_t<double> detJ({rows, cols}), absSin({rows, cols});
  py::array_t<std::int32_t> singular({rows, cols});
  double* d = detJ.mutable_data();
  double* a = absSin.mutable_data();
  std::int32_t* s = singular.mutable_data();
  for (const double zeta : zetaDeg) {
    for (const double theta : thetaDeg) {
      const solver::LegAngles angles{theta / kDegreesPerRadian, zeta / kDegreesPerRadian};
      const solver::LegFrame readout = solver::describeLeg(leg, angles, model.singularThreshold());
      *d++ = readout.detJ;
      *a++ = readout.absSinKnee;
      *s++ = readout.singular ? 1 : 0;
    }
  }
  return py::make_tuple(detJ, absSin, singular);
}

/// The normative data a check (or an atlas cell) scores against, as `gaitscope check` loads
/// it: required when a class or a GPS limit is asked for, otherwise used when it can be read.
std::optional<analysis::NormativeReference> referenceFor(const std::string& referenceClass,
                                                         bool gpsLimit, std::string* warning) {
  try {
    analysis::NormativeReference reference = io::loadDefaultNormativeReference();
    if (!referenceClass.empty() && !reference.find(referenceClass))
      throw ReferenceClassError(
          "reference '" + referenceClass + "': " +
          analysis::UnknownReferenceClassError(referenceClass, reference.classNames()).what());
    return reference;
  } catch (const analysis::NormativeDataError& e) {
    if (!referenceClass.empty() || gpsLimit)
      throw;
    if (warning)
      *warning = std::string("realism not reported: cannot read the normative data: ") + e.what();
    return std::nullopt;
  }
}

/// check --json's text, and a warning ("" if none).
py::tuple checkJson(const ConfigInput& input, const std::string& referenceClass,
                    std::optional<double> maxGpsDeg) {
  const solver::GaitModel model = modelOf(input);
  std::string warning;
  const auto reference = referenceFor(referenceClass, maxGpsDeg.has_value(), &warning);
  Interrupt interrupt;
  analysis::CheckOptions options;
  options.reference = reference ? &*reference : nullptr;
  options.referenceClass = referenceClass;
  options.maxGpsDeg = maxGpsDeg;
  options.cancelled = interrupt.hook();
  const analysis::CheckResult result =
      interrupt.run([&] { return analysis::checkWalk(model, options); });
  return py::make_tuple(io::checkJson(model, result).dump(2), warning);
}

/// The walk's cycle-normalised θ and ζ per side with the reference class's mean and SD (the
/// normative chart's curves), 0…100 % of the cycle: a dict of numpy arrays and numbers.
py::dict normalisedCycle(const ConfigInput& input, const std::string& referenceClass) {
  const solver::GaitModel model = modelOf(input);
  const auto reference = referenceFor(referenceClass, true, nullptr);
  Interrupt interrupt;
  analysis::CheckOptions options;
  options.reference = &*reference;
  options.referenceClass = referenceClass;
  options.cancelled = interrupt.hook();
  const analysis::CheckResult result =
      interrupt.run([&] { return analysis::checkWalk(model, options); });
  const analysis::RealismReport& realism = *result.realism;
  const analysis::NormalisedCycle& cycle = realism.cycle;
  const auto array = [](const auto& curve) {
    return py::array_t<double>(static_cast<py::ssize_t>(curve.size()), curve.data());
  };
  py::dict out;
  std::vector<double> percent(cycle.thighDeg[0].size());
  for (std::size_t i = 0; i < percent.size(); ++i)
    percent[i] = 100.0 * static_cast<double>(i) / static_cast<double>(percent.size() - 1);
  out["cycle_percent"] = array(percent);
  out["thigh_r_deg"] = array(cycle.thighDeg[0]);
  out["thigh_l_deg"] = array(cycle.thighDeg[1]);
  out["knee_r_deg"] = array(cycle.kneeDeg[0]);
  out["knee_l_deg"] = array(cycle.kneeDeg[1]);
  out["reference_thigh_mean_deg"] = array(cycle.referenceThighMeanDeg);
  out["reference_thigh_sd_deg"] = array(cycle.referenceThighSdDeg);
  out["reference_knee_mean_deg"] = array(cycle.referenceKneeMeanDeg);
  out["reference_knee_sd_deg"] = array(cycle.referenceKneeSdDeg);
  out["reference_class"] = realism.referenceClass;
  out["foot_off_r_percent"] = realism.footOffPercent(solver::Side::Right);
  out["foot_off_l_percent"] = realism.footOffPercent(solver::Side::Left);
  out["reference_foot_off_percent"] = realism.referenceFootOffPercent;
  out["gps_sagittal_deg"] = realism.scores.gpsDeg;
  return out;
}

/// A private, empty folder for an atlas's records, removed with everything in it when the
/// call ends (returned, failed or interrupted): the Python atlas leaves no files behind.
class RecordFolder {
public:
  RecordFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "gaitscope-atlas-XXXXXX");
    if (!mkdtemp(pattern.data()))
      throw sweep::AtlasWriteError("cannot create a temporary folder for the atlas's records (" +
                                   pattern + "): " + std::strerror(errno));
    path_ = pattern;
  }
  ~RecordFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  RecordFolder(const RecordFolder&) = delete;
  RecordFolder& operator=(const RecordFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
};

/// An atlas: (column names, swept values (cells × axes), values (cells × value columns),
/// problem keys, problems, threads used, warning). The cells are computed as `gaitscope
/// atlas` computes them (sweep::computeAtlasCells: oneTBB threads, chunks in record files,
/// here a temporary folder), then read back in cell order, atlas.csv's row order.
py::tuple atlas(const ConfigInput& input, const std::vector<std::string>& sweeps, int threads,
                const std::string& referenceClass, std::optional<double> maxGpsDeg) {
  std::vector<sweep::SweepAxis> axes = sweep::parseSweeps(sweeps);
  params::GaitParameters base = parametersOf(input);
  sweep::requireSweepsOfModel(base, axes);
  const sweep::AtlasGrid grid(std::move(base), std::move(axes));
  std::string warning;
  const auto reference = referenceFor(referenceClass, maxGpsDeg.has_value(), &warning);
  Interrupt interrupt;
  sweep::AtlasComputeOptions compute;
  compute.threads = threads;
  compute.check.reference = reference ? &*reference : nullptr;
  compute.check.referenceClass = referenceClass;
  compute.check.maxGpsDeg = maxGpsDeg;
  compute.check.cancelled = interrupt.hook();
  const auto cells = static_cast<py::ssize_t>(grid.cellCount());
  const std::size_t width = sweep::atlasValueColumns().size();
  std::vector<double> cellValues(static_cast<std::size_t>(cells) * width); // cell-major
  std::vector<sweep::AtlasCellText> texts(static_cast<std::size_t>(cells));
  const int threadsUsed = interrupt.run([&] {
    const RecordFolder folder;
    const sweep::AtlasComputeResult result =
        sweep::computeAtlasCells(grid, folder.path() / "cells", compute);
    sweep::AtlasCellReader reader(result.store);
    reader.rows(
        0, grid.cellCount(),
        [&](std::int64_t cell, std::span<const double> values, const sweep::AtlasCellText& text) {
          std::copy(values.begin(), values.end(),
                    cellValues.begin() +
                        static_cast<std::ptrdiff_t>(cell) * static_cast<std::ptrdiff_t>(width));
          texts[static_cast<std::size_t>(cell)] = text;
        });
    return result.threads;
  });
  const auto naxes = static_cast<py::ssize_t>(grid.axes().size());
  py::array_t<double> swept({cells, naxes});
  double* at = swept.mutable_data();
  for (std::int64_t cell = 0; cell < grid.cellCount(); ++cell) {
    const auto indices = grid.indicesOf(cell);
    for (std::size_t axis = 0; axis < grid.axes().size(); ++axis)
      *at++ = grid.value(axis, indices[axis]);
  }
  py::array_t<double> values({cells, static_cast<py::ssize_t>(width)});
  std::copy(cellValues.begin(), cellValues.end(), values.mutable_data());
  py::list names, problemKeys, problems;
  for (const sweep::SweepAxis& axis : grid.axes())
    names.append(axis.key);
  for (const std::string& name : sweep::atlasValueColumnNames(grid))
    names.append(name);
  for (const sweep::AtlasCellText& text : texts) {
    problemKeys.append(text.problemKey);
    problems.append(text.problem);
  }
  return py::make_tuple(names, swept, values, problemKeys, problems, threadsUsed, warning);
}

/// fit: (the fitted configuration as JSON text, the report as JSON text).
py::tuple fitWalk(const ConfigInput& input, std::optional<std::string> keysText,
                  const std::string& referenceClass, int maxEvaluations) {
  // As `gaitscope fit`: the keys are checked before the configuration, then against its model.
  std::vector<fit::FitKey> keys;
  if (keysText)
    keys = fit::parseFitKeys(*keysText);
  const solver::GaitModel start = modelOf(input);
  if (!keysText)
    keys = fit::fitKeys(fit::defaultFitKeyPaths(start.parameters().model));
  fit::requireKeysOfModel(keys, start.parameters().model);
  const auto reference = referenceFor(referenceClass, true, nullptr);
  Interrupt interrupt;
  fit::FitSettings settings;
  settings.referenceClass = referenceClass;
  settings.maxEvaluations = maxEvaluations;
  settings.cancelled = interrupt.hook();
  const fit::FitResult result =
      interrupt.run([&] { return fit::fitWalk(start.parameters(), keys, *reference, settings); });
  nlohmann::ordered_json report;
  nlohmann::ordered_json before, after;
  for (const fit::FitKey& key : keys) {
    before[std::string(key.key.path())] = key.get(result.start);
    after[std::string(key.key.path())] = key.get(result.best);
  }
  report["keys"] = nlohmann::ordered_json::array();
  for (const fit::FitKey& key : keys)
    report["keys"].push_back(std::string(key.key.path()));
  report["before"] = before;
  report["after"] = after;
  const auto realism = [](const analysis::RealismReport& r) {
    nlohmann::ordered_json out;
    out["reference_class"] = r.referenceClass;
    for (const analysis::RealismScalar& scalar : analysis::realismScalars()) {
      const double value = scalar.value(r);
      out[std::string(scalar.key)] =
          std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
    }
    return out;
  };
  report["realism_before"] = realism(result.before.realism);
  report["realism_after"] = realism(result.after.realism);
  report["evaluations"] = result.evaluations;
  report["rejected"] = result.rejected;
  report["algorithm"] = result.algorithm;
  report["stages"] = nlohmann::ordered_json::array();
  for (const fit::FitStage& stage : result.stages)
    report["stages"].push_back(
        {{"reference_class", stage.referenceClass},
         {"within_speed_band", stage.withinSpeedBand},
         {"evaluations", stage.evaluations},
         {"runs", stage.runs},
         {"best_gps_deg", std::isfinite(stage.bestGpsDeg) ? nlohmann::ordered_json(stage.bestGpsDeg)
                                                          : nlohmann::ordered_json(nullptr)},
         {"stop_reason", stage.stopReason}});
  report["wall_seconds"] = result.wallSeconds;
  return py::make_tuple(io::configurationJson(result.best).dump(2), report.dump());
}

/// For bench/python_bench.py: seconds per frame of the library's own simulateWalk(model) (all
/// frames into a std::vector), the C++ baseline a frame delivered into numpy is compared with.
double timeSimulateWalk(const ConfigInput& input, int repeats) {
  const solver::GaitModel model = modelOf(input);
  py::gil_scoped_release release;
  std::size_t frames = 0;
  const auto began = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r)
    frames += solver::simulateWalk(model).size();
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - began;
  return seconds.count() / static_cast<double>(frames);
}

} // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "gaitscope's C++ core (private: use the gaitscope package)";
  registerErrors(m);
  py::class_<ConfigInput>(m, "ConfigInput", py::module_local())
      .def(py::init(&configInput), py::arg("path"), py::arg("text"), py::arg("text_name"),
           py::arg("sets"));
  m.def("version", [] { return std::string(params::kVersion); });
  m.def("keys_json", [] { return io::keysJson().dump(); });
  m.def("frame_columns", &frameColumnList, py::arg("extra") = false);
  m.def("simulate", &simulate, py::arg("config"), py::arg("extra") = false);
  m.def("detj_field", &detJField, py::arg("config"), py::arg("theta_deg"), py::arg("zeta_deg"));
  m.def("check_json", &checkJson, py::arg("config"), py::arg("reference"), py::arg("max_gps_deg"));
  m.def("time_simulate_walk", &timeSimulateWalk, py::arg("config"), py::arg("repeats"));
  m.def("normalised_cycle", &normalisedCycle, py::arg("config"), py::arg("reference"));
  m.def("atlas", &atlas, py::arg("config"), py::arg("sweeps"), py::arg("threads"),
        py::arg("reference"), py::arg("max_gps_deg"));
  m.def("fit", &fitWalk, py::arg("config"), py::arg("keys"), py::arg("reference"),
        py::arg("max_evaluations"));
}
