// Writes an export folder with the installed gaitscope::export library (VTK's writers) and
// checks what it wrote: one skeleton file per frame of the walk. Argument: the folder.
#include <filesystem>
#include <iostream>
#include <string>

#include "gaitscope/io/config.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope_export/export.h"

namespace gs = gaitscope;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: export_consumer FOLDER\n";
    return 2;
  }
  const std::filesystem::path folder = argv[1];
  gs::io::setInstalledDataDirectory(GAITSCOPE_PACKAGE_DATA_DIR);
  const gs::solver::GaitModel model =
      gs::io::loadModelFromText(std::nullopt, "(defaults)", {"cycles=1"});
  const gs::views::ExportSummary summary = gs::views::exportWalk(model, folder);

  int written = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder / "frames"))
    written += entry.path().extension() == ".vtp" ? 1 : 0;
  std::cout << "export_consumer: " << summary.frames << " frames, " << written
            << " skeleton files in " << folder.string() << "\n";
  const int expected = gs::solver::expectedFrameCount(model);
  if (summary.frames != expected || written != expected || summary.timeSteps != expected ||
      !std::filesystem::is_regular_file(folder / "gait.pvd")) {
    std::cerr << "export_consumer: expected " << expected << " frames, .vtp files and gait.pvd\n";
    return 1;
  }
  return 0;
}
