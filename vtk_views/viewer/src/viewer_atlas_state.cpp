// The viewer's atlas: a cell under the cursor, and a click that walks with its parameters.
#include <algorithm>
#include <string>

#include "gaitscope/solver/walk.h"
#include "gaitscope_viewer/viewer_state.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::views {

void ViewerState::attachAtlas(std::shared_ptr<const AtlasTable> atlas, std::string_view metric) {
  atlasMetric_ = findAtlasMetric(*atlas, metric);
  atlas_ = std::move(atlas);
}

bool ViewerState::loadAtlasCell(std::int64_t cell) {
  if (!atlas_ || cell < 0 || cell >= atlas_->grid.cellCount())
    return false;
  std::string where;
  const auto indices = atlas_->grid.indicesOf(cell);
  for (std::size_t a = 0; a < atlas_->grid.axes().size(); ++a)
    where += (a ? ", " : "") + atlas_->grid.axes()[a].key + " = " +
             formatAtlasNumber(atlas_->grid.axes()[a].value(indices[a]));
  const std::string& problem = atlas_->texts[static_cast<std::size_t>(cell)].problem;
  if (!atlas_->feasible(cell)) {
    setMessage("atlas cell " + where + " is infeasible, the walk is unchanged: " + problem, true);
    return false;
  }
  try {
    // The cell's parameters, walked as long as the walk it replaces (endless stays endless;
    // --cycles N stays N cycles) unless the atlas sweeps cycles itself.
    GaitParameters parameters = atlas_->grid.parametersOf(cell);
    const bool cyclesSwept =
        std::any_of(atlas_->grid.axes().begin(), atlas_->grid.axes().end(),
                    [](const SweepAxis& axis) { return axis.key == "cycles"; });
    WalkLength length = timeline_->length();
    if (cyclesSwept)
      length = WalkLength::ConfiguredCycles;
    else if (length == WalkLength::ConfiguredCycles)
      parameters.cycles = model().parameters().cycles;
    const GaitModel model(parameters);
    timeline_ = std::make_unique<WalkTimeline>(model, length);
  } catch (const ParameterError& e) {
    setMessage("atlas cell " + where + " is rejected, the walk is unchanged: " + e.what(), true);
    return false;
  } catch (const ReachLostError& e) {
    setMessage("atlas cell " + where + ": the walk stops (" + e.what() + "); the walk is unchanged",
               true);
    return false;
  }
  frame_ = 0;
  playing_ = true;
  pendingSeconds_ = 0.0;
  replaceWalk();
  setMessage("atlas cell " + where + ": walk restarted with these parameters (" + lengthText() +
             ")");
  return true;
}

void ViewerState::selectAtlasCell(std::int64_t cell) {
  selection_ = {};
  selection_.kind = ViewerSelection::Kind::AtlasCell;
  selection_.atlasCell = cell;
}

} // namespace gaitscope::views
