#pragma once
// Live text (numbers that change every frame) drawn from a glyph atlas.
//
// vtkTextActor rasterises its whole string with FreeType and uploads a new texture whenever
// the string changes: under software GL that was ~60 % of a dashboard frame. Here every
// character of a fixed-pitch font is rasterised once, by the same VTK text renderer, into
// one texture per style; a new string only rewrites a few quads and their texture
// coordinates. Fixed pitch makes the layout exact: a glyph's cell is its advance.

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <vtkSmartPointer.h>

#include "view_support.h"

class vtkActor2D;
class vtkPolyData;
class vtkTexture;
class vtkTexturedActor2D;

namespace gaitscope::views::detail {

/// Colour and weight of a FixedPitchText; its size is fixed at construction.
struct TextStyle {
  Rgb colour = kTextColour;
  bool bold = false;
  bool operator==(const TextStyle&) const = default;
};

/// DejaVu Sans Mono text (gaitscope_views/text_layout.h) placed like a vtkTextActor: an anchor in
/// normalized viewport coordinates, left-justified, the anchor at the top, middle or bottom
/// of the text block. UTF-8 input; characters outside printable ASCII and "°²·×θζασΔ≤≥→"
/// are drawn as '?'.
class FixedPitchText {
public:
  enum class Anchor { Top, Bottom, Middle };
  FixedPitchText(int fontSizePoints, double x, double y, Anchor anchor = Anchor::Bottom);
  ~FixedPitchText();
  FixedPitchText(const FixedPitchText&) = delete;
  FixedPitchText& operator=(const FixedPitchText&) = delete;

  /// The prop to add to a renderer (an overlay).
  vtkActor2D* actor() const;
  /// UTF-8; '\n' starts a new line. A string equal to the current one costs nothing.
  void setText(std::string_view utf8);
  const std::string& text() const { return text_; }
  void setStyle(const TextStyle& style);
  const TextStyle& style() const { return style_; }
  /// A new size (pixels) rasterises that size's atlas once; the same size costs nothing.
  void setFontSize(int pixels);
  int fontSize() const { return fontSize_; }
  /// The anchor, normalized viewport coordinates.
  void setPosition(double x, double y);
  /// Width and height of the drawn block, pixels.
  std::array<int, 2> blockSize() const;
  /// One character's advance and the line pitch, pixels.
  std::array<int, 2> cellSize() const;

private:
  void rebuild();
  vtkTexture* textureFor(const TextStyle& style);

  int fontSize_;
  Anchor anchor_;
  std::string text_;
  std::string drawn_; // text_ as drawn (forDisplay)
  TextStyle style_;
  vtkSmartPointer<vtkTexturedActor2D> actor_;
  vtkSmartPointer<vtkPolyData> quads_;
  std::vector<std::pair<TextStyle, vtkSmartPointer<vtkTexture>>> textures_; // one per style used
};

} // namespace gaitscope::views::detail
