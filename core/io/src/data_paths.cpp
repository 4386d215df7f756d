// Where the shipped normative data is found at run time.
#include <algorithm>
#include <cstdlib>
#include <system_error>

#include "gaitscope/io/data_paths.h"

using namespace gaitscope::analysis;

#if !defined(GAITSCOPE_SOURCE_DATA_DIR) || !defined(GAITSCOPE_INSTALL_DATA_DIR) ||                 \
    !defined(GAITSCOPE_INSTALL_BINDIR) || !defined(GAITSCOPE_INSTALL_DATA_SUBDIR)
#error "the data folders and the install layout must be defined (core/io/CMakeLists.txt)"
#endif

namespace gaitscope::io {
namespace {

/// The folder setInstalledDataDirectory() named (empty: none).
std::filesystem::path& installedDataDirectory() {
  static std::filesystem::path directory;
  return directory;
}

/// `folder` in its lexically normal form without a trailing separator ("a/b/./" -> "a/b").
std::filesystem::path withoutTrailingSeparator(const std::filesystem::path& folder) {
  const std::filesystem::path normal = folder.lexically_normal();
  return normal.has_filename() || normal == normal.root_path() ? normal : normal.parent_path();
}

} // namespace

std::vector<std::filesystem::path> dataDirectoryCandidates() {
  std::vector<std::filesystem::path> candidates;
  // The installed folder is often the configured prefix's: list each place once.
  const auto add = [&candidates](const std::filesystem::path& folder) {
    const auto same = [&folder](const std::filesystem::path& listed) {
      return withoutTrailingSeparator(listed) == withoutTrailingSeparator(folder);
    };
    if (std::none_of(candidates.begin(), candidates.end(), same))
      candidates.push_back(folder);
  };
  if (const char* dataDir = std::getenv("GAITSCOPE_DATA_DIR"); dataDir && *dataDir) {
    candidates.emplace_back(dataDir);
  }
  if (!installedDataDirectory().empty())
    add(installedDataDirectory());
  add(GAITSCOPE_INSTALL_DATA_DIR);
  add(GAITSCOPE_SOURCE_DATA_DIR);
  return candidates;
}

std::optional<std::filesystem::path>
installedDataDirectoryOf(const std::filesystem::path& executable) {
  const std::filesystem::path bin =
      std::filesystem::path(GAITSCOPE_INSTALL_BINDIR).lexically_normal();
  const std::filesystem::path data(GAITSCOPE_INSTALL_DATA_SUBDIR);
  if (bin.is_absolute() || data.is_absolute() || bin.empty())
    return std::nullopt;
  // The executable's folder must end in the bin folder's parts; what is before is the prefix.
  std::filesystem::path prefix = executable.lexically_normal().parent_path();
  std::vector<std::filesystem::path> binParts(bin.begin(), bin.end());
  if (!binParts.empty() && binParts.back().empty())
    binParts.pop_back(); // "bin/" ends in an empty part
  for (auto part = binParts.rbegin(); part != binParts.rend(); ++part) {
    if (prefix.filename() != *part)
      return std::nullopt;
    prefix = prefix.parent_path();
  }
  return prefix / data;
}

void setInstalledDataDirectory(const std::filesystem::path& directory) {
  installedDataDirectory() = directory;
}

std::vector<std::filesystem::path> normativeDataDirectoryCandidates() {
  std::vector<std::filesystem::path> candidates;
  for (const auto& folder : dataDirectoryCandidates())
    candidates.push_back(folder / "normative");
  return candidates;
}

std::optional<std::filesystem::path> findNormativeDataDirectory() {
  for (const auto& directory : normativeDataDirectoryCandidates()) {
    std::error_code error;
    if (std::filesystem::is_regular_file(directory / kNormativeDataFileName, error)) {
      return directory;
    }
  }
  return std::nullopt;
}

NormativeReference loadDefaultNormativeReference() {
  if (const auto directory = findNormativeDataDirectory()) {
    return loadNormativeReference(*directory / kNormativeDataFileName);
  }
  std::string looked;
  for (const auto& directory : normativeDataDirectoryCandidates()) {
    looked += (looked.empty() ? "" : ", ") + directory.string();
  }
  throw NormativeDataError(std::string(kNormativeDataFileName), 0,
                           "normative data not found (looked in: " + looked +
                               "; set GAITSCOPE_DATA_DIR to the directory holding normative/)");
}

} // namespace gaitscope::io
