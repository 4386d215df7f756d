#pragma once
// The small text files of an export: the ParaView script and the README.

#include <filesystem>
#include <string>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/gait_model.h"

namespace gaitscope::views::exporting {

/// open_in_paraview.py (ParaView 5.11 Python; see docs/export.md for how to run it).
void writeParaViewScript(const std::filesystem::path& path);

/// README.txt: what each file is, units and conventions, for this model and frame count
/// (`every`: the .pvd holds every every-th frame), then `gaitEvents` (the events and scores
/// of the walk, see export_realism.h).
void writeReadme(const std::filesystem::path& path, const solver::GaitModel& model, int frames,
                 int every, bool ascii, const std::string& gaitEvents);

} // namespace gaitscope::views::exporting
