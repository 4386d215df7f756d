// `gaitscope view [CONFIG] [--set key=value]... [--size WxH] [--cycles N] [--atlas DIR
// [--metric NAME] [--slice KEY=VALUE]]`: the interactive singularity inspector
// (docs/viewer.md), with an atlas panel when --atlas is given. It walks on for ever unless
// `--cycles N` or an explicit `--set cycles=N` bounds the walk. The display is checked before any
// VTK window exists: VTK 9.1 here is X11-only and aborts the process without one.
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "atlas_input.h"
#include "commands.h"
#include "flag_values.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope_viewer/viewer_state.h"
#include "gaitscope_viewer/viewer_window.h"
#include "gaitscope_views/atlas_view.h"
#include "gaitscope_views/offscreen.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

namespace gaitscope::app {
namespace {

constexpr int kMinSide = 480, kMaxSide = 4096; // pixels

struct ViewOptions {
  ConfigOptions config;
  std::optional<std::string> size; ///< default 1280x900, 1600x900 with an atlas
  std::optional<std::string> atlas;
  std::optional<std::string> metric;
  std::vector<std::string> slices;
  std::optional<int> cycles;            // play this many cycles and stop (default: endless)
  std::optional<std::string> exitAfter; // testing: close after this many seconds of wall time
};

/// `--set cycles=N` names the walk's length explicitly, as `--cycles N` does. The
/// configuration file's `cycles` bounds simulate, check, render and export only.
bool setsCycles(const ConfigOptions& config) {
  for (const std::string& setting : config.sets)
    if (setting.substr(0, setting.find('=')) == "cycles")
      return true;
  return false;
}

/// --exit-after SECONDS, 0 to 3600.
std::optional<double> parseExitAfter(const std::optional<std::string>& text) {
  if (!text)
    return std::nullopt;
  const auto seconds = parseNumber<double>(*text);
  if (!seconds || !(*seconds >= 0.0 && *seconds <= 3600.0))
    throw FlagError("--exit-after '" + *text + "': expected a number of seconds from 0 to 3600");
  return seconds;
}

std::optional<AtlasInput> loadAtlas(const ViewOptions& options) {
  if (!options.atlas) {
    if (options.metric || !options.slices.empty())
      throw FlagError("--metric and --slice go with --atlas DIR");
    return std::nullopt;
  }
  return readAtlasInput(*options.atlas, options.metric, options.slices);
}

/// CONFIG and --set; with an atlas and neither, the atlas's base configuration.
GaitModel startingModel(const ViewOptions& options, const ConfigOptions& config,
                        const std::optional<AtlasInput>& atlas) {
  if (!atlas || hasConfiguration(options.config))
    return loadModel(config);
  try {
    return GaitModel(markedParameters(config, *atlas->table));
  } catch (const ParameterError& e) {
    throw UsageError("--atlas '" + *options.atlas +
                     "': its base configuration is not a feasible walk (" + e.what() +
                     "); give CONFIG or --set for the walk to start with");
  }
}

void runView(const ViewOptions& options) {
  const auto [width, height] =
      parseSize(options.size.value_or(options.atlas ? "1600x900" : "1280x900"), kMinSide, kMaxSide,
                "1280x900");
  const std::optional<double> exitAfter = parseExitAfter(options.exitAfter);
  if (options.cycles && *options.cycles < 1)
    throw FlagError("--cycles " + std::to_string(*options.cycles) +
                    ": expected a whole number of gait cycles, at least 1");
  ConfigOptions config = options.config;
  if (options.cycles) // after the other settings, so it wins (the key's range still applies)
    config.sets.push_back("cycles=" + std::to_string(*options.cycles));
  const bool bounded = options.cycles || setsCycles(options.config);
  const std::optional<AtlasInput> atlas = loadAtlas(options);
  const GaitModel model = startingModel(options, config, atlas);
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
  if (atlas) {
    state->attachAtlas(atlas->table, atlas->metric);
    if (!atlas->slices.empty())
      windowOptions.atlasSlice = atlas->sliceFor(model.parameters());
  }
  views::ViewerWindow window(*state, windowOptions);
  if (bounded)
    std::cerr << "gaitscope view: " << model.parameters().cycles
              << (model.parameters().cycles == 1 ? " cycle, " : " cycles, ") << state->frameCount()
              << " frames";
  else
    std::cerr << "gaitscope view: walking on until you quit (the last "
              << views::WalkTimeline::kWindowCycles
              << " cycles are kept; --cycles N stops after N cycles)";
  std::cerr << "; press h in the window for the keys, q to quit\n" << std::flush;
  window.run(exitAfter);
}

} // namespace

void registerViewCommand(CLI::App& app) {
  auto options = std::make_shared<ViewOptions>();
  auto* command = app.add_subcommand(
      "view", "Interactive singularity inspector: the dashboard in a window (needs a display)");
  addConfigOptions(*command, options->config);
  command->add_option("--size", options->size,
                      "Window WIDTHxHEIGHT in pixels (default 1280x900, 1600x900 with --atlas)");
  command->add_option("--cycles", options->cycles,
                      "Play N gait cycles and stop (default: walk on until quit; an explicit "
                      "--set cycles=N does the same)");
  command
      ->add_option("--atlas", options->atlas,
                   "Show this atlas folder beside the walk: hover a cell for its values, "
                   "click a feasible cell to walk with its parameters")
      ->type_name("DIR");
  command
      ->add_option("--metric", options->metric,
                   "With --atlas: the metric to colour by (default: the larger of the two "
                   "legs' singular time per cycle)")
      ->type_name("NAME");
  command
      ->add_option("--slice", options->slices,
                   "With --atlas: KEY=VALUE of a swept key beyond the first two (once per key; "
                   "default: the value nearest the walk's)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  // For end-to-end tests and demos: quit on its own after N seconds of wall time.
  command->add_option("--exit-after", options->exitAfter, "Close after SECONDS")
      ->type_name("SECONDS")
      ->group("");
  command->callback([options] { runView(*options); });
}

} // namespace gaitscope::app
