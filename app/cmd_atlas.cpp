// `gaitscope atlas [CONFIG] [--set key=value]... --sweep KEY=MIN:MAX:COUNT [--sweep ...]
// --out DIR [--force] [--resume] [--threads N] [--quiet] [--reference CLASS] [--max-gps DEG]`:
// the parameter atlas (docs/atlas.md). The work is done by gaitscope::views::writeAtlas; this
// file parses the flags, maps errors to exit codes and draws the progress bar; an interrupt
// leaves the partial folder for --resume. Like every command that writes files it reports on
// stderr. Under mpirun every rank runs this; only rank 0 prints (a rank's own failure is
// printed by that rank).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "atlas_input.h"
#include "commands.h"
#include "flag_text.h"
#include "flag_values.h"
#include "gaitscope/io/output_target.h"
#include "gaitscope/params/keys.h"
#include "gaitscope/params/suggestion.h"
#include "gaitscope/sweep/atlas.h"
#include "gaitscope/sweep/process_group.h"
#include "gaitscope_atlas/atlas.h"
#include "progress_bar.h"
#include "realism_options.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

namespace gaitscope::app {
namespace {

constexpr int kMaxThreads = 1024;
using Clock = std::chrono::steady_clock;

struct AtlasCommandOptions {
  ConfigOptions config;
  std::vector<std::string> sweeps;
  std::string out;
  bool force = false;
  bool resume = false;
  std::optional<std::string> threads;
  bool quiet = false;
  std::string reference;             ///< --reference CLASS, as for check
  std::optional<std::string> maxGps; ///< --max-gps DEG, as for check (parseMaxGps)
};

int parseThreads(const std::optional<std::string>& text) {
  if (!text)
    return 0;
  const auto value = parseNumber<int>(*text);
  if (!value || *value < 1 || *value > kMaxThreads)
    throw FlagError("--threads '" + *text + "': expected an integer from 1 to " +
                    std::to_string(kMaxThreads) + " (threads per process; default: every core)");
  return *value;
}

/// What a run-time failure leaves: the partial folder, which --resume continues.
constexpr const char* kResumeHint =
    "; what was computed is kept: run the same command with --resume to continue";

/// The swept axes; a mistyped key gets "did you mean", as in --set and fit --keys.
std::vector<SweepAxis> parseSweepFlags(const std::vector<std::string>& texts) {
  try {
    return parseSweeps(texts);
  } catch (const AtlasUsageError& e) {
    std::string message = atlasFlagMessage(e);
    for (const std::string& text : texts) {
      const std::string key = text.substr(0, text.find('='));
      if (findConfigKey(key) || message.find("'" + text + "'") == std::string::npos)
        continue;
      if (const std::string suggestion = closestConfigKey(key); !suggestion.empty())
        message += "; did you mean \"" + suggestion + "\"?";
      break;
    }
    throw FlagError(message);
  }
}

std::string shapeOf(const AtlasGrid& grid) {
  std::string shape;
  for (const SweepAxis& axis : grid.axes())
    shape += (shape.empty() ? "" : " x ") + std::to_string(axis.count) + " " + axis.key;
  return shape;
}

void runAtlas(const AtlasCommandOptions& options, const ProcessGroup& group) {
  // 1. Everything that needs no computation, identical on every rank.
  const int threads = parseThreads(options.threads);
  if (options.out.empty())
    throw FlagError("--out: the folder name is empty; use --out DIR");
  const std::optional<double> maxGps = parseMaxGps(options.maxGps);
  std::vector<SweepAxis> axes = parseSweepFlags(options.sweeps);
  std::optional<AtlasGrid> grid;
  try {
    GaitParameters base = loadParameters(options.config);
    requireSweepsOfModel(base, axes);
    grid.emplace(std::move(base), std::move(axes));
  } catch (const AtlasUsageError& e) {
    throw UsageError(atlasFlagMessage(e));
  }
  // Each cell is scored against the normative data as check scores its walk.
  const std::optional<NormativeReference> reference =
      referenceForCheck(options.reference, maxGps.has_value());

  // 2. The cells, then the files.
  const auto started = Clock::now();
  const bool root = group.rank() == 0;
  views::AtlasOptions atlasOptions;
  atlasOptions.threads = threads;
  atlasOptions.force = options.force;
  atlasOptions.resume = options.resume;
  atlasOptions.howToResume = "run the same command with --resume to continue";
  atlasOptions.group = &group;
  atlasOptions.check.reference = reference ? &*reference : nullptr;
  atlasOptions.check.referenceClass = options.reference;
  atlasOptions.check.maxGpsDeg = maxGps;
  views::AtlasSummary summary;
  {
    ProgressBar progress(group.size() > 1 ? "atlas (rank 0)" : "atlas", "cells",
                         root && !options.quiet && ::isatty(STDERR_FILENO) == 1);
    atlasOptions.progress = [&progress](std::int64_t done, std::int64_t total) {
      progress.update(done, total);
    };
    try {
      summary = views::writeAtlas(*grid, options.out, atlasOptions);
    } catch (const views::AtlasResumeMismatch& e) {
      throw UsageError("--out " + quoted(options.out) + ": --resume: " + e.what());
    } catch (const io::OutputTargetError&) {
      rethrowOutputError("--out");
    } catch (const io::OutputWriteError& e) {
      throw RuntimeFailure("--out " + std::string(e.what()) + kResumeHint);
    } catch (const views::AtlasPeerFailure& e) {
      // The failing rank said why; rank 0 says that the run stopped, the others nothing.
      const int code = e.targetUnusable() ? kExitUsage : kExitRuntime;
      if (!root)
        throw QuietExit{code};
      if (code == kExitUsage)
        throw UsageError(std::string("atlas failed: ") + e.what() + "; nothing was written");
      throw RuntimeFailure(std::string("atlas failed: ") + e.what() + kResumeHint);
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - started).count();
  if (!summary.warning.empty())
    std::cerr << "gaitscope: warning: " << summary.warning << "\n";
  if (!root)
    return;
  if (summary.alreadyFinished) {
    std::cerr << "gaitscope: " << options.out << " is already a finished atlas of this command ("
              << summary.cells << " cells); nothing to resume\n";
    return;
  }
  if (options.quiet)
    return;
  const std::string folder = summary.folder.string();
  // The threads that evaluated cells (rank 0's under MPI), and why fewer than asked.
  char timing[160];
  std::snprintf(
      timing, sizeof timing, " on %d thread%s%s", summary.threads, summary.threads == 1 ? "" : "s",
      group.size() > 1 ? (" x " + std::to_string(group.size()) + " processes").c_str() : "");
  std::string capped;
  if (threads > summary.threadsAllowed)
    capped = " (--threads " + std::to_string(threads) + ": this process may use " +
             std::to_string(summary.threadsAllowed) + " core" +
             (summary.threadsAllowed == 1 ? "" : "s") + ")";
  std::cerr << "gaitscope: wrote an atlas of " << summary.cells
            << (summary.cells == 1 ? " cell (" : " cells (") << shapeOf(*grid) << ") to " << folder
            << "/" << timing << capped;
  if (summary.resumed > 0)
    std::cerr << " (" << summary.resumed << " cells from the interrupted run, " << summary.computed
              << " now)";
  std::cerr << ": " << summary.feasible << " feasible, " << summary.completed << " completed, "
            << summary.passed << " passed\n"
            << "Open it with:  gaitscope view --atlas " << folder
            << "   or   paraview --script=" << folder << "/open_in_paraview.py\n";
  const auto percent = [&](std::int64_t part) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f %%",
                  summary.cells > 0 ? 100.0 * static_cast<double>(part) / summary.cells : 0.0);
    return std::string(text);
  };
  char rate[64];
  std::snprintf(rate, sizeof rate, "%.3g s wall, %.0f cells/s", wall,
                wall > 0 ? static_cast<double>(summary.computed) / wall : 0.0);
  std::cerr << "gaitscope: atlas done: " << summary.cells << " cells, " << percent(summary.feasible)
            << " feasible, " << percent(summary.passed) << " passed, " << rate << "\n";
}

} // namespace

void registerAtlasCommand(CLI::App& app) {
  auto options = std::make_shared<AtlasCommandOptions>();
  auto* command = app.add_subcommand(
      "atlas", "Sweep 1 to 6 numeric keys and run check on every cell, on every core (and\n"
               "every MPI rank under mpirun); writes atlas.csv, atlas.vti, atlas.pvti (4 to 6\n"
               "keys: atlas.pvd); --resume continues an interrupted run; see docs/atlas.md.");
  addConfigOptions(*command, options->config);
  command
      ->add_option("--sweep", options->sweeps,
                   "KEY=MIN:MAX:COUNT: COUNT evenly spaced values of a numeric key from MIN to "
                   "MAX inclusive (1 to 6 times; the first varies fastest)")
      ->type_name("KEY=MIN:MAX:COUNT")
      ->allow_extra_args(false);
  command->add_option("--out", options->out, "Folder to create (must not exist, see --force)")
      ->required()
      ->type_name("DIR");
  command->add_flag(
      "--force", options->force,
      "Replace DIR if it already exists (or the partial folder of an interrupted run)");
  command->add_flag("--resume", options->resume,
                    "Continue the interrupted run of this same command into DIR: compute only the "
                    "cells it had not written");
  command
      ->add_option("--threads", options->threads,
                   "Threads per process (default: every core, shared by the MPI ranks of "
                   "a machine)")
      ->type_name("N");
  command->add_flag("--quiet,-q", options->quiet, "No progress bar and no summary");
  addReferenceOption(*command, options->reference);
  addMaxGpsOption(*command, options->maxGps,
                  "As for check: a cell passes only with a sagittal GPS of at most DEG degrees");
  command->callback([options] {
    // MPI starts here and only here (and only under an MPI launcher); it ends when `group`
    // goes, also when an exception leaves.
    std::unique_ptr<ProcessGroup> group;
    try {
      group = ProcessGroup::start();
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
    const int rank = group->rank();
    try {
      runAtlas(*options, *group);
    } catch (const UsageError&) {
      if (rank != 0) // every rank has the same flags: rank 0 says it once
        throw QuietExit{kExitUsage};
      throw;
    } catch (const RuntimeFailure& e) {
      if (rank == 0)
        throw;
      throw RuntimeFailure("MPI process " + std::to_string(rank) + ": " + e.what());
    }
  });
}

} // namespace gaitscope::app
