#include "atlas_input.h"

#include <filesystem>
#include <system_error>

#include "gaitscope_atlas/atlas.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

namespace gaitscope::app {

std::string atlasFlagMessage(const AtlasUsageError& error) {
  switch (error.input()) {
  case AtlasUsageError::Input::Sweep:
    return error.message("--sweep");
  case AtlasUsageError::Input::Metric:
    return error.message("--metric");
  case AtlasUsageError::Input::Slice:
    return error.message("--slice");
  case AtlasUsageError::Input::Folder:
    return error.message("--atlas");
  case AtlasUsageError::Input::Grid:
    break;
  }
  return error.message("");
}

AtlasInput readAtlasInput(const std::string& folder, const std::optional<std::string>& metric,
                          const std::vector<std::string>& slices) {
  // The library names what is wrong with the folder; the command line adds how to make one.
  namespace fs = std::filesystem;
  const fs::path path(folder);
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  const std::string source = "--atlas '" + folder + "'";
  if (fs::is_regular_file(status))
    throw FlagError(
        source +
        ": is a file, not an atlas folder (give the folder that gaitscope atlas ... --out DIR "
        "made" +
        (path.filename() == "atlas.vti" || path.filename() == "atlas.pvti" ||
                 path.filename() == "atlas.pvd"
             ? ": " + (path.has_parent_path() ? path.parent_path().string() : std::string("."))
             : std::string()) +
        ")");
  if (fs::exists(status) && !fs::is_directory(status))
    throw FlagError(source + ": is not a folder (an atlas is the folder that gaitscope atlas ... "
                             "--out DIR made)");
  if (!fs::is_directory(status))
    throw FlagError(source + ": no such folder (make one with gaitscope atlas ... --out " + folder +
                    ")");
  try {
    AtlasInput input;
    input.table = std::make_shared<const AtlasTable>(views::readAtlas(folder));
    input.metric = metric.value_or(std::string(kDefaultAtlasMetric));
    findAtlasMetric(*input.table, input.metric);
    applyAtlasSlices(input.table->grid, slices, {});
    input.slices = slices;
    return input;
  } catch (const AtlasUsageError& e) {
    throw FlagError(atlasFlagMessage(e));
  }
}

AtlasSlice AtlasInput::sliceFor(const GaitParameters& marked) const {
  return applyAtlasSlices(table->grid, slices, atlasSliceOf(table->grid, marked));
}

GaitParameters markedParameters(const ConfigOptions& config, const AtlasTable& table) {
  return sweep::markedParameters(
      table, hasConfiguration(config) ? std::optional(loadParameters(config)) : std::nullopt);
}

} // namespace gaitscope::app
