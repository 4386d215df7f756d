#pragma once
/// @file paraview_script.h
/// What every generated open_in_paraview.py (the export's and the atlas's) shares.

#include <string>
#include <string_view>
#include <vector>

namespace gaitscope::io {

/// The Python (ParaView 5.11, paraview.simple) each open_in_paraview.py starts its code
/// with: the imports, `HERE` (the script's own folder, where its files are) and
/// `option(name)` (the value after a command-line flag, or None). Ends in a blank line.
std::string_view paraviewScriptPrelude();

/// `text` as a Python string literal: in double quotes, `\` and `"` escaped.
std::string pythonString(std::string_view text);

/// `items` as a Python list literal, each written by `format` (an item → its Python text).
template <typename Item, typename Format>
std::string pythonList(const std::vector<Item>& items, Format format) {
  std::string list;
  for (const Item& item : items)
    list += (list.empty() ? "" : ", ") + format(item);
  return "[" + list + "]";
}

} // namespace gaitscope::io
