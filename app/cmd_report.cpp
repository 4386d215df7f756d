// `gaitscope report [CONFIG] [--set key=value]... --out REPORT.html [--pdf REPORT.pdf]
// [--reference CLASS] [--atlas DIR] [--force] [--quiet]`: the gait report as one
// self-contained HTML page (core/report writes it) with the views' pictures inlined, and
// optionally the same page as an A4 PDF (Chromium). Every flag and output is checked before
// the walk runs; the outputs are written only when everything is ready, each replacing its
// target only when complete.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "atlas_input.h"
#include "commands.h"
#include "flag_text.h"
#include "gaitscope/analysis/band_time.h"
#include "gaitscope/analysis/check.h"
#include "gaitscope/io/output_target.h"
#include "gaitscope/report/report_page.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope_views/frame_choice.h"
#include "gaitscope_views/offscreen.h"
#include "pdf_printer.h"
#include "realism_options.h"
#include "report_pictures.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

namespace gaitscope::app {
namespace {

namespace fs = std::filesystem;

struct ReportOptions {
  ConfigOptions config;
  std::string out;
  std::optional<std::string> pdf;
  std::string reference;
  std::optional<std::string> atlas;
  bool force = false; ///< accepted; files are replaced without it (see registerReportCommand)
  bool quiet = false;
};

/// A word for a shell: as it is when safe, else in single quotes.
std::string shellWord(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789-_./=:,+@%") == std::string::npos)
    return word;
  std::string out = "'";
  for (const char c : word)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// The command that prints every number of the page: check --json of the same walk.
std::string reproduceCommand(const ReportOptions& options) {
  std::string line = "gaitscope check";
  if (!options.config.configPath.empty())
    line += " " + shellWord(options.config.configPath);
  for (const std::string& set : options.config.sets)
    line += " --set " + shellWord(set);
  if (!options.reference.empty())
    line += " --reference " + shellWord(options.reference);
  return line + " --json";
}

/// An output flag's target: a file name (not a folder) in an existing folder. An existing
/// regular file is replaced, as render --out and simulate --csv replace theirs (README,
/// "Output conventions").
void checkTarget(const std::string& flag, const std::string& text, std::string_view extension) {
  if (text.empty())
    throw FlagError(flag + ": the output name is empty");
  const fs::path path(text);
  if (text.back() == '/' || fs::is_directory(path))
    throw FlagError(flag + " " + quoted(text) + ": is a folder; give a FILE" +
                    std::string(extension));
  try {
    const ResolvedOutput resolved = resolveOutput(path);
    if (resolved.kind == ResolvedOutput::Kind::Direct)
      return; // a device, FIFO or /dev/stdout: written as it is (README, "Output conventions")
    if (path.extension() != extension)
      throw FlagError(flag + " " + quoted(text) + ": expected a file name ending in " +
                      std::string(extension));
  } catch (const OutputTargetError&) {
    rethrowOutputError(flag);
  }
}

/// The progress line on a terminal: "gaitscope: report: pictures 2/5".
bool gProgress = false;
int gPictures = kReportPictures; ///< the walk's pictures, and the atlas's
void showProgress(int done) {
  if (gProgress)
    std::fprintf(stderr, "\rgaitscope: report: pictures %d/%d", done, gPictures);
}

void runReport(const ReportOptions& options) {
  // 1. Flags, outputs and inputs, before the walk and before any window.
  if (options.out.empty())
    throw FlagError("--out REPORT.html is required");
  checkTarget("--out", options.out, ".html");
  if (options.pdf) {
    checkTarget("--pdf", *options.pdf, ".pdf");
    if (fs::weakly_canonical(*options.pdf) == fs::weakly_canonical(options.out))
      throw FlagError("--pdf and --out name the same file");
    requireChromium(); // before the walk
  }
  const NormativeReference reference = loadReference(options.reference);
  std::optional<AtlasInput> atlas;
  if (options.atlas)
    atlas = readAtlasInput(*options.atlas, std::nullopt, {});
  const GaitModel model = loadModel(options.config);
  std::string reason;
  if (!views::displayAvailable(&reason))
    throw UsageError("report renders its pictures offscreen and needs an X display (" + reason +
                     "); run it under Xvfb, e.g.: xvfb-run -a -s \"-screen 0 1280x1024x24\" "
                     "gaitscope report ...");
  gProgress = !options.quiet && ::isatty(STDERR_FILENO);
  gPictures = kReportPictures + (atlas ? 1 : 0);

  // 2. The numbers: check's (with realism) and the band time per state.
  CheckOptions checkOptions;
  checkOptions.reference = &reference;
  checkOptions.referenceClass = options.reference;
  const CheckResult result = checkWalk(model, checkOptions);
  // Streamed like check (constant memory for any number of cycles); a walk that loses reach
  // is counted up to there, as check counts it.
  BandTimeAccumulator bandTime(model.cycle(), model.parameters().timeStep);
  try {
    simulateWalk(model, [&](const FrameData& frame) { bandTime.add(frame); });
  } catch (const ReachLostError&) {
  }
  // The pictures need only the frames up to the one they show, the first entry into the
  // band (as render's default frame), and its cycle (views::framesForPicture).
  const std::optional<int> entry = views::firstSingularEntryFrame(model, model.singularThreshold());
  const std::vector<FrameData> frames = views::framesForPicture(model, entry.value_or(0));

  report::ReportInput input;
  input.model = &model;
  input.result = &result;
  input.referenceClass = result.realism ? reference.find(result.realism->referenceClass) : nullptr;
  input.commandLine = reproduceCommand(options);
  input.bandTime = bandTime.perCycle(result.metrics.cycles);
  input.singularEntryFrame = entry;

  // 3. The pictures, then the page (and the PDF) in memory, then the files.
  showProgress(0);
  renderReportPictures(input, model, frames, entry.value_or(0),
                       result.realism ? &*result.realism : nullptr, showProgress);
  if (atlas) {
    const GaitParameters marked = markedParameters(options.config, *atlas->table);
    input.atlas = report::AtlasSection{
        *options.atlas,
        counted(static_cast<std::size_t>(atlas->table->grid.cellCount()), "cell") +
            " coloured by " + atlas->metric + " (the default metric of render --view atlas).",
        renderAtlasPicture(*atlas->table, atlas->metric, atlas->sliceFor(marked), marked)};
  }
  showProgress(gPictures);
  if (gProgress)
    std::fputs("\n", stderr);
  std::ostringstream page;
  report::writeReportPage(page, input);
  const std::string pdf = options.pdf ? printPdf(page.str()) : std::string();
  try {
    OutputFile html{fs::path(options.out)};
    html.write(page.str());
    std::optional<OutputFile> pdfFile;
    if (options.pdf) {
      pdfFile.emplace(fs::path(*options.pdf));
      pdfFile->write(pdf);
    }
    html.commit();
    if (pdfFile)
      pdfFile->commit();
  } catch (const OutputWriteError&) {
    rethrowOutputError(options.pdf ? "--out/--pdf" : "--out");
  }
  if (!options.quiet)
    std::cerr << "gaitscope: wrote " << options.out
              << (options.pdf ? " and " + *options.pdf : std::string()) << " (check "
              << (result.passed() ? "PASS" : "FAIL") << ")\n";
}

} // namespace

void registerReportCommand(CLI::App& app) {
  auto options = std::make_shared<ReportOptions>();
  auto* command = app.add_subcommand(
      "report", "Write the gait report: one self-contained HTML page (and an A4 PDF with --pdf) "
                "with the walk's spatiotemporal parameters, Movement Analysis Profile, "
                "kinematics against normal, singularities and checks (needs an X display)");
  addConfigOptions(*command, options->config);
  command->add_option("--out", options->out, "Output REPORT.html")->type_name("FILE");
  command->add_option("--pdf", options->pdf, "Also print the page to REPORT.pdf (A4, Chromium)")
      ->type_name("FILE");
  addReferenceOption(*command, options->reference);
  command
      ->add_option("--atlas", options->atlas,
                   "Add the heat map of this atlas folder (made by gaitscope atlas) with the "
                   "walk marked")
      ->type_name("DIR");
  // Every command replaces an existing file (only a folder needs --force, and report writes
  // none): --force is accepted so that a script may pass it, and changes nothing.
  command->add_flag("--force", options->force,
                    "Accepted and ignored: existing REPORT.html and REPORT.pdf files are "
                    "replaced (as by every command; only folders need --force)");
  command->add_flag("--quiet", options->quiet, "No progress line and no summary on stderr");
  command->callback([options] { runReport(*options); });
}

} // namespace gaitscope::app
