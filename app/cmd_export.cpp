// `gaitscope export [CONFIG] [--set key=value]... --out DIR [--force] [--ascii] [--quiet]
// [--every N] [--reference CLASS]`:
// a folder for ParaView and analysis tools (docs/export.md). The work is done by
// gaitscope::views::exportWalk; this file maps its errors to exit codes and draws the
// progress bar. An interrupt removes the temporary folder (gaitscope_views/signal_cleanup.h).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "flag_values.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope_export/export.h"
#include "progress_bar.h"
#include "realism_options.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

namespace gaitscope::app {
namespace {

struct ExportCommandOptions {
  ConfigOptions config;
  std::string out;
  bool force = false;
  bool ascii = false;
  bool quiet = false;
  std::string every = "1";
  std::string reference; ///< normalised_cycle.csv's class (empty: by speed)
};

/// --every N: a whole number of frames, at least 1.
int parseEvery(const std::string& text) {
  const auto every = parseNumber<int>(text);
  if (!every || *every < 1)
    throw FlagError("--every '" + text +
                    "': expected a whole number of frames >= 1 (1 writes every frame)");
  return *every;
}

void runExport(const ExportCommandOptions& options) {
  if (options.out.empty()) {
    throw FlagError("--out: the folder name is empty; use --out DIR");
  }
  const int every = parseEvery(options.every);
  const GaitModel model = loadModel(options.config); // UsageError before anything is created
  // A named class is checked here, listing the classes (exit 2); by speed, exportWalk reads
  // the shipped data itself.
  std::optional<NormativeReference> reference;
  if (!options.reference.empty())
    reference = loadReference(options.reference);

  views::ExportOptions exportOptions;
  if (reference) {
    exportOptions.reference = &*reference;
    exportOptions.referenceClass = options.reference;
  }
  exportOptions.ascii = options.ascii;
  exportOptions.force = options.force;
  exportOptions.every = every;
  views::ExportSummary summary;
  {
    ProgressBar progress("export", "frames", !options.quiet && ::isatty(STDERR_FILENO) == 1);
    exportOptions.progress = [&progress](int done, int total) { progress.update(done, total); };
    try {
      summary = views::exportWalk(model, options.out, exportOptions);
    } catch (const views::ExportTargetError& error) {
      throw UsageError("--out " + outputTargetMessage(error));
    } catch (const views::ExportWriteError& error) {
      throw RuntimeFailure(std::string("export failed: ") + error.what() + "; nothing was written");
    } catch (const ReachLostError& error) {
      throw RuntimeFailure("export failed at frame " + std::to_string(error.frame()) + ": " +
                           error.what() + "; nothing was written");
    }
  }
  if (!summary.warning.empty()) {
    std::cerr << "gaitscope: warning: " << summary.warning << "\n";
  }
  if (!options.quiet) {
    const std::string folder = summary.folder.string();
    std::cerr << "gaitscope: wrote " << summary.frames
              << (summary.frames == 1 ? " frame" : " frames") << " to " << folder << "/";
    if (every > 1)
      std::cerr << " (" << summary.timeSteps << " time steps in gait.pvd: frames 0, " << every
                << ", " << 2 * every << ", ...)";
    std::cerr << "\n"
              << "Open it with:  paraview --script=" << folder << "/open_in_paraview.py\n"
              << "(or open " << folder << "/gait.pvd in ParaView and press Play)\n";
  }
}

} // namespace

void registerExportCommand(CLI::App& app) {
  auto options = std::make_shared<ExportCommandOptions>();
  auto* command = app.add_subcommand(
      "export", "Write the walk as a folder for ParaView (gait.pvd, frames, det J field,\n"
                "trajectory), angles.csv and an OpenSim gait.mot; see docs/export.md.");
  addConfigOptions(*command, options->config);
  command->add_option("--out", options->out, "Folder to create (must not exist, see --force)")
      ->required()
      ->type_name("DIR");
  command->add_flag("--force", options->force, "Replace DIR if it already exists");
  command->add_flag("--ascii", options->ascii,
                    "ASCII VTK XML instead of zlib-compressed binary (larger, readable)");
  command->add_flag("--quiet,-q", options->quiet, "No progress bar and no summary");
  command
      ->add_option("--every", options->every,
                   "Write every N-th frame to the gait.pvd time series (frames/, body/); "
                   "angles.csv and gait.mot keep every frame (default 1)")
      ->type_name("N");
  addReferenceOption(*command, options->reference);
  command->callback([options] { runExport(*options); });
}

} // namespace gaitscope::app
