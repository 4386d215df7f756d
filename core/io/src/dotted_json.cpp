#include "gaitscope/io/dotted_json.h"

#include <stdexcept>
#include <string>

namespace gaitscope::io {

void setAtDottedPath(nlohmann::ordered_json& document, std::string_view path,
                     nlohmann::ordered_json value) {
  nlohmann::ordered_json* node = &document;
  for (std::size_t dot; (dot = path.find('.')) != std::string_view::npos;) {
    const std::string key(path.substr(0, dot));
    if (key.empty())
      throw std::logic_error("empty component in the dotted path '" + std::string(path) + "'");
    node = &(*node)[key];
    path.remove_prefix(dot + 1);
  }
  if (path.empty())
    throw std::logic_error("dotted path ends with a dot");
  (*node)[std::string(path)] = std::move(value);
}

} // namespace gaitscope::io
