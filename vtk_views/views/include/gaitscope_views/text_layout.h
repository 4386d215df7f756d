#pragma once
/// @file text_layout.h
/// Text that reads the same at every window size, for the views and the viewer: DejaVu
/// fonts from Debian's fonts-dejavu-core (Greek letters: VTK's compiled-in Arial has none),
/// font sizes proportional to the viewport height with a floor, re-laid out whenever a
/// viewport changes size, and labels that shorten or wrap to fit their width.

#include <array>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

class vtkObject;
class vtkRenderer;
class vtkTextActor;
class vtkTextProperty;

namespace gaitscope::views {

enum class Font { Sans, SansBold, Mono, MonoBold };

/// The DejaVu file for `font` (/usr/share/fonts/truetype/dejavu/…), empty when missing.
const std::string& fontFile(Font font);
/// True when all four DejaVu files are installed (scripts/setup installs them).
bool greekFontAvailable();
/// Sets the family (VTK_FONT_FILE and the DejaVu file; VTK's Arial or Courier without it)
/// and the weight (the bold file: a font file carries one weight).
void applyFont(vtkTextProperty* property, Font font);
/// `utf8` as it can be drawn: unchanged with DejaVu; without it, Greek letters are spelled
/// out (θ → theta), since VTK's compiled-in fonts have no Greek glyphs.
std::string forDisplay(std::string_view utf8);

/// Width and height in pixels of `text` drawn with `property` (as vtkTextActor draws it at
/// 72 dpi, VTK's default window DPI).
std::array<int, 2> measureText(vtkTextProperty* property, const std::string& text);

/// A font size in pixels: `fraction` of the viewport height, at least `floorPixels`.
int scaledFontSize(double fraction, int floorPixels, int viewportHeight);

/// The first of `candidates` (longest first) that fits `maxWidth` pixels in the actor's
/// current font, else the last one wrapped at spaces into lines that fit. Sets the actor's
/// input and returns the text block's height in pixels.
int fitText(vtkTextActor* actor, const std::vector<std::string>& candidates, int maxWidth);
/// Words of `text` broken into lines no wider than `maxWidth` pixels (a word wider than
/// that stays whole on its line); the line breaks of `text` stay, a line that fits is kept
/// as it is, and the pieces of a wrapped line keep its indentation.
std::string wrapToWidth(vtkTextProperty* property, const std::string& text, int maxWidth);

/// Calls `layout(width, height)` (viewport pixels) at the start of a render of `renderer`
/// whenever its size changed since the last call, or after invalidate(). Views place their
/// text, margins and camera framing there; a frame at an unchanged size costs one compare.
class ResizeHook {
public:
  ResizeHook(vtkRenderer* renderer, std::function<void(int width, int height)> layout);
  ~ResizeHook();
  ResizeHook(const ResizeHook&) = delete;
  ResizeHook& operator=(const ResizeHook&) = delete;
  /// Lay out again before the next render (text content changed).
  void invalidate() { laidOut_ = {0, 0}; }
  /// Lays out now if the renderer has a size (for queries before the first render).
  void layoutNow();

private:
  static void onStart(vtkObject*, unsigned long, void* self, void*);
  vtkRenderer* renderer_;
  unsigned long observer_ = 0;
  std::function<void(int, int)> layout_;
  std::array<int, 2> laidOut_{0, 0};
};

} // namespace gaitscope::views
