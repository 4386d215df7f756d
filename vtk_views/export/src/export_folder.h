#pragma once
// Atomic creation of an export folder: everything is written into a hidden staging folder
// beside the target (same parent, so the final rename cannot cross file systems) and
// renamed into place at the end; on any error the staging folder is removed.

#include <filesystem>
#include <string>

namespace gaitscope::views::exporting {

class StagingFolder {
public:
  /// Checks the target (throws ExportTargetError: exists without `replace`, not a folder,
  /// missing parent) and creates `<parent>/.<name>.tmp-XXXXXX` (ExportWriteError on failure).
  StagingFolder(const std::filesystem::path& target, bool replace);
  /// Removes the staging folder unless commit() succeeded.
  ~StagingFolder();
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  const std::filesystem::path& path() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }

  /// Moves the staging folder to the target. With `replace`, an existing target is first
  /// renamed away, then deleted once the new folder is in place (restored if the move
  /// fails). Returns a warning when the old folder could not be deleted, else "".
  std::string commit();

private:
  void checkTarget() const;
  std::filesystem::path target_;
  std::filesystem::path parent_;
  std::filesystem::path staging_;
  bool replace_;
  bool committed_ = false;
};

} // namespace gaitscope::views::exporting
