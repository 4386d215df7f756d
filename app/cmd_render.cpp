// `gaitscope render [CONFIG] [--set key=value]... --out FILE.png [--view V] [--frame K |
// --cycle-percent P] [--size WxH] [--mode M]`, or `--frames A:B:STEP --out DIR/` for a
// numbered PNG sequence. Every flag is checked before the walk is run and before any VTK
// window exists; each PNG is rendered to a temporary file beside its target and renamed, so
// a failure never leaves a partial or wrong file behind.

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "commands.h"
#include "gaitscope/walk.h"
#include "gaitscope_views/atomic_file.h"
#include "gaitscope_views/frame_choice.h"
#include "gaitscope_views/offscreen.h"
#include "gaitscope_views/view_options.h"
#include "gaitscope_viewer/viewer_animation.h"

namespace gaitscope::app {
namespace {

namespace fs = std::filesystem;
using views::DisplayMode;
using views::ViewKind;

constexpr int kMinSide = 64, kMaxSide = 4096; // pixels

struct RenderOptions {
  ConfigOptions config;
  std::string out;
  std::string view = "dashboard";
  std::optional<std::string> frame;
  std::optional<std::string> cyclePercent;
  std::optional<std::string> frames;
  std::string size = "1280x720";
  std::string mode = "full";
  std::optional<std::string> animation; ///< --animation FILE.ogv | DIR/ (replaces --out)
};

std::string quoted(const std::string& text) {
  return "'" + text + "'";
}

/// "1 PNG file", "3 PNG files".
std::string counted(std::size_t count, const std::string& noun) {
  return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

template <typename Number> std::optional<Number> parseNumber(const std::string& text) {
  Number value{};
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || stop != end || text.empty())
    return std::nullopt;
  return value;
}

struct Size {
  int width = 0, height = 0;
};

Size parseSize(const std::string& text) {
  const auto x = text.find('x');
  const std::string allowed = "WIDTHxHEIGHT in pixels, each " + std::to_string(kMinSide) + ".." +
                              std::to_string(kMaxSide) + " (e.g. 1280x720)";
  if (x == std::string::npos)
    throw UsageError("--size " + quoted(text) + ": expected " + allowed);
  const auto width = parseNumber<int>(text.substr(0, x));
  const auto height = parseNumber<int>(text.substr(x + 1));
  if (!width || !height || *width < kMinSide || *width > kMaxSide || *height < kMinSide ||
      *height > kMaxSide)
    throw UsageError("--size " + quoted(text) + ": expected " + allowed);
  return {*width, *height};
}

struct FrameRange {
  int first = 0, last = 0, step = 1;
};

FrameRange parseFrameRange(const std::string& text) {
  const std::string allowed = "A:B:STEP with integers 0 <= A <= B and STEP >= 1 (e.g. 0:100:5)";
  const auto colon1 = text.find(':');
  const auto colon2 = colon1 == std::string::npos ? colon1 : text.find(':', colon1 + 1);
  if (colon2 == std::string::npos)
    throw UsageError("--frames " + quoted(text) + ": expected " + allowed);
  const auto first = parseNumber<int>(text.substr(0, colon1));
  const auto last = parseNumber<int>(text.substr(colon1 + 1, colon2 - colon1 - 1));
  const auto step = parseNumber<int>(text.substr(colon2 + 1));
  if (!first || !last || !step || *first < 0 || *last < *first || *step < 1)
    throw UsageError("--frames " + quoted(text) + ": expected " + allowed);
  return {*first, *last, *step};
}

bool hasPngExtension(const fs::path& path) {
  std::string extension = path.extension().string();
  for (char& c : extension)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".png";
}

/// --view and --mode, checked before anything runs.
views::ViewKind parseView(const std::string& text) {
  const auto view = views::parseViewKind(text);
  if (!view)
    throw UsageError("--view " + quoted(text) +
                     ": unknown view (allowed: " + views::allowedViewKinds() + ")");
  return *view;
}

views::DisplayMode parseMode(const std::string& text) {
  const auto mode = views::parseDisplayMode(text);
  if (!mode)
    throw UsageError("--mode " + quoted(text) +
                     ": unknown display mode (allowed: " + views::allowedDisplayModes() + ")");
  return *mode;
}

/// Renders one PNG: to a temporary file beside `target`, then renamed onto it.
void renderAtomically(views::OffscreenScene& scene, const fs::path& target) {
  try {
    views::writeAtomically(target, ".png",
                           [&](const fs::path& temporary) { scene.writePng(temporary); });
  } catch (const std::exception& e) {
    throw RuntimeFailure("--out " + quoted(target.string()) + ": " + e.what());
  }
}

void checkDisplay() {
  std::string reason;
  if (!views::displayAvailable(&reason))
    throw UsageError("render needs an X display (" + reason +
                     "); run it under Xvfb, e.g.: xvfb-run -a -s \"-screen 0 1280x1024x24\" "
                     "gaitscope render ...");
}

/// `--animation FILE.ogv | DIR/`: every frame (or --frames A:B:STEP) as a video or PNG
/// sequence at the walk's frame rate; the writer is views::writeAnimation.
void runAnimation(const RenderOptions& options) {
  if (!options.out.empty())
    throw UsageError("--animation cannot be combined with --out: --animation names the output");
  if (options.frame || options.cyclePercent)
    throw UsageError("--animation renders a range of frames: use --frames A:B:STEP instead of "
                     "--frame or --cycle-percent");
  views::AnimationTarget target;
  try {
    target = views::parseAnimationTarget(*options.animation);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const views::ViewKind view = parseView(options.view);
  const views::DisplayMode mode = parseMode(options.mode);
  const Size size = parseSize(options.size);
  const std::optional<FrameRange> range =
      options.frames ? std::optional(parseFrameRange(*options.frames)) : std::nullopt;

  const GaitModel model = loadModel(options.config);
  const std::vector<FrameData> frames = simulateWalk(model);
  const int lastFrame = static_cast<int>(frames.size()) - 1;
  const FrameRange shown = range.value_or(FrameRange{0, lastFrame, 1});
  if (shown.last > lastFrame)
    throw UsageError("--frames " + quoted(*options.frames) + ": frames must lie in 0.." +
                     std::to_string(lastFrame) + " (this walk has " +
                     std::to_string(frames.size()) + " frames)");
  std::vector<int> indices;
  for (int k = shown.first; k <= shown.last; k += shown.step)
    indices.push_back(k);

  checkDisplay();
  views::OffscreenScene scene(view, frames, model, size.width, size.height);
  scene.setDisplayMode(mode);
  const int rate = views::animationFrameRate(model.parameters().timeStep, shown.step);
  try {
    views::writeAnimation(scene, indices, target, rate);
  } catch (const std::runtime_error& e) {
    throw RuntimeFailure("--animation " + quoted(*options.animation) + ": " + e.what());
  }
  std::cerr << "gaitscope: wrote " << counted(indices.size(), "frame") << " to "
            << target.path.string() << " (" << views::toString(view) << ", frames " << shown.first
            << ".." << shown.last << " step " << shown.step << ", " << rate << " frames/s, "
            << size.width << "x" << size.height << ")\n";
}

void runRender(const RenderOptions& options) {
  if (options.animation)
    return runAnimation(options);
  if (options.out.empty())
    throw UsageError("--out FILE.png (or DIR/ with --frames) or --animation FILE.ogv|DIR/ is "
                     "required");
  // 1. Flags that do not need the walk.
  const views::ViewKind view = parseView(options.view);
  const views::DisplayMode mode = parseMode(options.mode);
  const Size size = parseSize(options.size);
  std::optional<FrameRange> range;
  if (options.frames) {
    if (options.frame || options.cyclePercent)
      throw UsageError("--frames cannot be combined with --frame or --cycle-percent");
    range = parseFrameRange(*options.frames);
  }
  std::optional<double> percent;
  if (options.cyclePercent) {
    percent = parseNumber<double>(*options.cyclePercent);
    if (!percent || !(*percent >= 0.0 && *percent <= 100.0))
      throw UsageError("--cycle-percent " + quoted(*options.cyclePercent) +
                       ": expected a number from 0 to 100 (percent of the gait cycle)");
  }
  if (options.out.empty())
    throw UsageError("--out: the output name is empty");
  const fs::path out(options.out);
  std::error_code error;
  if (range) {
    if (fs::exists(out, error) && !fs::is_directory(out, error))
      throw UsageError("--out " + quoted(options.out) +
                       ": with --frames, --out must be a folder (DIR/)");
  } else {
    if (fs::is_directory(out, error) || options.out.back() == '/')
      throw UsageError("--out " + quoted(options.out) +
                       ": is a folder; give a FILE.png (or use --frames A:B:STEP)");
    if (!hasPngExtension(out))
      throw UsageError("--out " + quoted(options.out) + ": expected a file name ending in .png");
    const fs::path parent = out.parent_path().empty() ? fs::path(".") : out.parent_path();
    if (!fs::is_directory(parent, error))
      throw UsageError("--out " + quoted(options.out) + ": the folder " + quoted(parent.string()) +
                       " does not exist");
  }

  // 2. The walk, then the frame flags that depend on its length.
  const GaitModel model = loadModel(options.config);
  const std::vector<FrameData> frames = simulateWalk(model);
  const int lastFrame = static_cast<int>(frames.size()) - 1;
  const std::string frameRange = "0.." + std::to_string(lastFrame);
  std::vector<int> toRender;
  if (range) {
    if (range->last > lastFrame)
      throw UsageError("--frames " + quoted(*options.frames) + ": frames must lie in " +
                       frameRange + " (this walk has " + std::to_string(frames.size()) +
                       " frames)");
    for (int k = range->first; k <= range->last; k += range->step)
      toRender.push_back(k);
  } else if (options.frame) {
    const auto k = parseNumber<int>(*options.frame);
    if (!k || *k < 0 || *k > lastFrame)
      throw UsageError("--frame " + quoted(*options.frame) + ": expected a frame index in " +
                       frameRange + " (this walk has " + std::to_string(frames.size()) +
                       " frames)");
    toRender.push_back(*k);
  } else if (percent) {
    const auto k = views::frameAtCyclePercent(frames, *percent);
    if (!k)
      throw UsageError("--cycle-percent: this walk has no walking cycle");
    toRender.push_back(*k);
  } else {
    // Default: where the story is, the first frame with a singular knee while walking.
    toRender.push_back(
        views::firstSingularEntryFrame(frames, model.singularThreshold()).value_or(0));
  }

  // 3. VTK, only now and only with a display (VTK 9.1 aborts without one).
  checkDisplay();
  if (range) {
    fs::create_directories(out, error);
    if (error)
      throw RuntimeFailure("--out " + quoted(options.out) +
                           ": cannot create the folder: " + error.message());
  }
  views::OffscreenScene scene(view, frames, model, size.width, size.height);
  scene.setDisplayMode(mode);
  const int digits = static_cast<int>(std::to_string(lastFrame).size());
  for (int k : toRender) {
    scene.setFrame(k);
    fs::path target = out;
    if (range) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%0*d.png", digits, k);
      target = out / name;
    }
    renderAtomically(scene, target);
    if (!range)
      std::cerr << "gaitscope: wrote " << target.string() << " (" << views::toString(view)
                << ", frame " << k << ", " << size.width << "x" << size.height << ")\n";
  }
  if (range)
    std::cerr << "gaitscope: wrote " << counted(toRender.size(), "PNG file") << " to "
              << out.string() << " (" << views::toString(view) << ", frames " << range->first
              << ".." << range->last << " step " << range->step << ", " << size.width << "x"
              << size.height << ")\n";
}

} // namespace

void registerRenderCommand(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  auto* command = app.add_subcommand(
      "render", "Render a view of the walk offscreen to PNG (needs an X display)");
  addConfigOptions(*command, options->config);
  command->add_option("--out", options->out, "Output FILE.png, or a folder DIR/ with --frames");
  command->add_option("--animation", options->animation,
                      "Write an animation instead: FILE.ogv (Ogg Theora) or DIR/ (PNG sequence), "
                      "all frames or --frames A:B:STEP, at 1/(dt*STEP) frames/s");
  command->add_option("--view", options->view,
                      "dashboard|skeleton|chart|detj|workspace (default dashboard)");
  auto* frame = command->add_option(
      "--frame", options->frame,
      "Frame index to show (default: the first frame with a singular knee while walking)");
  auto* percent = command->add_option("--cycle-percent", options->cyclePercent,
                                      "Show the first cycle's frame nearest to P % (0-100)");
  frame->excludes(percent);
  command->add_option("--frames", options->frames,
                      "A:B:STEP: render frames A..B every STEP into --out DIR/");
  command->add_option("--size", options->size, "WIDTHxHEIGHT in pixels (default 1280x720)");
  command->add_option("--mode", options->mode,
                      "Skeleton display mode: full|stick|legs (default full)");
  command->callback([options] { runRender(*options); });
}

} // namespace gaitscope::app
