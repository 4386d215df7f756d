#pragma once
// render's own flags, parsed and checked before the walk runs and before any VTK window
// exists: each error names the flag, the value and what is allowed (UsageError, exit 2).

#include <filesystem>
#include <string>

#include "flag_values.h"
#include "gaitscope_views/view_options.h"

namespace gaitscope::app {

inline constexpr int kMinSide = 64, kMaxSide = 4096; ///< --size limits, pixels

/// --frames A:B:STEP, frame numbers.
struct FrameRange {
  int first = 0, last = 0, step = 1;
};

/// Parses render's --size: WIDTHxHEIGHT, each kMinSide..kMaxSide.
Size parseImageSize(const std::string& text);
/// Parses --frames: integers 0 <= A <= B, STEP >= 1.
FrameRange parseFrameRange(const std::string& text);
/// True when the path ends in .png (any case).
bool hasPngExtension(const std::filesystem::path& path);
/// --out FILE.png of a single picture: a file name ending in .png in an existing folder.
void checkPngTarget(const std::string& text);
/// --view, by name (views::allowedViewKinds()).
views::ViewKind parseView(const std::string& text);
/// --mode, by name (views::allowedDisplayModes()).
views::DisplayMode parseMode(const std::string& text);

} // namespace gaitscope::app
