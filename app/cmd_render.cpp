// `gaitscope render [CONFIG] [--set key=value]... --out FILE.png [--view V] [--frame K |
// --cycle-percent P] [--size WxH] [--mode M]`, or `--frames A:B:STEP --out DIR/` for a
// numbered PNG sequence, or `--view atlas --atlas DIR [--metric NAME] [--slice KEY=VALUE]`
// for the heat map of an atlas folder. Every flag is checked before the walk is run and before any
// VTK window exists; outputs follow gaitscope_views/output_target.h (a PNG replaces its target only
// when complete, a sequence appears as a whole folder), so a failure never leaves a partial or
// wrong file behind. Only the frames the picture needs are computed (views::framesForPicture), so
// memory does not grow with `cycles`.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <vtkImageData.h>

#include "atlas_input.h"
#include "commands.h"
#include "flag_text.h"
#include "gaitscope/io/output_target.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope_viewer/viewer_animation.h"
#include "gaitscope_views/atlas_view.h"
#include "gaitscope_views/frame_choice.h"
#include "gaitscope_views/offscreen.h"
#include "gaitscope_views/view_options.h"
#include "gaitscope_views/view_registry.h"
#include "realism_options.h"
#include "render_flags.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

namespace gaitscope::app {
namespace {

namespace fs = std::filesystem;
using views::DisplayMode;
using views::ViewKind;

// render keeps every frame up to the last one it shows (about 0.6 kB each with the views'
// copies): beyond this the memory, not the walk, is the limit.
constexpr int kMaxKeptFrames = 1'000'000;

struct RenderOptions {
  ConfigOptions config;
  std::string out;
  std::string view = views::toString(ViewKind::Dashboard);
  std::optional<std::string> frame;
  std::optional<std::string> cyclePercent;
  std::optional<std::string> frames;
  std::string size = "1280x720";
  std::string mode = views::toString(DisplayMode::Full);
  std::optional<std::string> animation; ///< --animation FILE.ogv | DIR/ (replaces --out)
  bool normative = false;               ///< the chart's normative mode
  std::string reference;                ///< its reference class (empty: by speed)
  bool force = false;                   ///< replace a non-empty --frames / --animation folder
  std::optional<std::string> atlas;     ///< --view atlas: the atlas folder
  std::optional<std::string> metric;    ///< --view atlas: the metric shown
  std::vector<std::string> slices;      ///< --view atlas: KEY=VALUE of keys beyond the 2nd
};

/// The frames a render of frames up to `lastShown` needs (see framesForPicture), after
/// checking that keeping them fits in memory.
std::vector<FrameData> walkFor(const GaitModel& model, int lastShown, const std::string& flag) {
  if (lastShown >= kMaxKeptFrames)
    throw FlagError(flag +
                    ": render keeps every frame up to the last one it shows; allowed: "
                    "frames up to " +
                    std::to_string(kMaxKeptFrames - 1) + " (asked for frame " +
                    std::to_string(lastShown) + ")");
  return views::framesForPicture(model, lastShown);
}

/// The frame range of this walk, checked against `kMaxKeptFrames` too: "0..324".
std::string frameRangeOf(int walkFrames) {
  return "0.." + std::to_string(std::min(walkFrames, kMaxKeptFrames) - 1);
}

void checkDisplay() {
  std::string reason;
  if (!views::displayAvailable(&reason))
    throw UsageError("render needs an X display (" + reason +
                     "); run it under Xvfb, e.g.: xvfb-run -a -s \"-screen 0 1280x1024x24\" "
                     "gaitscope render ...");
}

/// True for a view of the walk's realism analysis (--view map): it needs the reference.
bool showsRealism(views::ViewKind view) {
  return views::viewRegistration(view).subject == views::ViewSubject::Realism;
}

/// --normative (the views with a normative mode only) and --reference (with --normative or
/// a view of the realism analysis, --view map), checked before the walk runs.
void checkNormativeFlags(const RenderOptions& options, views::ViewKind view) {
  const bool realismView = showsRealism(view);
  if (options.normative && !views::viewRegistration(view).normativeMode)
    throw FlagError("--normative: only --view " + views::normativeViewNames(" and --view ") +
                    " have a normative mode (got --view " + quoted(options.view) + ")");
  if (!options.reference.empty() && !options.normative && !realismView)
    throw FlagError("--reference " + quoted(options.reference) +
                    ": only used with --normative (the chart's normative mode) or --view map");
  if (options.normative || realismView)
    loadReference(options.reference); // an unknown class or missing data, before the walk
}

/// The scene options of --normative and --view map: the realism analysis of the whole walk
/// (streamed, as check does, so it covers every stride whatever frames the picture keeps).
struct NormativeScene {
  std::optional<RealismReport> report;
  views::SceneOptions options;
  NormativeScene(const NormativeScene&) = delete;
  NormativeScene(const RenderOptions& flags, const GaitModel& model) {
    if (flags.normative || showsRealism(parseView(flags.view))) {
      report = analyseRealism(model, flags.reference);
      options.normative = &*report;
    }
  }
};

/// `--animation FILE.ogv | DIR/`: every frame (or --frames A:B:STEP) as a video or PNG
/// sequence at the walk's frame rate; the writer is views::writeAnimation.
void runAnimation(const RenderOptions& options) {
  if (!options.out.empty())
    throw FlagError("--animation cannot be combined with --out: --animation names the output");
  if (options.frame || options.cyclePercent)
    throw FlagError("--animation renders a range of frames: use --frames A:B:STEP instead of "
                    "--frame or --cycle-percent");
  views::AnimationTarget target;
  try {
    target = views::parseAnimationTarget(*options.animation, options.force);
  } catch (const std::invalid_argument& e) {
    throw FlagError(e.what());
  }
  const views::ViewKind view = parseView(options.view);
  if (views::viewRegistration(view).subject != views::ViewSubject::Walk)
    throw FlagError("--animation: the " + options.view +
                    " view is a still image; use --out FILE.png");
  const views::DisplayMode mode = parseMode(options.mode);
  const Size size = parseImageSize(options.size);
  checkNormativeFlags(options, view);
  const std::optional<FrameRange> range =
      options.frames ? std::optional(parseFrameRange(*options.frames)) : std::nullopt;

  const GaitModel model = loadModel(options.config);
  const int walkFrames = expectedFrameCount(model);
  const FrameRange shown = range.value_or(FrameRange{0, walkFrames - 1, 1});
  if (shown.last > walkFrames - 1 || shown.last >= kMaxKeptFrames)
    throw FlagError((range ? "--frames " + quoted(*options.frames) : std::string("--animation")) +
                    ": frames must lie in " + frameRangeOf(walkFrames) + " (this walk has " +
                    std::to_string(walkFrames) + " frames)");
  std::vector<int> indices;
  for (int k = shown.first; k <= shown.last; k += shown.step)
    indices.push_back(k);

  checkDisplay();
  const std::vector<FrameData> frames = walkFor(model, indices.back(), "--frames");
  const NormativeScene normative(options, model);
  views::OffscreenScene scene(view, frames, model, size.width, size.height, normative.options);
  scene.setDisplayMode(mode);
  scene.setWalkFrameCount(walkFrames);
  const int rate = views::animationFrameRate(model.parameters().timeStep, shown.step);
  try {
    views::writeAnimation(scene, indices, target, rate);
  } catch (const io::OutputWriteError&) {
    rethrowOutputError("--animation");
  } catch (const std::runtime_error& e) {
    throw RuntimeFailure("--animation " + quoted(*options.animation) + ": " + e.what());
  }
  std::cerr << "gaitscope: wrote " << counted(indices.size(), "frame") << " to "
            << target.path.string() << " (" << views::toString(view) << ", frames " << shown.first
            << ".." << shown.last << " step " << shown.step << ", " << rate << " frames/s, "
            << size.width << "x" << size.height << ")\n";
}

/// `--view atlas --atlas DIR [--metric NAME] [--slice KEY=VALUE]`: the atlas's heat map, with
/// the current configuration (CONFIG and --set, else the atlas's base) marked.
void runAtlasRender(const RenderOptions& options) {
  checkNormativeFlags(options, ViewKind::Atlas);
  if (!options.atlas)
    throw FlagError("--view atlas: give the atlas folder with --atlas DIR (made by gaitscope "
                    "atlas ... --out DIR)");
  if (options.frame || options.cyclePercent || options.frames || options.animation)
    throw FlagError("--view atlas draws the atlas, not frames of a walk: --frame, "
                    "--cycle-percent, --frames and --animation do not apply; use --out FILE.png");
  if (options.out.empty())
    throw FlagError("--out FILE.png is required");
  checkPngTarget(options.out);
  const Size size = parseImageSize(options.size);
  const AtlasInput atlas = readAtlasInput(*options.atlas, options.metric, options.slices);
  const GaitParameters marked = markedParameters(options.config, *atlas.table);
  const AtlasSlice slice = atlas.sliceFor(marked);
  checkDisplay();
  views::OffscreenScene scene(*atlas.table, atlas.metric, slice, size.width, size.height);
  scene.find<views::AtlasView>()->setCurrentParameters(marked);
  try {
    scene.writePng(options.out);
  } catch (const io::OutputWriteError&) {
    rethrowOutputError("--out");
  }
  std::cerr << "gaitscope: wrote " << options.out << " (atlas of "
            << counted(static_cast<std::size_t>(atlas.table->grid.cellCount()), "cell") << ", "
            << atlas.metric << ", " << size.width << "x" << size.height << ")\n";
}

void runRender(const RenderOptions& options) {
  if (options.view == views::toString(ViewKind::Atlas))
    return runAtlasRender(options);
  if (options.atlas || options.metric || !options.slices.empty())
    throw FlagError("--atlas, --metric and --slice go with --view atlas");
  if (options.animation)
    return runAnimation(options);
  if (options.out.empty())
    throw FlagError("--out FILE.png (or DIR/ with --frames) or --animation FILE.ogv|DIR/ is "
                    "required");
  // 1. Flags that do not need the walk.
  const views::ViewKind view = parseView(options.view);
  const views::DisplayMode mode = parseMode(options.mode);
  const Size size = parseImageSize(options.size);
  checkNormativeFlags(options, view);
  std::optional<FrameRange> range;
  if (options.frames) {
    if (options.frame || options.cyclePercent)
      throw FlagError("--frames cannot be combined with --frame or --cycle-percent");
    range = parseFrameRange(*options.frames);
  }
  std::optional<double> percent;
  if (options.cyclePercent) {
    percent = parseNumber<double>(*options.cyclePercent);
    if (!percent || !(*percent >= 0.0 && *percent <= 100.0))
      throw FlagError("--cycle-percent " + quoted(*options.cyclePercent) +
                      ": expected a number from 0 to 100 (percent of the gait cycle)");
  }
  if (options.out.empty())
    throw FlagError("--out: the output name is empty");
  const fs::path out(options.out);
  const io::ExistingFolder existing =
      options.force ? io::ExistingFolder::Replace : io::ExistingFolder::ReplaceIfEmpty;
  try {
    if (range) {
      // A folder named like a picture is almost always a forgotten --frames: say so.
      if (hasPngExtension(out) && options.out.back() != '/' && !fs::is_directory(out))
        throw FlagError("--out " + quoted(options.out) +
                        ": with --frames, --out names a folder of PNG files, not a .png file "
                        "(write '" +
                        options.out + "/' for a folder of that name)");
      io::checkOutputFolder(out, existing);
    }
  } catch (const io::OutputTargetError&) {
    rethrowOutputError("--out");
  }
  if (!range)
    checkPngTarget(options.out);

  // 2. The frame flags, against the walk's length; then only the frames the picture needs.
  const GaitModel model = loadModel(options.config);
  const int walkFrames = expectedFrameCount(model);
  const int lastFrame = walkFrames - 1;
  const std::string frameRange = frameRangeOf(walkFrames);
  std::vector<int> toRender;
  if (range) {
    if (range->last > lastFrame || range->last >= kMaxKeptFrames)
      throw FlagError("--frames " + quoted(*options.frames) + ": frames must lie in " + frameRange +
                      " (this walk has " + std::to_string(walkFrames) + " frames)");
    for (int k = range->first; k <= range->last; k += range->step)
      toRender.push_back(k);
  } else if (options.frame) {
    const auto k = parseNumber<int>(*options.frame);
    if (!k || *k < 0 || *k > lastFrame || *k >= kMaxKeptFrames)
      throw FlagError("--frame " + quoted(*options.frame) + ": expected a frame index in " +
                      frameRange + " (this walk has " + std::to_string(walkFrames) + " frames)");
    toRender.push_back(*k);
  } else if (percent) {
    const auto k = views::frameAtCyclePercent(model, *percent);
    if (!k)
      throw FlagError("--cycle-percent: this walk has no walking cycle");
    toRender.push_back(*k);
  } else {
    // Default: where the story is, the first frame with a singular knee while walking.
    toRender.push_back(
        views::firstSingularEntryFrame(model, model.singularThreshold()).value_or(0));
  }

  // 3. VTK, only now and only with a display (VTK 9.1 aborts without one).
  checkDisplay();
  const std::vector<FrameData> frames =
      walkFor(model, toRender.back(), range ? "--frames" : "--frame");
  const NormativeScene normative(options, model);
  views::OffscreenScene scene(view, frames, model, size.width, size.height, normative.options);
  scene.setDisplayMode(mode);
  scene.setWalkFrameCount(walkFrames);
  const int digits = static_cast<int>(std::to_string(lastFrame).size());
  try {
    if (range) {
      io::OutputFolder folder(out, existing);
      for (int k : toRender) {
        scene.setFrame(k);
        char name[32];
        std::snprintf(name, sizeof name, "frame_%0*d.png", digits, k);
        io::OutputFile png = io::OutputFile::insideTemporaryFolder(folder.path() / name);
        png.write(views::encodePng(scene.capture()));
        png.commit();
      }
      if (const std::string warning = folder.commit(); !warning.empty())
        std::cerr << "gaitscope: warning: " << warning << "\n";
    } else {
      scene.setFrame(toRender.front());
      scene.writePng(out);
      std::cerr << "gaitscope: wrote " << out.string() << " (" << views::toString(view)
                << ", frame " << toRender.front() << ", " << size.width << "x" << size.height
                << ")\n";
    }
  } catch (const io::OutputWriteError&) {
    rethrowOutputError("--out");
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
                      views::allowedViewKinds() + " (default " + options->view + ")");
  command->add_option("--atlas", options->atlas, "--view atlas: the atlas folder to draw")
      ->type_name("DIR");
  command
      ->add_option("--metric", options->metric,
                   "--view atlas: the metric to colour by (default: the larger of the two "
                   "legs' singular time per cycle)")
      ->type_name("NAME");
  command
      ->add_option("--slice", options->slices,
                   "--view atlas: KEY=VALUE of a swept key beyond the first two (once per key; "
                   "default: the value nearest the configuration)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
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
                      "Skeleton display mode: " + views::allowedDisplayModes() + " (default " +
                          options->mode + ")");
  command->add_flag("--normative", options->normative,
                    "Normative mode of --view " + views::normativeViewNames() +
                        ": the chart shows a leg's theta and zeta over its gait cycle against "
                        "normative data (mean, +-1 SD, foot off, GVS)");
  addReferenceOption(*command, options->reference);
  command->add_flag(
      "--force", options->force,
      "Replace a non-empty folder given to --frames (--out DIR/) or --animation DIR/");
  command->callback([options] { runRender(*options); });
}

} // namespace gaitscope::app
