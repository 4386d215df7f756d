// `gaitscope view [CONFIG] [--set key=value]... [--size WxH] [--cycles N]`: the interactive
// singularity inspector (docs/viewer.md). It walks on for ever unless `--cycles N` or an
// explicit `--set cycles=N` bounds the walk. The display is checked before any VTK window
// exists: VTK 9.1 here is X11-only and aborts the process without one.
#include <charconv>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "gaitscope/walk.h"
#include "gaitscope_viewer/viewer_state.h"
#include "gaitscope_viewer/viewer_window.h"
#include "gaitscope_views/offscreen.h"

namespace gaitscope::app {
namespace {

constexpr int kMinSide = 480, kMaxSide = 4096; // pixels

struct ViewOptions {
  ConfigOptions config;
  std::string size = "1280x900";
  std::optional<int> cycles;       // play this many cycles and stop (default: endless)
  std::optional<double> exitAfter; // testing: close after this many seconds of wall time
};

/// `--set cycles=N` names the walk's length explicitly, as `--cycles N` does. The
/// configuration file's `cycles` bounds simulate, check, render and export only.
bool setsCycles(const ConfigOptions& config) {
  for (const std::string& setting : config.sets)
    if (setting.substr(0, setting.find('=')) == "cycles")
      return true;
  return false;
}

std::optional<int> parseInt(const std::string& text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty())
    return std::nullopt;
  return value;
}

std::pair<int, int> parseWindowSize(const std::string& text) {
  const auto x = text.find('x');
  const auto width = x == std::string::npos ? std::nullopt : parseInt(text.substr(0, x));
  const auto height = x == std::string::npos ? std::nullopt : parseInt(text.substr(x + 1));
  if (!width || !height || *width < kMinSide || *width > kMaxSide || *height < kMinSide ||
      *height > kMaxSide)
    throw UsageError("--size '" + text + "': expected WIDTHxHEIGHT in pixels, each " +
                     std::to_string(kMinSide) + ".." + std::to_string(kMaxSide) +
                     " (e.g. 1280x900)");
  return {*width, *height};
}

void runView(const ViewOptions& options) {
  const auto [width, height] = parseWindowSize(options.size);
  if (options.exitAfter && !(*options.exitAfter >= 0.0 && *options.exitAfter <= 3600.0))
    throw UsageError("--exit-after " + std::to_string(*options.exitAfter) +
                     ": expected seconds from 0 to 3600");
  if (options.cycles && *options.cycles < 1)
    throw UsageError("--cycles " + std::to_string(*options.cycles) +
                     ": expected a whole number of gait cycles, at least 1");
  ConfigOptions config = options.config;
  if (options.cycles) // after the other settings, so it wins (the key's range still applies)
    config.sets.push_back("cycles=" + std::to_string(*options.cycles));
  const bool bounded = options.cycles || setsCycles(options.config);
  const GaitModel model = loadModel(config);
  std::string reason;
  if (!views::displayAvailable(&reason))
    throw UsageError("view needs a display (" + reason +
                     "): run it in a desktop session, or use 'gaitscope render' to write "
                     "images without one");
  std::unique_ptr<views::ViewerState> state;
  try {
    state = std::make_unique<views::ViewerState>(
        model, bounded ? views::WalkLength::ConfiguredCycles : views::WalkLength::Endless);
  } catch (const ReachLostError& e) {
    throw RuntimeFailure(std::string("the walk cannot be computed: ") + e.what());
  }
  views::ViewerOptions windowOptions;
  windowOptions.width = width;
  windowOptions.height = height;
  views::ViewerWindow window(*state, windowOptions);
  if (bounded)
    std::cout << "gaitscope view: " << model.parameters().cycles
              << (model.parameters().cycles == 1 ? " cycle, " : " cycles, ") << state->frameCount()
              << " frames";
  else
    std::cout << "gaitscope view: walking on until you quit (the last "
              << views::WalkTimeline::kWindowCycles
              << " cycles are kept; --cycles N stops after N cycles)";
  std::cout << "; press h in the window for the keys, q to quit\n" << std::flush;
  window.run(options.exitAfter);
}

} // namespace

void registerViewCommand(CLI::App& app) {
  auto options = std::make_shared<ViewOptions>();
  auto* command = app.add_subcommand(
      "view", "Interactive singularity inspector: the dashboard in a window (needs a display)");
  addConfigOptions(*command, options->config);
  command->add_option("--size", options->size, "Window WIDTHxHEIGHT in pixels (default 1280x900)");
  command->add_option("--cycles", options->cycles,
                      "Play N gait cycles and stop (default: walk on until quit; an explicit "
                      "--set cycles=N does the same)");
  // For end-to-end tests and demos: quit on its own after N seconds of wall time.
  command->add_option("--exit-after", options->exitAfter, "Close after SECONDS")->group("");
  command->callback([options] { runView(*options); });
}

} // namespace gaitscope::app
