#pragma once
// Running a generated open_in_paraview.py in ParaView's own Python (the export and atlas
// tests; header only). ParaView is an optional tool: without it the tests skip with the
// reason these functions give.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "shell_support.h"

namespace gaitscope::testing {

/// The command prefix that runs a ParaView Python script: python3 with
/// GAITSCOPE_PARAVIEW_PYTHONPATH (an unpacked python3-paraview, see docs/export.md), else
/// pvpython on PATH; "" with `why` set when there is neither.
inline std::string paraviewPython(std::string& why) {
  if (const char* path = std::getenv("GAITSCOPE_PARAVIEW_PYTHONPATH"); path && *path) {
    if (!std::filesystem::is_regular_file(std::filesystem::path(path) / "paraview" / "simple.py")) {
      why = std::string("GAITSCOPE_PARAVIEW_PYTHONPATH=") + path + " has no paraview/simple.py";
      return {};
    }
    return "env PYTHONPATH=" + shellQuote(path) + " /usr/bin/python3";
  }
  if (onPath("pvpython"))
    return "pvpython";
  why = "no ParaView Python: set GAITSCOPE_PARAVIEW_PYTHONPATH to the dist-packages folder "
        "of python3-paraview, or put pvpython on PATH (see docs/export.md)";
  return {};
}

/// What to put before the ParaView command so that it has an X display: nothing when
/// DISPLAY is set, else a private Xvfb (`xvfb-run`, with -noreset: docs/ci.md). False with
/// `why` set when there is no display and no xvfb-run.
inline bool paraviewDisplay(std::string& prefix, std::string& why) {
  prefix.clear();
  if (std::getenv("DISPLAY") != nullptr)
    return true;
  if (!onPath("xvfb-run")) {
    why = "ParaView needs an X display: no DISPLAY and no xvfb-run";
    return false;
  }
  // A start number of our own: concurrent `xvfb-run -a` calls all starting at :99 race.
  prefix = "xvfb-run -a -n " + std::to_string(100 + ::getpid() % 800) +
           " -s '-screen 0 1280x1024x24 -noreset' ";
  return true;
}

} // namespace gaitscope::testing
