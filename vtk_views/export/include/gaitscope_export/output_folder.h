#pragma once
/// @file output_folder.h
/// The atomic output folder of `gaitscope export`, for other writers of result folders
/// (the parameter atlas): everything is written into a hidden temporary folder beside the
/// target and renamed into place at the end; on any error, nothing is left behind.

#include <filesystem>
#include <memory>
#include <string>

namespace gaitscope::views {

namespace exporting {
class StagingFolder;
}

class OutputFolder {
public:
  /// Checks the target and creates the temporary folder. Throws ExportTargetError (the target
  /// exists without `replace`, is not a folder, its parent is missing) or ExportWriteError.
  OutputFolder(const std::filesystem::path& target, bool replace);
  /// Removes the temporary folder unless commit() succeeded.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// The temporary folder to write into.
  const std::filesystem::path& path() const;
  /// The final folder.
  const std::filesystem::path& target() const;
  /// Renames the temporary folder to the target (replacing an old one when allowed).
  /// Returns a warning when a replaced folder could not be deleted, else "".
  std::string commit();

private:
  std::unique_ptr<exporting::StagingFolder> staging_;
};

} // namespace gaitscope::views
