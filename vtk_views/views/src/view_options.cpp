#include "gaitscope_views/view_options.h"

#include <array>
#include <utility>

namespace gaitscope::views {
namespace {
constexpr std::array<std::pair<DisplayMode, const char*>, 3> kModes = {
    {{DisplayMode::Full, "full"}, {DisplayMode::Stick, "stick"}, {DisplayMode::Legs, "legs"}}};
} // namespace

const char* toString(DisplayMode mode) {
  for (const auto& [value, name] : kModes)
    if (value == mode)
      return name;
  return "?";
}

std::optional<DisplayMode> parseDisplayMode(std::string_view text) {
  for (const auto& [value, name] : kModes)
    if (text == name)
      return value;
  return std::nullopt;
}

std::string allowedDisplayModes() {
  std::string joined;
  for (const auto& [value, name] : kModes) {
    if (!joined.empty())
      joined += '|';
    joined += name;
  }
  return joined;
}
// The view kinds' names: view_registry.cpp.

} // namespace gaitscope::views
