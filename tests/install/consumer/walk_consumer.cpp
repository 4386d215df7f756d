// Walks with the installed gaitscope libraries: the default configuration of the installed
// data, every frame streamed and counted, then what `gaitscope check --reference free`
// measures, against the normative data of the installed data folder. Prints JSON on
// stdout (install_test.cmake compares it with the installed executable's); exit 1 when a
// fact does not hold.
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "gaitscope/analysis/check.h"
#include "gaitscope/io/config.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/solver/walk.h"

namespace gs = gaitscope;

int main() {
  const std::filesystem::path data = GAITSCOPE_PACKAGE_DATA_DIR;
  gs::io::setInstalledDataDirectory(data);

  gs::io::ConfigOptions config;
  config.configPath = (data / "default.json").string();
  const gs::solver::GaitModel model = gs::io::loadModel(config);

  long frames = 0;
  double lastTime = -1.0;
  bool timeIncreases = true;
  gs::solver::simulateWalk(model, [&](const gs::solver::FrameData& frame) {
    ++frames;
    timeIncreases = timeIncreases && frame.time > lastTime;
    lastTime = frame.time;
  });

  const auto normative = gs::io::findNormativeDataDirectory();
  const gs::analysis::NormativeReference reference = gs::io::loadDefaultNormativeReference();
  gs::analysis::CheckOptions options;
  options.reference = &reference;
  options.referenceClass = "free";
  const gs::analysis::CheckResult result = gs::analysis::checkWalk(model, options);

  nlohmann::ordered_json out;
  out["frames"] = frames;
  out["expected_frames"] = gs::solver::expectedFrameCount(model);
  out["check_frames"] = result.metrics.frames;
  out["passed"] = result.passed();
  out["gps_sagittal_deg"] = result.realism ? result.realism->scores.gpsDeg : -1.0;
  out["normative_folder"] = normative ? normative->string() : "";
  std::cout << out.dump(2) << "\n";

  bool ok = true;
  const auto fail = [&ok](const char* what) {
    std::cerr << "walk_consumer: " << what << "\n";
    ok = false;
  };
  if (frames != gs::solver::expectedFrameCount(model) || frames != result.metrics.frames)
    fail("the walk has not the model's number of frames");
  if (!timeIncreases)
    fail("time does not increase from frame to frame");
  if (!result.passed())
    fail("the default walk does not pass check");
  if (!normative || *normative != data / "normative")
    fail("the normative data was not read from the package's data folder");
  if (!result.realism || result.realism->referenceClass != "free" || !result.realism->complete())
    fail("no realism against the 'free' class");
  return ok ? 0 : 1;
}
