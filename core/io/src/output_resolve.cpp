// Where an output name leads (output_target.h): resolveOutput and the shared helpers.
#include <limits.h>
#include <linux/magic.h> // PROC_SUPER_MAGIC
#include <sys/stat.h>
#include <sys/vfs.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <vector>

#include "gaitscope/io/output_target.h"
#include "output_support.h"

namespace fs = std::filesystem;

namespace gaitscope::io {
namespace output {

std::string quoted(const fs::path& path) {
  std::string text(1, '\'');
  text += path.string();
  text += '\'';
  return text;
}

fs::path folderOf(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

std::optional<std::string> folderProblem(const fs::path& folder) {
  struct stat status {};
  if (::stat(folder.c_str(), &status) == 0) {
    if (S_ISDIR(status.st_mode))
      return std::nullopt;
    return quoted(folder) + " is not a folder";
  }
  // Name the first ancestor that exists but is not a folder, if that is the reason.
  if (errno == ENOTDIR)
    for (fs::path above = folder.parent_path(); !above.empty() && above != above.root_path();
         above = above.parent_path())
      if (::stat(above.c_str(), &status) == 0 && !S_ISDIR(status.st_mode))
        return quoted(above) + " is not a folder";
  return "the folder " + quoted(folder) + " does not exist";
}

std::optional<fs::path> linkTarget(const fs::path& link) {
  std::vector<char> text(PATH_MAX);
  const ssize_t length = ::readlink(link.c_str(), text.data(), text.size());
  if (length < 0 || static_cast<std::size_t>(length) >= text.size())
    return std::nullopt;
  const fs::path target(std::string(text.data(), static_cast<std::size_t>(length)));
  return target.is_absolute() ? target : folderOf(link) / target;
}

std::optional<fs::path> followLinks(const fs::path& path) {
  fs::path current = path;
  for (int hop = 0; hop < 40; ++hop) {
    struct stat status {};
    if (::lstat(current.c_str(), &status) != 0 || !S_ISLNK(status.st_mode))
      return current;
    const auto next = linkTarget(current);
    if (!next)
      return current;
    current = *next;
  }
  return std::nullopt;
}

unsigned newFileMode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666U & ~static_cast<unsigned>(mask);
}

std::string withReason(const std::string& what, int error) {
  return what + ": " + std::strerror(error);
}

} // namespace output

namespace {

using output::quoted;

/// N for the names of an open descriptor: /dev/stdout (1), /dev/stderr (2), /dev/fd/N,
/// /proc/self/fd/N. Writing to the descriptor keeps its offset and flags (a `>>` stays an
/// append); opening the name anew would not.
std::optional<int> descriptorOf(const fs::path& path) {
  const std::string text = path.lexically_normal().string();
  if (text == "/dev/stdout")
    return 1;
  if (text == "/dev/stderr")
    return 2;
  for (const std::string prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    if (text.size() > prefix.size() && text.compare(0, prefix.size(), prefix) == 0) {
      int descriptor = -1;
      const char* first = text.data() + prefix.size();
      const char* last = text.data() + text.size();
      const auto [end, error] = std::from_chars(first, last, descriptor);
      if (error == std::errc() && end == last)
        return descriptor;
    }
  }
  return std::nullopt;
}

/// True when `path` lies on procfs, whose links name open files rather than paths.
bool onProcfs(const fs::path& path) {
  struct statfs info {};
  return ::statfs(output::folderOf(path).c_str(), &info) == 0 && info.f_type == PROC_SUPER_MAGIC;
}

} // namespace

ResolvedOutput resolveOutput(const fs::path& name) {
  if (name.empty())
    throw OutputTargetError("the file name is empty");
  if (!name.has_filename())
    throw OutputTargetError(quoted(name) + ": ends in '/', expected a file name");
  fs::path current = name;
  for (int hop = 0; hop < 40; ++hop) {
    if (const auto descriptor = descriptorOf(current))
      return {ResolvedOutput::Kind::Direct, current, *descriptor};
    struct stat status {};
    if (::lstat(current.c_str(), &status) != 0) {
      const int error = errno;
      if (error == ENOENT || error == ENOTDIR) {
        if (const auto problem = output::folderProblem(output::folderOf(current)))
          throw OutputTargetError(quoted(name) + ": " + *problem);
        return {ResolvedOutput::Kind::Replace, current, -1}; // a new file
      }
      throw OutputWriteError(output::withReason(quoted(name) + ": cannot look it up", error));
    }
    if (S_ISLNK(status.st_mode)) {
      if (onProcfs(current)) // e.g. /proc/1234/fd/1: opening it reaches that open file
        return {ResolvedOutput::Kind::Direct, current, -1};
      const auto next = output::linkTarget(current);
      if (!next) {
        const int code = errno;
        throw OutputWriteError(output::withReason(quoted(name) + ": cannot read the link", code));
      }
      current = *next;
      continue;
    }
    if (S_ISREG(status.st_mode))
      return {ResolvedOutput::Kind::Replace, current, -1};
    if (S_ISDIR(status.st_mode))
      throw OutputTargetError(quoted(name) + ": is a folder, expected a file name");
    return {ResolvedOutput::Kind::Direct, current, -1}; // device, FIFO, socket
  }
  throw OutputTargetError(quoted(name) + ": too many levels of symbolic links");
}

} // namespace gaitscope::io
