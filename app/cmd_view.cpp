// `gaitscope view [CONFIG] [--set key=value]... [--size WxH]`: the interactive singularity
// inspector (docs/viewer.md). The display is checked before any VTK window exists: VTK 9.1
// here is X11-only and aborts the process without one.
#include <charconv>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "gaitscope/walk.h"
#include "gaitscope_views/offscreen.h"
#include "gaitscope_viewer/viewer_state.h"
#include "gaitscope_viewer/viewer_window.h"

namespace gaitscope::app {
namespace {

constexpr int kMinSide = 480, kMaxSide = 4096; // pixels

struct ViewOptions {
  ConfigOptions config;
  std::string size = "1280x900";
  std::optional<std::string> exitAfter; // testing: close after this many seconds of wall time
};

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

/// --exit-after SECONDS, 0 to 3600.
std::optional<double> parseExitAfter(const std::optional<std::string>& text) {
  if (!text)
    return std::nullopt;
  double seconds = 0.0;
  const char* end = text->data() + text->size();
  const auto [stop, error] = std::from_chars(text->data(), end, seconds);
  if (text->empty() || error != std::errc() || stop != end ||
      !(seconds >= 0.0 && seconds <= 3600.0))
    throw UsageError("--exit-after '" + *text + "': expected a number of seconds from 0 to 3600");
  return seconds;
}

void runView(const ViewOptions& options) {
  const auto [width, height] = parseWindowSize(options.size);
  const std::optional<double> exitAfter = parseExitAfter(options.exitAfter);
  const GaitModel model = loadModel(options.config);
  std::string reason;
  if (!views::displayAvailable(&reason))
    throw UsageError("view needs a display (" + reason +
                     "): run it in a desktop session, or use 'gaitscope render' to write "
                     "images without one");
  std::unique_ptr<views::ViewerState> state;
  try {
    state = std::make_unique<views::ViewerState>(model);
  } catch (const ReachLostError& e) {
    throw RuntimeFailure(std::string("the walk cannot be computed: ") + e.what());
  }
  views::ViewerOptions windowOptions;
  windowOptions.width = width;
  windowOptions.height = height;
  views::ViewerWindow window(*state, windowOptions);
  std::cerr << "gaitscope view: " << state->frameCount()
            << " frames; press h in the window for the keys, q to quit\n"
            << std::flush;
  window.run(exitAfter);
}

} // namespace

void registerViewCommand(CLI::App& app) {
  auto options = std::make_shared<ViewOptions>();
  auto* command = app.add_subcommand(
      "view", "Interactive singularity inspector: the dashboard in a window (needs a display)");
  addConfigOptions(*command, options->config);
  command->add_option("--size", options->size, "Window WIDTHxHEIGHT in pixels (default 1280x900)");
  // For end-to-end tests and demos: quit on its own after N seconds of wall time.
  command->add_option("--exit-after", options->exitAfter, "Close after SECONDS")
      ->type_name("SECONDS")
      ->group("");
  command->callback([options] { runView(*options); });
}

} // namespace gaitscope::app
