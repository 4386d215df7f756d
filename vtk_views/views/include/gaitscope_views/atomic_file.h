#pragma once
/// @file atomic_file.h
/// Output files that either appear whole or not at all: written under a hidden temporary
/// name beside the target, renamed onto it at the end.

#include <filesystem>
#include <functional>
#include <string>

namespace gaitscope::views {

/// A hidden sibling name for temporary output, unique to this process, ending in `suffix`
/// (writers that pick their format from the name need the real extension).
std::filesystem::path temporaryBeside(const std::filesystem::path& target,
                                      const std::string& suffix);

/// Calls `write` with a temporary path beside `target`, then renames it onto `target`. If
/// `write` throws or the rename fails, the temporary is removed, `target` is left as it was
/// and the exception propagates (std::runtime_error naming the target for a failed rename).
void writeAtomically(const std::filesystem::path& target, const std::string& suffix,
                     const std::function<void(const std::filesystem::path& temporary)>& write);

} // namespace gaitscope::views
