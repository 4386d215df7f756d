#include "gaitscope_views/view_options.h"

#include <array>
#include <utility>

namespace gaitscope::views {
namespace {
constexpr std::array<std::pair<DisplayMode, const char*>, 3> kModes = {
    {{DisplayMode::Full, "full"}, {DisplayMode::Stick, "stick"}, {DisplayMode::Legs, "legs"}}};
constexpr std::array<std::pair<ViewKind, const char*>, 7> kKinds = {
    {{ViewKind::Dashboard, "dashboard"},
     {ViewKind::Skeleton, "skeleton"},
     {ViewKind::Chart, "chart"},
     {ViewKind::DetJ, "detj"},
     {ViewKind::Workspace, "workspace"},
     {ViewKind::Map, "map"},
     {ViewKind::Atlas, "atlas"}}};

template <typename Table> std::string joinNames(const Table& table) {
  std::string joined;
  for (const auto& [value, name] : table) {
    if (!joined.empty())
      joined += '|';
    joined += name;
  }
  return joined;
}
} // namespace

const char* toString(DisplayMode mode) {
  for (const auto& [value, name] : kModes)
    if (value == mode)
      return name;
  return "?";
}

const char* toString(ViewKind kind) {
  for (const auto& [value, name] : kKinds)
    if (value == kind)
      return name;
  return "?";
}

std::optional<DisplayMode> parseDisplayMode(std::string_view text) {
  for (const auto& [value, name] : kModes)
    if (text == name)
      return value;
  return std::nullopt;
}

std::optional<ViewKind> parseViewKind(std::string_view text) {
  for (const auto& [value, name] : kKinds)
    if (text == name)
      return value;
  return std::nullopt;
}

std::string allowedDisplayModes() {
  return joinNames(kModes);
}
std::string allowedViewKinds() {
  return joinNames(kKinds);
}

} // namespace gaitscope::views
