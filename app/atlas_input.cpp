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

UsageError atlasFlagError(const AtlasUsageError& error) {
  switch (error.input()) {
  case AtlasUsageError::Input::Sweep:
    return UsageError(error.message("--sweep"));
  case AtlasUsageError::Input::Metric:
    return UsageError(error.message("--metric"));
  case AtlasUsageError::Input::Slice:
    return UsageError(error.message("--slice"));
  case AtlasUsageError::Input::Folder:
    return UsageError(error.message("--atlas"));
  case AtlasUsageError::Input::Grid:
    break;
  }
  return UsageError(error.message(""));
}

AtlasInput readAtlasInput(const std::string& folder, const std::optional<std::string>& metric,
                          const std::optional<std::string>& slice) {
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error))
    throw UsageError("--atlas '" + folder + "': no such folder (make one with gaitscope atlas " +
                     "... --out " + folder + ")");
  try {
    AtlasInput input;
    input.table = std::make_shared<const AtlasTable>(views::readAtlas(folder));
    input.metric = metric.value_or(std::string(kDefaultAtlasMetric));
    findAtlasMetric(*input.table, input.metric);
    if (slice)
      input.slice = parseAtlasSlice(input.table->grid, *slice);
    return input;
  } catch (const AtlasUsageError& e) {
    throw atlasFlagError(e);
  }
}

GaitParameters markedParameters(const ConfigOptions& config, const AtlasTable& table) {
  return sweep::markedParameters(
      table, hasConfiguration(config) ? std::optional(loadParameters(config)) : std::nullopt);
}

} // namespace gaitscope::app
