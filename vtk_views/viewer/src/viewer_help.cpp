// The help overlay's text: every key and mouse action of the viewer.
#include <string>

#include "gaitscope_viewer/viewer_state.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::views {

std::string viewerHelpText() {
  return "gaitscope view: keys\n"
         "  F1          stick figure (again: full figure)\n"
         "  F2          legs only (again: full figure)\n"
         "  Left/Right  walk toward -x/+x; the opposite arrow stops, turns 180\xc2\xb0\n"
         "              and walks back (the same arrow again, before the stop: cancel)\n"
         "  space       play / pause (at the end of a --cycles walk: replay)\n"
         "  . / ,       one frame forward / back (pauses)\n"
         "  ] / [       next / previous entry of a knee into the singular band\n"
         "  + / -       singular threshold up / down by \xce\x94 = 0.01 (also = and keypad +/-)\n"
         "  > / <       playback speed x2 / x0.5\n"
         "  Home / End  first / last frame\n"
         "  s           screenshot gaitscope-<frame>.png in the current folder\n"
         "  r           reset the skeleton camera (zoom)\n"
         "  n           chart: normative mode (right leg vs normative data) / gait cycle\n"
         "  h           this help\n"
         "  q / Esc     quit\n"
         "mouse\n"
         "  joint (skeleton)   that leg's \xce\xb8, \xce\xb6, det J, |sin \xce\xb6|, \xcf\x83min, "
         "\xcf\x83max, cond J,\n"
         "                     IK branch\n"
         "  det J field        (\xce\xb8, \xce\xb6) under the cursor and its det J\n"
         "  workspace map      |det J| where the foot would be\n"
         "  chart (click/drag) move to that cycle percent (gait cycle chart only)\n"
         "  wheel on skeleton  zoom\n"
         "  sliders            time; \xce\xb8max, step length, lean \xce\xb1 c1, c2 (recomputes)\n"
         "  atlas (--atlas)    hover: a cell's values; click a feasible cell: walk with it";
}

} // namespace gaitscope::views
