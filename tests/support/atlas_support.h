#pragma once
// Atlases computed in process, as `gaitscope atlas` would, for the view and viewer tests
// (header only, core only).
#include <string>
#include <vector>

#include "gaitscope/atlas_cell.h"
#include "gaitscope/atlas_table.h"

namespace gaitscope::testing {

/// An atlas computed in process (as `gaitscope atlas` would) for the atlas view's tests.
inline AtlasTable computeAtlas(const GaitParameters& base, const std::vector<std::string>& sweeps) {
  AtlasTable table{AtlasGrid(base, parseSweeps(sweeps)), {}, {}, {}};
  table.columns.assign(atlasValueColumns().begin(), atlasValueColumns().end());
  std::vector<double> values(table.columns.size());
  for (std::int64_t cell = 0; cell < table.grid.cellCount(); ++cell) {
    table.texts.push_back(evaluateAtlasCell(table.grid.parametersOf(cell), values));
    table.values.insert(table.values.end(), values.begin(), values.end());
  }
  return table;
}

/// The paper solver over step length and lean: infeasible cells, walks that stop, walks
/// that slip (one cycle each, 13 x 9 cells).
inline const AtlasTable& paperAtlas() {
  static const AtlasTable table = [] {
    GaitParameters base;
    base.solver = SolverMode::Paper;
    base.cycles = 1;
    return computeAtlas(base, {"step_length=0.5:0.8:13", "lean.c2=-1200:-400:9"});
  }();
  return table;
}

} // namespace gaitscope::testing
