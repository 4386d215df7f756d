#pragma once
/// @file data_paths.h
/// Where the shipped data (data/: normative/, presets/) is found at run time: a folder named
/// by GAITSCOPE_DATA_DIR, the installation the program runs from (set by the program, see
/// setInstalledDataDirectory()), the installed prefix (<prefix>/share/gaitscope, compiled in
/// at configure time), the source tree (a build that is not installed).

#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "gaitscope/analysis/normative.h"

namespace gaitscope::io {

/// File name of the shipped normative data inside the normative data folder.
inline constexpr std::string_view kNormativeDataFileName = "schwartz2008-sagittal.csv";

/// The data folders looked in, in order: `$GAITSCOPE_DATA_DIR` when that variable is set;
/// the folder given to setInstalledDataDirectory(), if any; the `<prefix>/share/gaitscope`
/// of the prefix configured at build time; the source tree's `data/`. A folder is listed once.
std::vector<std::filesystem::path> dataDirectoryCandidates();

/// The data folder of an installation whose executable is `executable`: `<prefix>/share/
/// gaitscope` for `<prefix>/bin/<name>` (bin and share as configured, relative to the
/// prefix). nullopt when the executable is not in such a bin folder (a build tree's
/// `app/gaitscope`) or the layout has absolute folders. Only computes the path.
std::optional<std::filesystem::path>
installedDataDirectoryOf(const std::filesystem::path& executable);
/// Looks in `directory` after `$GAITSCOPE_DATA_DIR` and before the configured prefix, so an
/// installed tree finds its own data wherever it was installed (`cmake --install --prefix`)
/// or moved. The gaitscope executable passes installedDataDirectoryOf(itself); a program
/// built against the installed package may pass its `gaitscope_DATA_DIR`. An empty path
/// forgets it. Call it before any thread reads the data.
void setInstalledDataDirectory(const std::filesystem::path& directory);

/// Where the normative data folder is looked for: `normative/` in each data folder.
std::vector<std::filesystem::path> normativeDataDirectoryCandidates();
/// The first candidate folder that holds kNormativeDataFileName, or nullopt.
std::optional<std::filesystem::path> findNormativeDataDirectory();
/// Loads the shipped data from findNormativeDataDirectory(). Throws
/// analysis::NormativeDataError naming every place it looked when none has the file.
analysis::NormativeReference loadDefaultNormativeReference();

} // namespace gaitscope::io
