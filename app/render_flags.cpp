// Parsing and checking of render's own flags (--size, --frames, --out FILE.png, --view, --mode).
#include "render_flags.h"

#include <cctype>

#include "commands.h"
#include "flag_text.h"
#include "gaitscope/io/output_target.h"

using namespace gaitscope::params;
using namespace gaitscope::io;
using namespace gaitscope::solver;

namespace gaitscope::app {

namespace fs = std::filesystem;

Size parseImageSize(const std::string& text) {
  return parseSize(text, kMinSide, kMaxSide, "1280x720");
}

FrameRange parseFrameRange(const std::string& text) {
  const std::string allowed = "A:B:STEP with integers 0 <= A <= B and STEP >= 1 (e.g. 0:100:5)";
  const auto colon1 = text.find(':');
  const auto colon2 = colon1 == std::string::npos ? colon1 : text.find(':', colon1 + 1);
  if (colon2 == std::string::npos)
    throw FlagError("--frames " + quoted(text) + ": expected " + allowed);
  const auto first = parseNumber<int>(text.substr(0, colon1));
  const auto last = parseNumber<int>(text.substr(colon1 + 1, colon2 - colon1 - 1));
  const auto step = parseNumber<int>(text.substr(colon2 + 1));
  if (!first || !last || !step || *first < 0 || *last < *first || *step < 1)
    throw FlagError("--frames " + quoted(text) + ": expected " + allowed);
  return {*first, *last, *step};
}

bool hasPngExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  for (char& c : extension)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".png";
}

void checkPngTarget(const std::string& text) {
  const fs::path out(text);
  if (text.back() == '/' || fs::is_directory(out))
    throw FlagError("--out " + quoted(text) +
                    ": is a folder; give a FILE.png (or use --frames A:B:STEP)");
  if (!hasPngExtension(out))
    throw FlagError("--out " + quoted(text) + ": expected a file name ending in .png");
  try {
    io::resolveOutput(out);
  } catch (const io::OutputTargetError&) {
    rethrowOutputError("--out");
  }
}

views::ViewKind parseView(const std::string& text) {
  const auto view = views::parseViewKind(text);
  if (!view)
    throw FlagError("--view " + quoted(text) +
                    ": unknown view (allowed: " + views::allowedViewKinds() + ")");
  return *view;
}

views::DisplayMode parseMode(const std::string& text) {
  const auto mode = views::parseDisplayMode(text);
  if (!mode)
    throw FlagError("--mode " + quoted(text) +
                    ": unknown display mode (allowed: " + views::allowedDisplayModes() + ")");
  return *mode;
}

} // namespace gaitscope::app
