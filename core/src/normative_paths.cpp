// Where the shipped normative data is found at run time.
#include <cstdlib>
#include <system_error>

#include "gaitscope/normative.h"

#ifndef GAITSCOPE_SOURCE_DATA_DIR
#error "GAITSCOPE_SOURCE_DATA_DIR must name the source tree's data/ directory"
#endif

namespace gaitscope {

std::vector<std::filesystem::path> normativeDataDirectoryCandidates() {
  std::vector<std::filesystem::path> candidates;
  if (const char* dataDir = std::getenv("GAITSCOPE_DATA_DIR"); dataDir && *dataDir) {
    candidates.push_back(std::filesystem::path(dataDir) / "normative");
  }
  // An installed tree: <prefix>/bin/gaitscope next to <prefix>/share/gaitscope/normative.
  std::error_code error;
  const auto executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    candidates.push_back(executable.parent_path().parent_path() / "share" / "gaitscope" /
                         "normative");
  }
  candidates.push_back(std::filesystem::path(GAITSCOPE_SOURCE_DATA_DIR) / "normative");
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

} // namespace gaitscope
