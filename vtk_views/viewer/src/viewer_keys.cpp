// The viewer's key and mouse bindings: the one table that the key dispatch, the help overlay
// and the docs read.
#include "gaitscope_viewer/viewer_keys.h"

namespace gaitscope::views {

using enum ViewerAction;

const std::vector<ViewerKeyBinding>& viewerKeyBindings() {
  static const std::vector<ViewerKeyBinding> table{
      {"F1",
       "F1",
       "stick figure (again: full figure)",
       "stick figure; F1 again: full figure",
       {{ToggleStick, {"F1"}}}},
      {"F2",
       "F2",
       "legs only (again: full figure)",
       "legs only; F2 again: full figure",
       {{ToggleLegs, {"F2"}}}},
      {"Left/Right",
       "Left / Right",
       "walk toward -x/+x; the opposite arrow stops, turns 180\xc2\xb0\n"
       "and walks back (the same arrow again, before the stop: cancel)",
       "walk toward \xe2\x88\x92x / +x (see *Turning around*)",
       {{WalkLeft, {"Left", "KP_Left"}}, {WalkRight, {"Right", "KP_Right"}}}},
      {"space",
       "space",
       "play / pause (at the end of a --cycles walk: replay)",
       "play / pause; at the last frame, replay from frame 0",
       {{PlayPause, {"space"}}}},
      {". / ,",
       "`.` / `,`",
       "one frame forward / back (pauses)",
       "one frame forward / back (pauses)",
       {{StepForward, {"period"}}, {StepBack, {"comma"}}}},
      {"] / [",
       "`]` / `[`",
       "next / previous entry of a knee into the singular band",
       "next / previous frame where a knee enters the singular band (selects that knee)",
       {{NextBandEntry, {"bracketright"}}, {PreviousBandEntry, {"bracketleft"}}}},
      {"+ / -",
       "`+` / `-`",
       "singular threshold up / down by \xce\x94 = 0.01 (also = and keypad +/-)",
       "singular threshold up / down by 0.01, within 0.01..0.5 (also `=` and keypad `+`/`-`)",
       {{RaiseThreshold, {"plus", "equal", "KP_Add"}}, {LowerThreshold, {"minus", "KP_Subtract"}}}},
      {"> / <",
       "`>` / `<`",
       "playback speed x2 / x0.5",
       "playback speed \xc3\x97"
       "2 / \xc3\x97\xc2\xbd (1/16\xc3\x97 .. 8\xc3\x97)",
       {{Faster, {"greater"}}, {Slower, {"less"}}}},
      {"Home / End",
       "Home / End",
       "first / last frame",
       "first / last frame",
       {{FirstFrame, {"Home"}}, {LastFrame, {"End"}}}},
      {"s",
       "`s`",
       "screenshot gaitscope-<frame>.png in the current folder",
       "screenshot `gaitscope-<frame>.png` in the current folder (the banner and standard "
       "error, `gaitscope: wrote PATH (screenshot of frame N)`, give the full path; a failure "
       "is reported there too)",
       {{Screenshot, {"s", "S"}}}},
      {"r",
       "`r`",
       "reset the skeleton camera (zoom)",
       "reset the skeleton camera's zoom",
       {{ResetCamera, {"r", "R"}}}},
      {"n",
       "`n`",
       "chart: normative mode (right leg vs normative data) / gait cycle",
       "the chart in its normative mode (the right leg's \xce\xb8 and \xce\xb6 over its gait "
       "cycle against normative data, see docs/views.md); `n` again: the gait cycle chart",
       {{ToggleNormativeChart, {"n", "N"}}}},
      {"h",
       "`h`",
       "this help",
       "help panel (again: hidden)",
       {{ToggleHelp, {"h", "H", "question"}}}},
      {"q / Esc", "`q` / Escape", "quit", "quit", {{Quit, {"q", "Q", "Escape"}}}},
  };
  return table;
}

const std::vector<ViewerMouseBinding>& viewerMouseBindings() {
  static const std::vector<ViewerMouseBinding> table{
      {"joint (skeleton)",
       "that leg's \xce\xb8, \xce\xb6, det J, |sin \xce\xb6|, \xcf\x83min, \xcf\x83max, cond J,\n"
       "IK branch",
       "**Joint** (hover or click on the skeleton, within 12 pixels): hips, knees and feet show "
       "that leg's \xce\xb8, \xce\xb6, det J, |sin \xce\xb6| against the threshold, the foot "
       "velocity ellipse's semi-axes \xcf\x83min and \xcf\x83max (m/rad) with their ratio, which "
       "is the condition number, the IK branch the solver used and stance/swing. Where the two "
       "hips overlap in the side view, the one nearer the camera is taken. Other joints show "
       "their position."},
      {"det J field", "(\xce\xb8, \xce\xb6) under the cursor and its det J",
       "**det J field**: the (\xce\xb8, \xce\xb6) under the cursor, det J = "
       "u\xc2\xb7L\xc2\xb7sin \xce\xb6 there, |sin \xce\xb6| and whether the point lies "
       "inside the singular band."},
      {"workspace map", "|det J| where the foot would be",
       "**Workspace map**: the foot position (forward, up) relative to the hip, r, and |det J| "
       "there from the law of cosines (|foot \xe2\x88\x92 hip|\xc2\xb2 = u\xc2\xb2 + "
       "L\xc2\xb2 + 2uL cos \xce\xb6), or \"out of reach\"."},
      {"chart (click/drag)", "move to that cycle percent (gait cycle chart only)",
       "**Chart**: click or drag to move to that percent of the displayed cycle (the gait cycle "
       "chart only; the normative chart averages strides and is not a timeline)."},
      {"wheel on skeleton", "zoom", "**Wheel** over the skeleton view: zoom (`r` resets it)."},
      {"sliders", "time; \xce\xb8max, step length, lean \xce\xb1 c1, c2 (recomputes)",
       "**Sliders**: the time slider scrubs the walk; releasing a parameter slider "
       "(\xce\xb8max, step length, lean \xce\xb1 c1 and c2) recomputes it (see *Parameters "
       "while running*)."},
      {"atlas (--atlas)", "hover: a cell's values; click a feasible cell: walk with it",
       "**Atlas panel** (`--atlas DIR`): hovering a cell shows its values, clicking a feasible "
       "cell walks with its parameters (see *The atlas panel*)."},
  };
  return table;
}

std::optional<ViewerAction> viewerKeyAction(std::string_view keySym) {
  for (const ViewerKeyBinding& binding : viewerKeyBindings())
    for (const ViewerKeyAction& action : binding.actions)
      for (std::string_view sym : action.keySyms)
        if (sym == keySym)
          return action.action;
  return std::nullopt;
}

} // namespace gaitscope::views
