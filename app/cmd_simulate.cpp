// `gaitscope simulate [CONFIG] [--set key=value]... --csv FILE`: the per-frame CSV.
// FILE is written by the output rules (gaitscope_views/output_target.h): a regular file is
// replaced only when the run succeeds, a device, FIFO or standard output (`--csv -`) is
// streamed to as the frames are computed.
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "gaitscope/io/csv.h"
#include "gaitscope/io/output_target.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::io;

namespace gaitscope::app {
namespace {

RuntimeFailure reachLost(const ReachLostError& e, bool replaced) {
  return RuntimeFailure(
      std::string("the walk stopped: ") + e.what() +
      (replaced ? "; no CSV was written" : "; the CSV written so far is incomplete") +
      ". Try a shorter step_length, or run 'gaitscope check' with the same "
      "configuration");
}

void writeCsv(const GaitModel& model, const std::string& path) {
  const bool toStdout = path == "-";
  const std::string flag = toStdout ? "--csv -:" : "--csv";
  if (path.empty())
    throw FlagError("--csv: the file name is empty; use --csv FILE or --csv -");
  int frames = 0;
  bool replaced = true;
  try {
    io::OutputFile csv = toStdout ? io::OutputFile::standardOutput() : io::OutputFile(path);
    replaced = csv.replacesTarget();
    csv.write(csvHeader() + "\n");
    simulateWalk(model, [&](const FrameData& frame) {
      std::string row = csvRow(frame);
      row += '\n';
      csv.write(row);
      ++frames;
    });
    csv.commit();
  } catch (const ReachLostError& e) {
    throw reachLost(e, replaced);
  } catch (...) {
    rethrowOutputError(flag);
  }
  if (!toStdout)
    std::cerr << "gaitscope: wrote " << frames << " frames (" << model.parameters().cycles
              << (model.parameters().cycles == 1 ? " cycle" : " cycles") << ", solver "
              << toString(model.parameters().solver) << ") to " << path << "\n";
}

} // namespace

void registerSimulateCommand(CLI::App& app) {
  struct Options {
    ConfigOptions config;
    std::string csvPath;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "simulate", "Run the walk and write one CSV row per frame (angles in degrees, metres)");
  addConfigOptions(*command, options->config);
  command
      ->add_option("--csv", options->csvPath,
                   "Output CSV file, replaced only when the run succeeds; '-' streams it to "
                   "standard output")
      ->type_name("FILE")
      ->required();
  command->callback([options] {
    const GaitModel model = loadModel(options->config);
    writeCsv(model, options->csvPath);
  });
}

} // namespace gaitscope::app
