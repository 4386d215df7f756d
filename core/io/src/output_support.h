#pragma once
// Helpers shared by the output files and folders (output_target.h): names in messages, the
// folder a name lives in, symbolic links followed by hand (so the final name is known).

#include <filesystem>
#include <optional>
#include <string>

namespace gaitscope::io::output {

/// 'name', as every message quotes paths.
std::string quoted(const std::filesystem::path& path);

/// The folder `path` is in ("." for a bare name).
std::filesystem::path folderOf(const std::filesystem::path& path);

/// Why the folder `folder` cannot hold a new entry, when it is missing or not a folder
/// ("the folder 'a/b' does not exist", "'a' is not a folder"); nullopt when it is a folder.
std::optional<std::string> folderProblem(const std::filesystem::path& folder);

/// Where the symbolic link `link` points (relative targets joined to its folder); nullopt
/// when it cannot be read.
std::optional<std::filesystem::path> linkTarget(const std::filesystem::path& link);

/// `path` with its last component's symbolic links followed (up to 40), or nullopt on a
/// loop. The result may not exist (a dangling link names the file to create).
std::optional<std::filesystem::path> followLinks(const std::filesystem::path& path);

/// The mode a new file gets from a plain creat(0666) under the current umask.
unsigned newFileMode();

/// "<what>: <strerror(error)>".
std::string withReason(const std::string& what, int error);

} // namespace gaitscope::io::output
