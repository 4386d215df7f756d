#include "atlas_input.h"

#include "gaitscope_atlas/atlas.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

namespace gaitscope::app {

AtlasInput readAtlasInput(const std::string& folder, const std::optional<std::string>& metric,
                          const std::vector<std::string>& slices) {
  try {
    AtlasInput input;
    input.table = std::make_shared<const AtlasTable>(views::readAtlas(folder));
    input.metric = metric.value_or(std::string(kDefaultAtlasMetric));
    findAtlasMetric(*input.table, input.metric);
    applyAtlasSlices(input.table->grid, slices, {});
    input.slices = slices;
    return input;
  } catch (const AtlasUsageError& e) {
    throw FlagError(e.what());
  }
}

AtlasSlice AtlasInput::sliceFor(const GaitParameters& marked) const {
  return applyAtlasSlices(table->grid, slices, atlasSliceOf(table->grid, marked));
}

GaitParameters markedParameters(const ConfigOptions& config, const AtlasTable& table) {
  return hasConfiguration(config) ? loadParameters(config) : table.grid.base();
}

} // namespace gaitscope::app
