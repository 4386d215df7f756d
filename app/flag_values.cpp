#include "flag_values.h"

#include "commands.h" // FlagError
#include "flag_text.h"
#include "gaitscope/io/config.h" // UsageError

using namespace gaitscope::params;
using namespace gaitscope::io;
using namespace gaitscope::solver;

namespace gaitscope::app {

Size parseSize(const std::string& text, int minSide, int maxSide, const std::string& example) {
  const auto x = text.find('x');
  const auto width = x == std::string::npos ? std::nullopt : parseNumber<int>(text.substr(0, x));
  const auto height = x == std::string::npos ? std::nullopt : parseNumber<int>(text.substr(x + 1));
  if (!width || !height || *width < minSide || *width > maxSide || *height < minSide ||
      *height > maxSide)
    throw FlagError("--size " + quoted(text) + ": expected WIDTHxHEIGHT in pixels, each " +
                    std::to_string(minSide) + ".." + std::to_string(maxSide) + " (e.g. " + example +
                    ")");
  return {*width, *height};
}

} // namespace gaitscope::app
