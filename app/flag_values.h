#pragma once
// Values of command-line flags shared by several commands: whole-text numbers and window or
// image sizes. Errors are UsageError naming the flag, the value and what is allowed.

#include <charconv>
#include <optional>
#include <string>
#include <system_error>

namespace gaitscope::app {

/// The whole text as a number of that type (no sign, space or suffix around it), else none.
template <typename Number> std::optional<Number> parseNumber(const std::string& text) {
  Number value{};
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || stop != end || text.empty())
    return std::nullopt;
  return value;
}

/// A size in pixels (--size WxH).
struct Size {
  int width = 0, height = 0;
};

/// Parses `--size WIDTHxHEIGHT`, each side minSide..maxSide pixels; `example` is shown in
/// the error (e.g. "1280x720").
Size parseSize(const std::string& text, int minSide, int maxSide, const std::string& example);

} // namespace gaitscope::app
