// `gaitscope fit [CONFIG] [--set key=value]... --out FITTED.json [--keys K1,K2,...]
// [--reference CLASS] [--max-evaluations N]`: searches the keys for the walk closest to the
// normative data (lowest sagittal GPS) that still passes check, writes it as a complete
// configuration and prints what changed. Every flag is checked before the search runs.
// FITTED.json follows the output rules (README, "Output conventions"); `--out -` (or
// /dev/stdout) writes the configuration to standard output, and the table then goes to
// standard error so that standard output carries the configuration alone.
#include <unistd.h>

#include <climits>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "flag_text.h"
#include "flag_values.h"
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
  std::optional<std::string> maxEvaluations; ///< as given (parseMaxEvaluations)
};

/// Where the fitted configuration goes, checked before the search.
struct FitOutput {
  std::string name;
  bool standardOutput = false; ///< `-`, /dev/stdout or /dev/fd/1
};

/// --out by the output rules (README, "Output conventions"): `-` is standard output; a
/// device, FIFO or open descriptor is written as it is; a regular file or a new name must
/// end in .json (a name without it is a forgotten part of the name, as render's .png).
FitOutput checkOutput(const std::string& text) {
  if (text.empty())
    throw FlagError("--out FITTED.json is required (where the fitted configuration goes; "
                    "- for standard output)");
  if (text == "-")
    return {text, true};
  io::ResolvedOutput resolved;
  try {
    resolved = io::resolveOutput(text);
  } catch (...) {
    rethrowOutputError("--out");
  }
  if (resolved.kind == io::ResolvedOutput::Kind::Replace && fs::path(text).extension() != ".json")
    throw FlagError("--out " + quoted(text) +
                    ": expected a file name ending in .json (or - for standard output)");
  return {text, resolved.descriptor == STDOUT_FILENO};
}

/// --max-evaluations N: a whole number from 1 to INT_MAX, one message for every bad value.
int parseMaxEvaluations(const std::optional<std::string>& text) {
  if (!text)
    return FitSettings{}.maxEvaluations;
  const std::optional<int> value = parseNumber<int>(*text);
  if (!value || *value < 1)
    throw FlagError("--max-evaluations " + quoted(*text) + ": allowed: an integer from 1 to " +
                    std::to_string(INT_MAX) + " (walks run by the search)");
  return *value;
}

void runFit(const FitOptions& options) {
  const FitOutput output = checkOutput(options.out);
  const int maxEvaluations = parseMaxEvaluations(options.maxEvaluations);
  std::vector<FitKey> keys;
  if (options.keys)
    keys = parseFitKeys(*options.keys);
  const GaitModel start = loadModel(options.config);
  if (!options.keys)
    keys = fitKeys(defaultFitKeyPaths(start.parameters().model));
  requireKeysOfModel(keys, start.parameters().model);
  const NormativeReference reference = loadReference(options.reference);

  FitSettings settings;
  settings.referenceClass = options.reference;
  settings.maxEvaluations = maxEvaluations;
  const FitResult fit = fitWalk(start.parameters(), keys, reference, settings);
  try {
    if (output.name == "-") {
      io::OutputFile out = io::OutputFile::standardOutput();
      out.write(configurationJson(fit.best).dump(2) + "\n");
      out.commit();
    } else {
      writeConfiguration(output.name, fit.best);
    }
  } catch (...) {
    rethrowOutputError("--out");
  }
  // Standard output carries one result: the configuration when it went there.
  writeFitReport(output.standardOutput ? std::cerr : std::cout, fit, keys, options.reference);
  std::cerr << "gaitscope: wrote "
            << (output.name == "-" ? std::string("the fitted configuration to standard output")
                                   : output.name)
            << "\n";
}

} // namespace

void registerFitCommand(CLI::App& app) {
  auto options = std::make_shared<FitOptions>();
  auto* command = app.add_subcommand(
      "fit", "Search configuration keys for the most human-looking walk (lowest sagittal Gait "
             "Profile Score against normative data) that still passes check");
  addConfigOptions(*command, options->config);
  command
      ->add_option("--out", options->out,
                   "Where the fitted configuration goes (FILE.json; - for standard output)")
      ->type_name("FITTED.json");
  command
      ->add_option("--keys", options->keys,
                   "Comma-separated real-valued keys to search (default for the seed: " +
                       joined(defaultFitKeyPaths(), ", ") + "; for the extended model: " +
                       joined(defaultFitKeyPaths("extended"), ", ") + ")")
      ->type_name("K1,K2,...");
  addReferenceOption(*command, options->reference);
  command
      ->add_option("--max-evaluations", options->maxEvaluations,
                   "Walks the search may run (default " +
                       std::to_string(FitSettings{}.maxEvaluations) + ")")
      ->type_name("N");
  command->callback([options] {
    try {
      runFit(*options);
    } catch (const fit::FitError& error) {
      // The library names its inputs; the command line names them by their flags.
      switch (error.input()) {
      case fit::FitError::Input::Keys:
        throw FlagError("--keys" + error.detail());
      case fit::FitError::Input::MaxEvaluations:
        throw FlagError("--max-evaluations" + error.detail());
      default:
        throw UsageError(error.detail());
      }
    }
  });
}

} // namespace gaitscope::app
