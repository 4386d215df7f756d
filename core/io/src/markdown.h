#pragma once
// Private to io: text for a Markdown table cell.

#include <string>
#include <string_view>

namespace gaitscope::io::detail {

/// `text` with every '|' escaped, so it stays inside one cell.
inline std::string markdownCell(std::string_view text) {
  std::string cell;
  for (char c : text) {
    if (c == '|')
      cell += '\\';
    cell += c;
  }
  return cell;
}

} // namespace gaitscope::io::detail
