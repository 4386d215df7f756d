#pragma once
// Words of the command line's messages, shared by every command.

#include <cstddef>
#include <string>

namespace gaitscope::app {

/// A value as messages quote it: 'value'.
inline std::string quoted(const std::string& text) {
  return "'" + text + "'";
}

/// A count and its noun: "1 PNG file", "3 PNG files".
inline std::string counted(std::size_t count, const std::string& noun) {
  return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

} // namespace gaitscope::app
