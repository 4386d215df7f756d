// `gaitscope fit [CONFIG] [--set key=value]... --out FITTED.json [--keys K1,K2,...]
// [--reference CLASS] [--max-evaluations N]`: searches the keys for the walk closest to the
// normative data (lowest sagittal GPS) that still passes check, writes it as a complete
// configuration and prints what changed. Every flag is checked before the search runs.
// FITTED.json follows the output rules (README, "Output conventions"); `--out -` (or
// /dev/stdout) writes the configuration to standard output, and the table then goes to
// standard error so that standard output carries the configuration alone.
#include <unistd.h>

#include <climits>
#include <cmath>
#include <cstdio>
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

std::string format(const char* pattern, double value) {
  if (std::isnan(value))
    return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

void printRow(std::ostream& out, const std::string& label, const std::string& before,
              const std::string& after) {
  char line[200];
  std::snprintf(line, sizeof line, "  %-46s %14s %14s", label.c_str(), before.c_str(),
                after.c_str());
  out << line << "\n";
}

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

void printReport(std::ostream& out, const FitResult& fit, const std::vector<FitKey>& keys,
                 const std::string& referenceName, const std::string& written) {
  const RealismReport& before = fit.before.realism;
  const RealismReport& after = fit.after.realism;
  out << "gaitscope fit: sagittal GPS over " << keys.size() << " keys, "
      << (referenceName.empty() ? "reference class chosen by each walk's speed"
                                : "reference class \"" + referenceName + "\"")
      << ", " << fit.algorithm << "\n\n";
  printRow(out, "", "before", "after");
  for (const FitKey& key : keys) {
    const std::string label = key.path + (key.unit.empty() ? "" : " (" + key.unit + ")");
    printRow(out, label, format("%.6g", key.get(fit.start)), format("%.6g", key.get(fit.best)));
  }
  printRow(out, "reference_class", before.referenceClass, after.referenceClass);
  for (const RealismScalar& scalar : realismScalars())
    printRow(out, std::string(scalar.key), format("%.4g", scalar.value(before)),
             format("%.4g", scalar.value(after)));

  out << "\nSearch: " << fit.evaluations << " walks evaluated (" << fit.rejected
      << " rejected: infeasible or failing check) in " << format("%.2f", fit.wallSeconds) << " s, "
      << fit.stages.size() << (fit.stages.size() == 1 ? " stage" : " stages")
      << (fit.stages.size() == 1 ? ", from the start:\n" : ", each from the start:\n");
  for (const FitStage& stage : fit.stages) {
    out << "  against \"" << stage.referenceClass << "\""
        << (stage.withinSpeedBand ? " (within its speed band)" : "") << ": " << stage.evaluations
        << " walks in " << stage.runs << (stage.runs == 1 ? " run" : " runs") << ", best GPS "
        << (std::isnan(stage.bestGpsDeg) ? std::string("none (never reached the band)")
                                         : format("%.3f", stage.bestGpsDeg) + " deg")
        << "; stopped: " << stage.stopReason << "\n";
  }
  const double gain = 100.0 * (1.0 - after.scores.gpsDeg / before.scores.gpsDeg);
  out << "Sagittal GPS " << format("%.3f", before.scores.gpsDeg) << " -> "
      << format("%.3f", after.scores.gpsDeg) << " deg (" << format("%.1f", gain)
      << " % lower, against \"" << after.referenceClass << "\"); the fitted walk passes check.\n";
  std::cerr << "gaitscope: wrote " << written << "\n";
}

void runFit(const FitOptions& options) {
  const FitOutput output = checkOutput(options.out);
  const int maxEvaluations = parseMaxEvaluations(options.maxEvaluations);
  std::vector<FitKey> keys;
  try {
    keys = options.keys ? parseFitKeys(*options.keys) : fitKeys(defaultFitKeyPaths());
  } catch (const UsageError& e) {
    throw FlagError(e.what());
  }
  const GaitModel start = loadModel(options.config);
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
  printReport(output.standardOutput ? std::cerr : std::cout, fit, keys, options.reference,
              output.name == "-" ? std::string("the fitted configuration to standard output")
                                 : output.name);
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
                   "Comma-separated real-valued keys to search (default: " +
                       joined(defaultFitKeyPaths(), ", ") + ")")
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
