// `gaitscope export [CONFIG] [--set key=value]... --out DIR [--force] [--ascii] [--quiet]`:
// a folder for ParaView and analysis tools (docs/export.md). The work is done by
// gaitscope::views::exportWalk; this file maps its errors to exit codes, draws the
// progress bar and turns Ctrl-C into a clean abort (the temporary folder is removed).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "gaitscope/walk.h"
#include "gaitscope_export/export.h"

namespace gaitscope::app {
namespace {

struct ExportCommandOptions {
  ConfigOptions config;
  std::string out;
  bool force = false;
  bool ascii = false;
  bool quiet = false;
};

volatile std::sig_atomic_t interruptSignal = 0;
extern "C" void onInterrupt(int signal) {
  interruptSignal = signal;
}

/// Installs SIGINT/SIGTERM handlers for the export's lifetime and restores the old ones.
class InterruptGuard {
public:
  InterruptGuard() {
    interruptSignal = 0;
    oldInt_ = catchUnlessIgnored(SIGINT);
    oldTerm_ = catchUnlessIgnored(SIGTERM);
  }
  ~InterruptGuard() {
    std::signal(SIGINT, oldInt_);
    std::signal(SIGTERM, oldTerm_);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

private:
  // A signal the parent ignores (nohup, background jobs of a script) stays ignored.
  static void (*catchUnlessIgnored(int signal))(int) {
    void (*old)(int) = std::signal(signal, onInterrupt);
    if (old == SIG_IGN) {
      std::signal(signal, SIG_IGN);
    }
    return old;
  }
  void (*oldInt_)(int) = SIG_DFL;
  void (*oldTerm_)(int) = SIG_DFL;
};

/// "export [##########..........]  50%  540/1081 frames" on one stderr line, at most every
/// 100 ms; nothing at all when stderr is not a terminal.
class ProgressBar {
public:
  explicit ProgressBar(bool enabled) : enabled_(enabled) {}
  ~ProgressBar() {
    if (drawn_) {
      std::fputc('\n', stderr);
    }
  }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(int done, int total) {
    if (!enabled_) {
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (drawn_ && done < total && now - lastDraw_ < std::chrono::milliseconds(100)) {
      return;
    }
    lastDraw_ = now;
    drawn_ = true;
    constexpr int kWidth = 30;
    const double fraction = total > 0 ? std::clamp(double(done) / total, 0.0, 1.0) : 1.0;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(kWidth - filled), '.');
    std::fprintf(stderr, "\rexport [%s] %3d%%  %d/%d frames", bar.c_str(),
                 static_cast<int>(fraction * 100.0), done, total);
    std::fflush(stderr);
  }

private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point lastDraw_{};
};

void runExport(const ExportCommandOptions& options) {
  if (options.out.empty()) {
    throw UsageError("--out: the folder name is empty; use --out DIR");
  }
  const GaitModel model = loadModel(options.config); // UsageError before anything is created

  InterruptGuard interrupts;
  views::ExportOptions exportOptions;
  exportOptions.ascii = options.ascii;
  exportOptions.force = options.force;
  views::ExportSummary summary;
  {
    ProgressBar progress(!options.quiet && ::isatty(STDERR_FILENO) == 1);
    exportOptions.progress = [&progress](int done, int total) {
      if (interruptSignal != 0) {
        throw RuntimeFailure("export interrupted by signal " + std::to_string(interruptSignal) +
                             "; nothing was written");
      }
      progress.update(done, total);
    };
    try {
      summary = views::exportWalk(model, options.out, exportOptions);
    } catch (const views::ExportTargetError& error) {
      throw UsageError(error.what());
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
              << (summary.frames == 1 ? " frame" : " frames") << " to " << folder << "/\n"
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
  command->callback([options] { runExport(*options); });
}

} // namespace gaitscope::app
