#pragma once
/// @file paraview_script.h
/// What every generated open_in_paraview.py (the export's and the atlas's) shares.

#include <string_view>

namespace gaitscope::io {

/// The Python (ParaView 5.11, paraview.simple) each open_in_paraview.py starts its code
/// with: the imports, `HERE` (the script's own folder, where its files are) and
/// `option(name)` (the value after a command-line flag, or None). Ends in a blank line.
std::string_view paraviewScriptPrelude();

} // namespace gaitscope::io
