// OutputFolder (output_target.h): a staging folder beside the target, renamed into place.
#include <fcntl.h> // AT_FDCWD
#include <stdio.h> // renameat2, RENAME_NOREPLACE (glibc >= 2.28)
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <optional>
#include <vector>

#include "gaitscope/io/output_target.h"
#include "gaitscope/io/signal_cleanup.h"
#include "output_support.h"

namespace fs = std::filesystem;

namespace gaitscope::io {

using output::quoted;
using output::withReason;

namespace {

/// mkdtemp on `<parent>/.<name>.<tag>-XXXXXX`.
fs::path makeUniqueFolder(const fs::path& parent, const std::string& name, const char* tag) {
  std::string hidden = "."; // append(): GCC 12 warns falsely (-Wrestrict) on operator+ chains
  hidden.append(name).append(".").append(tag).append("-XXXXXX");
  std::string pattern = (parent / hidden).string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (::mkdtemp(buffer.data()) == nullptr) {
    const int code = errno;
    throw OutputWriteError(
        withReason("cannot create a temporary folder in " + quoted(parent), code));
  }
  return fs::path(buffer.data());
}

/// rename(2) that never replaces an existing `to` (a plain rename would silently replace an
/// empty folder that appeared meanwhile). Returns 0 or an errno value.
int renameNoReplace(const fs::path& from, const fs::path& to) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0)
    return 0;
  if (errno != EINVAL && errno != ENOSYS)
    return errno;
  // A file system without RENAME_NOREPLACE: check, then rename (a small race remains).
  std::error_code ignored;
  if (fs::exists(fs::symlink_status(to, ignored)))
    return EEXIST;
  return ::rename(from.c_str(), to.c_str()) == 0 ? 0 : errno;
}

/// The target as named: "out/" names the folder "out".
fs::path normalisedTarget(const fs::path& target) {
  fs::path normal = target.lexically_normal();
  if (!normal.has_filename() && normal.has_parent_path())
    normal = normal.parent_path();
  const std::string name = normal.filename().string();
  if (target.empty() || name.empty() || name == "." || name == "..")
    throw OutputTargetError(quoted(target) + ": give the name of a folder to create");
  return normal;
}

/// The folder the target names once links are followed, checked against `existing`.
fs::path checkedFolder(const fs::path& target, ExistingFolder existing) {
  const auto resolved = output::followLinks(target);
  if (!resolved)
    throw OutputTargetError(quoted(target) + ": too many levels of symbolic links");
  if (const auto problem = output::folderProblem(output::folderOf(*resolved)))
    throw OutputTargetError(quoted(target) + ": " + *problem + " (create it first)");
  struct stat status {};
  if (::lstat(resolved->c_str(), &status) != 0)
    return *resolved; // a new folder
  if (!S_ISDIR(status.st_mode))
    throw OutputTargetError(quoted(target) +
                            ": exists and is not a folder; not replacing it (choose another name)");
  std::error_code error;
  if (existing == ExistingFolder::Refuse)
    throw OutputTargetError(quoted(target) + ": the folder already exists",
                            OutputTargetError::Remedy::AllowReplacing);
  if (existing == ExistingFolder::ReplaceIfEmpty && !fs::is_empty(*resolved, error))
    throw OutputTargetError(quoted(target) + ": the folder is not empty",
                            OutputTargetError::Remedy::AllowReplacing);
  return *resolved;
}

} // namespace

void checkOutputFolder(const fs::path& target, ExistingFolder existing) {
  checkedFolder(normalisedTarget(target), existing);
}

fs::path resolvedOutputFolder(const fs::path& target) {
  return checkedFolder(normalisedTarget(target), ExistingFolder::Replace);
}

fs::path keptStagingFolder(const fs::path& target) {
  const fs::path resolved = resolvedOutputFolder(target);
  std::string name = "."; // append(): GCC 12 warns falsely (-Wrestrict) on operator+ chains
  name.append(resolved.filename().string()).append(".partial");
  return output::folderOf(resolved) / name;
}

struct OutputFolder::Impl {
  fs::path target;   // as named
  fs::path resolved; // the folder replaced (links followed)
  fs::path staging;
  ExistingFolder existing = ExistingFolder::Refuse;
  bool committed = false;
  bool kept = false; // a resumable job's staging folder: never removed here
  std::optional<SignalCleanup> cleanup;
};

OutputFolder::OutputFolder(const fs::path& target, ExistingFolder existing, Staging staging)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.target = normalisedTarget(target);
  d.existing = existing;
  d.resolved = checkedFolder(d.target, existing);
  if (staging == Staging::Kept) {
    d.kept = true;
    d.staging = keptStagingFolder(d.target);
    if (::mkdir(d.staging.c_str(), 0777) != 0 && errno != EEXIST) {
      const int code = errno;
      throw OutputWriteError(withReason("cannot create " + quoted(d.staging), code));
    }
    return;
  }
  {
    DeferredSignals deferred; // no moment where the staging folder exists unregistered
    d.staging =
        makeUniqueFolder(output::folderOf(d.resolved), d.resolved.filename().string(), "tmp");
    d.cleanup.emplace(d.staging, SignalCleanup::Kind::Folder);
  }
  // mkdtemp makes the folder 0700; give it the mode a plain mkdir would have.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(d.staging.c_str(), 0777 & ~mask);
}

OutputFolder::~OutputFolder() {
  if (!impl_->committed && !impl_->kept && !impl_->staging.empty()) {
    std::error_code ignored;
    fs::remove_all(impl_->staging, ignored);
  }
}

const fs::path& OutputFolder::path() const {
  return impl_->staging;
}

const fs::path& OutputFolder::target() const {
  return impl_->target;
}

std::string OutputFolder::commit() {
  Impl& d = *impl_;
  checkedFolder(d.target, d.existing); // the target may have appeared meanwhile
  // The staged files reach the disk before the rename makes them the output.
  if (const int folder = ::open(d.staging.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
      folder >= 0) {
    const bool synced = ::syncfs(folder) == 0;
    const int error = errno;
    ::close(folder);
    if (!synced)
      throw OutputWriteError(withReason("cannot write " + quoted(d.staging), error));
  }
  std::error_code error;
  const bool replacing = fs::exists(fs::symlink_status(d.resolved, error));
  fs::path old;
  std::optional<SignalCleanup> oldCleanup;
  {
    DeferredSignals deferred; // never stop between moving the old folder aside and back
    if (replacing) {
      // Renaming onto an empty folder replaces it: the unique empty folder becomes the old one.
      old = makeUniqueFolder(output::folderOf(d.resolved), d.resolved.filename().string(), "old");
      if (::rename(d.resolved.c_str(), old.c_str()) != 0) {
        const int code = errno;
        fs::remove_all(old, error);
        throw OutputWriteError(
            withReason("cannot move the existing " + quoted(d.target) + " aside", code));
      }
    }
    if (const int code = renameNoReplace(d.staging, d.resolved); code != 0) {
      if (replacing)
        ::rename(old.c_str(), d.resolved.c_str());
      throw OutputWriteError(
          withReason("cannot rename " + quoted(d.staging) + " to " + quoted(d.resolved), code));
    }
    d.committed = true;
    d.cleanup.reset();
    if (replacing)
      oldCleanup.emplace(old, SignalCleanup::Kind::Folder);
  }
  if (replacing) {
    fs::remove_all(old, error);
    if (error)
      return "the replaced folder was kept as " + quoted(old) + ": " + error.message();
  }
  return {};
}

} // namespace gaitscope::io
