#pragma once
// Words of the command line's messages, shared by every command.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace gaitscope::app {

/// A value as messages quote it: 'value'.
inline std::string quoted(const std::string& text) {
  return "'" + text + "'";
}

/// A count and its noun: "1 PNG file", "3 PNG files".
inline std::string counted(std::size_t count, const std::string& noun) {
  return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

/// The items of a list from the code (keys, classes) joined for a message or help text.
inline std::string joined(const std::vector<std::string>& items, std::string_view separator) {
  std::string text;
  for (const std::string& item : items) {
    if (!text.empty())
      text += separator;
    text += item;
  }
  return text;
}

} // namespace gaitscope::app
