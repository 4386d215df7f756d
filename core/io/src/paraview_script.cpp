#include "gaitscope/io/paraview_script.h"

namespace gaitscope::io {

std::string_view paraviewScriptPrelude() {
  return R"PY(import os
import sys

import paraview
from paraview.simple import *  # noqa: F401,F403 (ParaView's scripting API)

HERE = os.path.dirname(os.path.abspath(__file__))


def option(name):
    """Value following `name` on the command line, or None."""
    argv = getattr(sys, "argv", None) or []
    if name in argv:
        position = argv.index(name)
        if position + 1 < len(argv):
            return argv[position + 1]
    return None


)PY";
}

std::string pythonString(std::string_view text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '\\' || c == '"')
      quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

} // namespace gaitscope::io
