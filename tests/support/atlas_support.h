#pragma once
// Atlases computed in process, as `gaitscope atlas` would, for the view and viewer tests
// (header only, core only).
#include <string>
#include <vector>

#include "gaitscope/sweep/atlas_cell.h"
#include "gaitscope/sweep/atlas_table.h"

namespace gaitscope::testing {

/// An atlas computed in process (as `gaitscope atlas` would) for the atlas view's tests.
inline sweep::AtlasTable computeAtlas(const params::GaitParameters& base,
                                      const std::vector<std::string>& sweeps) {
  sweep::AtlasTable table{sweep::AtlasGrid(base, sweep::parseSweeps(sweeps)), {}, {}, {}};
  table.columns.assign(sweep::atlasValueColumns().begin(), sweep::atlasValueColumns().end());
  std::vector<double> values(table.columns.size());
  for (std::int64_t cell = 0; cell < table.grid.cellCount(); ++cell) {
    table.texts.push_back(sweep::evaluateAtlasCell(table.grid.parametersOf(cell), values));
    table.values.insert(table.values.end(), values.begin(), values.end());
  }
  return table;
}

/// The paper solver over step length and lean: infeasible cells, walks that stop, walks
/// that slip (one cycle each, 13 x 9 cells).
inline const sweep::AtlasTable& paperAtlas() {
  static const sweep::AtlasTable table = [] {
    params::GaitParameters base;
    base.solver = params::SolverMode::Paper;
    base.cycles = 1;
    return computeAtlas(base, {"step_length=0.5:0.8:13", "lean.c2=-1200:-400:9"});
  }();
  return table;
}

} // namespace gaitscope::testing
