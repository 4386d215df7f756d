// `gaitscope fit [CONFIG] [--set key=value]... --out FITTED.json [--keys K1,K2,...]
// [--reference CLASS] [--max-evaluations N]`: searches the keys for the walk closest to the
// normative data (lowest sagittal GPS) that still passes check, writes it as a complete
// configuration and prints what changed. Every flag is checked before the search runs.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "flag_text.h"
#include "gaitscope/analysis/normative.h"
#include "gaitscope/analysis/realism.h"
#include "gaitscope/fit/fit_error.h"
#include "gaitscope/fit/fit_keys.h"
#include "gaitscope/fit/fit_report.h"
#include "gaitscope/fit/fit_search.h"
#include "gaitscope/io/config_output.h"
#include "gaitscope/io/output_target.h"
#include "realism_options.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::fit;
using namespace gaitscope::io;

namespace gaitscope::app {
namespace {

namespace fs = std::filesystem;

struct FitOptions {
  ConfigOptions config;
  std::string out;
  std::optional<std::string> keys;
  std::string reference;
  int maxEvaluations = FitSettings{}.maxEvaluations;
};

/// The output: a FILE.json that the output rules accept (README, "Output conventions"),
/// checked before the search.
void checkOutput(const std::string& text) {
  if (text.empty())
    throw UsageError("--out FITTED.json is required (where the fitted configuration goes)");
  if (fs::path(text).extension() != ".json" && text.back() != '/')
    throw UsageError("--out " + quoted(text) + ": expected a file name ending in .json");
  try {
    io::resolveOutput(text);
  } catch (...) {
    rethrowOutputError("--out");
  }
}

void runFit(const FitOptions& options) {
  checkOutput(options.out);
  if (options.maxEvaluations < 1)
    throw UsageError("--max-evaluations " + std::to_string(options.maxEvaluations) +
                     ": allowed: an integer ≥ 1 (walks run by the search)");
  const std::vector<FitKey> keys =
      options.keys ? parseFitKeys(*options.keys) : fitKeys(defaultFitKeyPaths());
  const GaitModel start = loadModel(options.config);
  const NormativeReference reference = loadReference(options.reference);

  FitSettings settings;
  settings.referenceClass = options.reference;
  settings.maxEvaluations = options.maxEvaluations;
  const FitResult fit = fitWalk(start.parameters(), keys, reference, settings);
  try {
    writeConfiguration(options.out, fit.best);
  } catch (...) {
    rethrowOutputError("--out");
  }
  writeFitReport(std::cout, fit, keys, options.reference);
  std::cerr << "gaitscope: wrote " << options.out << "\n";
}

} // namespace

void registerFitCommand(CLI::App& app) {
  auto options = std::make_shared<FitOptions>();
  auto* command = app.add_subcommand(
      "fit", "Search configuration keys for the most human-looking walk (lowest sagittal Gait "
             "Profile Score against normative data) that still passes check");
  addConfigOptions(*command, options->config);
  command->add_option("--out", options->out, "Where the fitted configuration goes (FILE.json)")
      ->type_name("FITTED.json");
  command
      ->add_option("--keys", options->keys,
                   "Comma-separated real-valued keys to search (default: theta_max_deg, "
                   "step_length, lean.c1, lean.c2, swing_dtheta_deg, swing_dzeta_deg)")
      ->type_name("K1,K2,...");
  addReferenceOption(*command, options->reference);
  command
      ->add_option("--max-evaluations", options->maxEvaluations,
                   "Walks the search may run (default " + std::to_string(options->maxEvaluations) +
                       ")")
      ->type_name("N");
  command->callback([options] {
    try {
      runFit(*options);
    } catch (const fit::FitError& error) {
      // The library names its inputs; the command line names them by their flags.
      switch (error.input()) {
      case fit::FitError::Input::Keys:
        throw UsageError("--keys" + error.detail());
      case fit::FitError::Input::MaxEvaluations:
        throw UsageError("--max-evaluations" + error.detail());
      default:
        throw UsageError(error.detail());
      }
    }
  });
}

} // namespace gaitscope::app
