// `gaitscope check [CONFIG] [--set key=value]... [--json] [--reference CLASS] [--max-gps DEG]`:
// validates, runs the walk and prints its metrics against the limits and its realism against
// normative data. Exit 0 when the limits are met, 1 when not.
// The walk streams through the metrics (constant memory for any number of cycles); the
// table and the JSON are io's (gaitscope/io/check_report.h), read from the metric table.
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "gaitscope/analysis/check.h"
#include "gaitscope/io/check_report.h"
#include "realism_options.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

namespace gaitscope::app {

void registerCheckCommand(CLI::App& app) {
  struct Options {
    ConfigOptions config;
    bool json = false;
    std::string reference;
    std::optional<std::string> maxGps; ///< --max-gps DEG as given (parseMaxGps)
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "check", "Validate the configuration, run the walk and print its metrics against the "
               "limits (exit 0 when met, 1 when not)");
  addConfigOptions(*command, options->config);
  command->add_flag("--json", options->json, "Print the metrics as one JSON object");
  addReferenceOption(*command, options->reference);
  addMaxGpsOption(*command, options->maxGps,
                  "Make the sagittal GPS part of the verdict: fail above DEG degrees "
                  "(otherwise realism is reported, not judged)");
  command->callback([options] {
    const std::optional<double> maxGps = parseMaxGps(options->maxGps);
    const GaitModel model = loadModel(options->config);
    // Realism needs the shipped normative data; without it check still judges the limits,
    // unless realism was asked for by name.
    const std::optional<NormativeReference> reference =
        referenceForCheck(options->reference, maxGps.has_value());
    CheckOptions checkOptions;
    checkOptions.reference = reference ? &*reference : nullptr;
    checkOptions.referenceClass = options->reference;
    checkOptions.maxGpsDeg = maxGps;
    const CheckResult result = checkWalk(model, checkOptions);
    if (options->json)
      std::cout << checkJson(model, result).dump(2) << "\n";
    else
      writeCheckTable(std::cout, model, result, {.classNamedBy = "named by --reference"});
    std::cout.flush();
    if (!result.passed())
      throw CheckFailed{};
  });
}

} // namespace gaitscope::app
