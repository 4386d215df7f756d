#include "export_folder.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <fcntl.h> // AT_FDCWD
#include <stdio.h> // renameat2, RENAME_NOREPLACE (glibc ≥ 2.28)
#include <sys/stat.h>

#include "gaitscope_export/export.h"

namespace fs = std::filesystem;

namespace gaitscope::views::exporting {

namespace {

std::string quoted(const fs::path& path) {
  std::string text(1, '\'');
  text += path.string();
  text += '\'';
  return text;
}

/// mkdtemp on `<parent>/.<name>.<tag>-XXXXXX`.
fs::path makeUniqueFolder(const fs::path& parent, const std::string& name, const char* tag) {
  std::string pattern = (parent / ("." + name + "." + tag + "-XXXXXX")).string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (::mkdtemp(buffer.data()) == nullptr) {
    const int error = errno;
    throw ExportWriteError("cannot create a temporary folder in " + quoted(parent) + ": " +
                           std::strerror(error));
  }
  return fs::path(buffer.data());
}

/// rename(2) that never replaces an existing `to` (a plain rename would silently replace an
/// empty folder that appeared meanwhile). Returns 0 or an errno value.
int renameNoReplace(const fs::path& from, const fs::path& to) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) {
    return 0;
  }
  if (errno != EINVAL && errno != ENOSYS) {
    return errno;
  }
  // File system without RENAME_NOREPLACE: check, then rename (a small race remains).
  std::error_code ignored;
  if (fs::exists(fs::symlink_status(to, ignored))) {
    return EEXIST;
  }
  return ::rename(from.c_str(), to.c_str()) == 0 ? 0 : errno;
}

} // namespace

StagingFolder::StagingFolder(const fs::path& target, bool replace) : replace_(replace) {
  target_ = target.lexically_normal();
  if (target_.has_filename() == false && target_.has_parent_path()) {
    target_ = target_.parent_path(); // "out/" names the folder "out"
  }
  const std::string name = target_.filename().string();
  if (target.empty() || name.empty() || name == "." || name == "..") {
    throw ExportTargetError("--out " + quoted(target) +
                            ": give the name of a new folder to create (e.g. --out walk_export)");
  }
  parent_ = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  checkTarget();
  staging_ = makeUniqueFolder(parent_, name, "tmp");
  // mkdtemp makes the folder 0700; give it the mode a plain mkdir would have.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(staging_.c_str(), 0777 & ~mask);
}

void StagingFolder::checkTarget() const {
  std::error_code error;
  const fs::file_status parentStatus = fs::status(parent_, error);
  if (!fs::is_directory(parentStatus)) {
    throw ExportTargetError("--out " + quoted(target_) + ": the parent folder " + quoted(parent_) +
                            " does not exist (create it first)");
  }
  const fs::file_status targetStatus = fs::symlink_status(target_, error);
  if (!fs::exists(targetStatus)) {
    return;
  }
  if (!fs::is_directory(fs::status(target_, error))) {
    throw ExportTargetError("--out " + quoted(target_) +
                            ": exists and is not a folder; not replacing it (choose another name)");
  }
  if (!replace_) {
    throw ExportTargetError("--out " + quoted(target_) +
                            ": the folder already exists; pass --force to replace it");
  }
}

StagingFolder::~StagingFolder() {
  if (!committed_ && !staging_.empty()) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
}

std::string StagingFolder::commit() {
  checkTarget(); // the target may have appeared while the walk was written
  std::error_code error;
  const bool replacing = fs::exists(fs::symlink_status(target_, error));
  fs::path old;
  if (replacing) {
    // Renaming onto an empty folder replaces it: the unique empty folder becomes the old one.
    old = makeUniqueFolder(parent_, target_.filename().string(), "old");
    if (::rename(target_.c_str(), old.c_str()) != 0) {
      const int code = errno;
      fs::remove_all(old, error);
      throw ExportWriteError("cannot move the existing " + quoted(target_) +
                             " aside: " + std::strerror(code));
    }
  }
  if (const int code = renameNoReplace(staging_, target_); code != 0) {
    if (replacing) {
      ::rename(old.c_str(), target_.c_str());
    }
    throw ExportWriteError("cannot rename " + quoted(staging_) + " to " + quoted(target_) + ": " +
                           std::strerror(code));
  }
  committed_ = true;
  if (replacing) {
    fs::remove_all(old, error);
    if (error) {
      return "the replaced folder was kept as " + quoted(old) + ": " + error.message();
    }
  }
  return {};
}

} // namespace gaitscope::views::exporting
