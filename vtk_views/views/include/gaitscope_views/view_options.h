#pragma once
/// @file view_options.h
/// Names shared by every view: the figure's display mode and which view to show (the views'
/// names are the view registry's, view_registry.h).

#include <optional>
#include <string>
#include <string_view>

namespace gaitscope::views {

/// How the skeleton is drawn (the paper's three figures).
enum class DisplayMode {
  Full,  ///< tubes for the limbs, torso box, head sphere, arms
  Stick, ///< every joint and bone, thin lines, no volumes
  Legs,  ///< pelvis and the two legs only
};

/// Which view a render window shows; Map is the Movement Analysis Profile (it needs the
/// realism analysis); Atlas shows an atlas folder instead of a walk. Each kind has one row in
/// the view registry (view_registry.h: its name, factory and summary).
enum class ViewKind { Dashboard, Skeleton, Chart, DetJ, Workspace, Map, Atlas };

const char* toString(DisplayMode mode);
/// The kind's `--view` name from the view registry ("?" for a kind without a row).
const char* toString(ViewKind kind);
/// "full", "stick", "legs"; nullopt for anything else.
std::optional<DisplayMode> parseDisplayMode(std::string_view text);
/// A registered view's name ("dashboard", "skeleton", …); nullopt otherwise.
std::optional<ViewKind> parseViewKind(std::string_view text);
/// "full|stick|legs", and every registered view's name joined by '|'
/// ("dashboard|skeleton|chart|detj|workspace|map|atlas"), for help texts and messages.
std::string allowedDisplayModes();
std::string allowedViewKinds();

} // namespace gaitscope::views
