#pragma once
/// @file viewer_keys.h
/// The viewer's key and mouse bindings, declared once. ViewerState::handleKey dispatches
/// through viewerKeyBindings(); the help overlay (viewerHelpText), docs/viewer.md's key table
/// and mouse list and README.md's key table are made from these tables
/// (tests/viewer/viewer_keys_test.cpp checks the docs against them).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gaitscope::views {

/// What a key does to the viewer (ViewerState::apply performs it).
enum class ViewerAction {
  ToggleStick,
  ToggleLegs,
  WalkLeft,
  WalkRight,
  PlayPause,
  StepForward,
  StepBack,
  NextBandEntry,
  PreviousBandEntry,
  RaiseThreshold,
  LowerThreshold,
  Faster,
  Slower,
  FirstFrame,
  LastFrame,
  Screenshot,
  ResetCamera,
  ToggleNormativeChart,
  ToggleHelp,
  Quit,
};

/// One action of a binding and the VTK/X11 key symbols that trigger it.
struct ViewerKeyAction {
  ViewerAction action;
  std::vector<std::string_view> keySyms; ///< e.g. {"plus", "equal", "KP_Add"}
};

/// One row of the help and of the docs' key table: a key, or a pair such as "+ / -" whose
/// actions are listed in the order its label names them.
struct ViewerKeyBinding {
  std::string_view helpLabel; ///< in the help overlay, e.g. "+ / -"
  std::string_view docsLabel; ///< in the Markdown tables, e.g. "`+` / `-`"
  std::string_view help;      ///< the help overlay's words; '\n' continues on a new line
  std::string_view docs;      ///< the Markdown tables' words (one line)
  std::vector<ViewerKeyAction> actions;
};

/// One mouse binding: the window's pickers and style act on it, the help and docs list it.
struct ViewerMouseBinding {
  std::string_view helpLabel; ///< in the help overlay, e.g. "wheel on skeleton"
  std::string_view help;      ///< the help overlay's words; '\n' continues on a new line
  std::string_view docs;      ///< docs/viewer.md's bullet (Markdown, one paragraph)
};

/// Every key binding, in the order the help and the docs list them.
const std::vector<ViewerKeyBinding>& viewerKeyBindings();
/// Every mouse binding, in the order the help and the docs list them.
const std::vector<ViewerMouseBinding>& viewerMouseBindings();
/// The action a key symbol triggers, or nothing when the viewer does not bind it.
std::optional<ViewerAction> viewerKeyAction(std::string_view keySym);

/// The help overlay: every key and mouse binding, one per line (continued lines indented).
std::string viewerHelpText();
/// The key table of docs/viewer.md and README.md (header, rule, one line per binding).
std::string viewerKeysMarkdown();
/// The mouse list of docs/viewer.md: one bullet per binding, wrapped at 100 columns.
std::string viewerMouseMarkdown();

} // namespace gaitscope::views
