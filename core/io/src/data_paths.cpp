// Where the shipped normative data is found at run time.
#include <cstdlib>
#include <system_error>

#include "gaitscope/io/data_paths.h"

using namespace gaitscope::analysis;

#if !defined(GAITSCOPE_SOURCE_DATA_DIR) || !defined(GAITSCOPE_INSTALL_DATA_DIR)
#error "GAITSCOPE_SOURCE_DATA_DIR and GAITSCOPE_INSTALL_DATA_DIR must name the data folders"
#endif

namespace gaitscope::io {

std::vector<std::filesystem::path> dataDirectoryCandidates() {
  std::vector<std::filesystem::path> candidates;
  if (const char* dataDir = std::getenv("GAITSCOPE_DATA_DIR"); dataDir && *dataDir) {
    candidates.emplace_back(dataDir);
  }
  candidates.emplace_back(GAITSCOPE_INSTALL_DATA_DIR);
  candidates.emplace_back(GAITSCOPE_SOURCE_DATA_DIR);
  return candidates;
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
