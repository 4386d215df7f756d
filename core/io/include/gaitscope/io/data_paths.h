#pragma once
/// @file data_paths.h
/// Where the shipped data (data/: normative/, presets/) is found at run time: a folder named
/// by GAITSCOPE_DATA_DIR, the installed prefix (<prefix>/share/gaitscope, compiled in at
/// configure time), the source tree (a build that is not installed).

#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "gaitscope/analysis/normative.h"

namespace gaitscope::io {

/// File name of the shipped normative data inside the normative data folder.
inline constexpr std::string_view kNormativeDataFileName = "schwartz2008-sagittal.csv";

/// The data folders looked in, in order: `$GAITSCOPE_DATA_DIR` when that variable is set;
/// the installed `<prefix>/share/gaitscope`; the source tree's `data/`.
std::vector<std::filesystem::path> dataDirectoryCandidates();

/// Where the normative data folder is looked for: `normative/` in each data folder.
std::vector<std::filesystem::path> normativeDataDirectoryCandidates();
/// The first candidate folder that holds kNormativeDataFileName, or nullopt.
std::optional<std::filesystem::path> findNormativeDataDirectory();
/// Loads the shipped data from findNormativeDataDirectory(). Throws
/// analysis::NormativeDataError naming every place it looked when none has the file.
analysis::NormativeReference loadDefaultNormativeReference();

} // namespace gaitscope::io
