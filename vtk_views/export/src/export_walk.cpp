// gaitscope::views::exportWalk: streams a walk into an export folder (see export.h).
#include <malloc.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <system_error>

#include <vtkImageData.h>
#include <vtkPolyData.h>

#include "export_body.h"
#include "export_field.h"
#include "export_files.h"
#include "export_realism.h"
#include "export_skeleton.h"
#include "export_text.h"
#include "export_xml.h"
#include "gaitscope/io/csv.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope_export/export.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

namespace fs = std::filesystem;

namespace gaitscope::views {

namespace {

void makeFolder(const fs::path& path) {
  std::error_code error;
  if (!fs::create_directory(path, error) || error) {
    throw ExportWriteError("cannot create " + path.string() + ": " +
                           (error ? error.message() : std::string("already exists")));
  }
}

/// frame_000042.vtp; at least 6 digits, more when the run needs them, so names sort.
std::string frameFileName(int frame, int digits) {
  std::string number = std::to_string(frame);
  if (static_cast<int>(number.size()) < digits) {
    number.insert(0, static_cast<std::size_t>(digits) - number.size(), '0');
  }
  return "frame_" + number + ".vtp";
}

int digitsFor(int frames) {
  int digits = 1;
  for (int largest = std::max(frames - 1, 0); largest >= 10; largest /= 10) {
    ++digits;
  }
  return std::max(digits, 6);
}

} // namespace

ExportSummary exportWalk(const GaitModel& model, const fs::path& target,
                         const ExportOptions& options) {
  using namespace exporting;
  // VTK's zlib compressor runs deflateInit (≈300 kB, zeroed) for every array of every file;
  // with glibc's default 128 kB trim threshold each free returns the heap top to the kernel
  // and the next call faults it back in: that churn made exports ~10× slower (perf, see
  // docs/performance.md). Keeping the heap top is harmless for a process that exports.
  if (options.every < 1)
    throw std::invalid_argument("every must be at least 1 (got " + std::to_string(options.every) +
                                ")");
  ::mallopt(M_TRIM_THRESHOLD, 64 * 1024 * 1024);
  NormativeReference shipped;
  if (!options.reference) {
    try {
      shipped = loadDefaultNormativeReference();
    } catch (const NormativeDataError& e) {
      throw ExportWriteError(std::string("cannot read the normative data: ") + e.what());
    }
  }
  const NormativeReference& reference = options.reference ? *options.reference : shipped;
  if (!options.referenceClass.empty() && !reference.find(options.referenceClass)) {
    throw ExportTargetError(
        UnknownReferenceClassError(options.referenceClass, reference.classNames()).what());
  }
  OutputFolder staging(target, options.force ? ExistingFolder::Replace : ExistingFolder::Refuse);
  const fs::path& folder = staging.path();
  makeFolder(folder / "frames");
  makeFolder(folder / "body");

  const int expected = expectedFrameCount(model);
  const int digits = digitsFor(expected);
  XmlDatasetWriter xml(options.ascii);
  SkeletonDataset skeleton;
  BodySurfaces body(model.parameters().body);
  PvdWriter pvd(folder / "gait.pvd");
  MotWriter mot(folder / "gait.mot", expected);
  CheckedFile csv(folder / "angles.csv");
  csv.write(csvHeader() + "\n");
  TrajectoryRecorder trajectory(expected);
  RealismRecorder realism(model, reference, options.referenceClass);

  int written = 0;
  int timeSteps = 0;
  simulateWalk(model, [&](const FrameData& frame) {
    if (written % options.every == 0) { // file names carry the frame number
      const std::string name = frameFileName(written, digits);
      skeleton.update(frame);
      xml.write(skeleton.data(), folder / "frames" / name);
      body.update(frame);
      xml.write(body.data(), folder / "body" / name);
      pvd.addDataSet(frame.time, 0, "skeleton", "frames/" + name);
      pvd.addDataSet(frame.time, 1, "body", "body/" + name);
      ++timeSteps;
    }
    csv.write(csvRow(frame) + "\n");
    mot.addFrame(frame);
    trajectory.add(frame);
    realism.add(frame);
    ++written;
    if (options.progress) {
      options.progress(written, expected);
    }
  });

  pvd.finish();
  mot.finish(); // checks the row count against the header's nRows
  csv.close();
  xml.write(makeDetJField(model, trajectory.coveringRange()), folder / "detj_field.vti");
  xml.write(trajectory.build(), folder / "trajectory.vtp");
  writeParaViewScript(folder / "open_in_paraview.py");
  realism.writeCycle(folder / "normalised_cycle.csv");
  writeReadme(folder / "README.txt", model, written, options.every, options.ascii,
              realism.readmeSection());

  ExportSummary summary;
  summary.frames = written;
  summary.timeSteps = timeSteps;
  summary.warning = staging.commit();
  summary.folder = staging.target();
  return summary;
}

} // namespace gaitscope::views
