#include "fixed_pitch_text.h"

#include "gaitscope_views/text_layout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>
#include <vtkTexture.h>
#include <vtkTexturedActor2D.h>

using namespace gaitscope::solver;

namespace gaitscope::views::detail {
namespace {

constexpr int kDpi = 72; // vtkRenderWindow's default, which vtkTextActor renders at

// The atlas holds printable ASCII, then these code points (°²·× θζασΔ ≤≥→, UTF-8 input),
// one cell each, in this order. Without the DejaVu font (no Greek glyphs) only the first
// three: forDisplay() spells the Greek letters out before they reach the atlas.
constexpr char32_t kExtraCodePoints[] = {0xB0,  0xB2,  0xB7,  0xD7,   0x3B8,  0x3B6,
                                         0x3B1, 0x3C3, 0x394, 0x2264, 0x2265, 0x2192};
constexpr int kAsciiFirst = 32, kAsciiLast = 126;
constexpr int kAsciiCount = kAsciiLast - kAsciiFirst + 1;

int extraGlyphCount() {
  return greekFontAvailable() ? static_cast<int>(std::size(kExtraCodePoints)) : 3;
}

std::string utf8Of(char32_t code) {
  std::string out;
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
  return out;
}

/// One style's glyphs in one line, each followed by a space: glyph i spans
/// x ∈ [2i·advance, (2i+1)·advance).
struct Atlas {
  vtkSmartPointer<vtkImageData> image;
  int advance = 0;           // pixels per character
  int cellHeight = 0;        // rows used in the image (row 0 = bottom of the line box)
  int lineHeight = 0;        // height of one line's box
  int linePitch = 0;         // baseline-to-baseline distance of consecutive lines
  std::vector<int> overhang; // per glyph: ink columns past its advance (into the blank cell)
};

vtkNew<vtkTextProperty> propertyFor(int fontSize, const TextStyle& style) {
  vtkNew<vtkTextProperty> property;
  applyFont(property, style.bold ? Font::MonoBold : Font::Mono);
  property->SetFontSize(fontSize);
  property->SetColor(style.colour[0], style.colour[1], style.colour[2]);
  property->SetJustificationToLeft();
  property->SetVerticalJustificationToBottom();
  return property;
}

int boxHeight(vtkTextProperty* property, const std::string& text) {
  vtkTextRenderer::Metrics metrics;
  if (!vtkTextRenderer::GetInstance()->GetMetrics(property, vtkStdString(text), metrics, kDpi))
    throw std::runtime_error("FreeType could not measure text");
  return metrics.BoundingBox[3] - metrics.BoundingBox[2] + 1;
}

int boxWidth(vtkTextProperty* property, const std::string& text) {
  vtkTextRenderer::Metrics metrics;
  if (!vtkTextRenderer::GetInstance()->GetMetrics(property, vtkStdString(text), metrics, kDpi))
    throw std::runtime_error("FreeType could not measure text");
  return metrics.BoundingBox[1] - metrics.BoundingBox[0] + 1;
}

Atlas buildAtlas(int fontSize, const TextStyle& style) {
  auto property = propertyFor(fontSize, style);
  // Each glyph followed by a space, so ink that overhangs a glyph's advance (a hinted Δ at
  // some sizes) falls into a blank cell, not onto the next glyph: glyph i is in cell 2i.
  std::string glyphs;
  for (int c = kAsciiFirst; c <= kAsciiLast; ++c)
    glyphs += std::string(1, static_cast<char>(c)) + " ";
  for (int i = 0; i < extraGlyphCount(); ++i)
    glyphs += utf8Of(kExtraCodePoints[i]) + " ";
  const int glyphCount = kAsciiCount + extraGlyphCount();
  Atlas atlas;
  // The advance from a run of M (its box is the advances plus the last M's overhang).
  atlas.advance = (boxWidth(property, std::string(11, 'M')) - boxWidth(property, "M")) / 10;
  // Fixed pitch: every glyph advances the pen by the same amount, so an M after them all
  // starts at 2 · glyphCount advances.
  if (boxWidth(property, glyphs + "M") != 2 * glyphCount * atlas.advance + boxWidth(property, "M"))
    throw std::logic_error("the atlas font is not fixed-pitch");
  atlas.image = vtkSmartPointer<vtkImageData>::New();
  int used[2] = {0, 0};
  if (!vtkTextRenderer::GetInstance()->RenderString(property, vtkStdString(glyphs), atlas.image,
                                                    used, kDpi))
    throw std::runtime_error("FreeType could not rasterise the glyph atlas");
  atlas.cellHeight = used[1];
  // Ink past a glyph's advance lies in the blank cell after it: the glyph's quad covers it
  // too, as the whole string's image of vtkTextActor does.
  const int* dims = atlas.image->GetDimensions();
  const int components = atlas.image->GetNumberOfScalarComponents();
  atlas.overhang.assign(static_cast<std::size_t>(glyphCount), 0);
  for (int glyph = 0; glyph < glyphCount; ++glyph)
    for (int column = 0; column < atlas.advance; ++column) {
      const int x = (2 * glyph + 1) * atlas.advance + column;
      bool ink = false;
      for (int y = 0; y < std::min(dims[1], atlas.cellHeight) && x < dims[0] && !ink; ++y)
        ink = atlas.image->GetScalarComponentAsDouble(x, y, 0, components - 1) > 0.0;
      if (!ink)
        break;
      atlas.overhang[static_cast<std::size_t>(glyph)] = column + 1;
    }
  atlas.lineHeight = boxHeight(property, "M");
  atlas.linePitch = boxHeight(property, "M\nM") - atlas.lineHeight;
  return atlas;
}

const Atlas& atlasFor(int fontSize, const TextStyle& style) {
  // Rasterised once per process and style; the views use a handful of styles.
  static std::map<std::tuple<int, bool, std::uint32_t>, Atlas> atlases;
  const auto channel = [](double value) {
    return static_cast<std::uint32_t>(std::lround(255.0 * value));
  };
  const std::uint32_t rgb =
      channel(style.colour[0]) << 16 | channel(style.colour[1]) << 8 | channel(style.colour[2]);
  const auto key = std::make_tuple(fontSize, style.bold, rgb);
  auto found = atlases.find(key);
  if (found == atlases.end())
    found = atlases.emplace(key, buildAtlas(fontSize, style)).first;
  return found->second;
}

/// The atlas cell of the UTF-8 sequence starting at text[at]; advances `at` past it.
int nextGlyph(std::string_view text, std::size_t& at) {
  const auto lead = static_cast<unsigned char>(text[at]);
  if (lead < 0x80) {
    ++at;
    return lead >= kAsciiFirst && lead <= kAsciiLast ? lead - kAsciiFirst : '?' - kAsciiFirst;
  }
  const std::size_t length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : 2;
  char32_t code = lead & (length == 2 ? 0x1Fu : length == 3 ? 0x0Fu : 0x07u);
  for (std::size_t i = 1; i < length && at + i < text.size(); ++i)
    code = code << 6 | (static_cast<unsigned char>(text[at + i]) & 0x3Fu);
  at = std::min(text.size(), at + length);
  for (int i = 0; i < extraGlyphCount(); ++i)
    if (kExtraCodePoints[i] == code)
      return kAsciiCount + i;
  return '?' - kAsciiFirst;
}

} // namespace

FixedPitchText::FixedPitchText(int fontSizePoints, double x, double y, Anchor anchor)
    : fontSize_(fontSizePoints), anchor_(anchor),
      actor_(vtkSmartPointer<vtkTexturedActor2D>::New()),
      quads_(vtkSmartPointer<vtkPolyData>::New()) {
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(quads_);
  mapper->ScalarVisibilityOff();
  actor_->SetMapper(mapper);
  // The glyphs carry their colour; white leaves it unchanged whatever the shader does.
  actor_->GetProperty()->SetColor(1.0, 1.0, 1.0);
  actor_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  actor_->GetPositionCoordinate()->SetValue(x, y);
  actor_->SetTexture(textureFor(style_));
  rebuild();
}

FixedPitchText::~FixedPitchText() = default;

vtkActor2D* FixedPitchText::actor() const {
  return actor_;
}

vtkTexture* FixedPitchText::textureFor(const TextStyle& style) {
  for (const auto& [known, texture] : textures_)
    if (known == style)
      return texture;
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(atlasFor(fontSize_, style).image);
  texture->InterpolateOff(); // one texel per pixel, like vtkTextActor's own texture
  texture->RepeatOff();
  texture->EdgeClampOn();
  textures_.emplace_back(style, texture);
  return texture;
}

void FixedPitchText::setText(std::string_view utf8) {
  if (utf8 == text_)
    return;
  text_ = utf8;
  drawn_ = forDisplay(utf8);
  rebuild();
}

void FixedPitchText::setFontSize(int pixels) {
  if (pixels == fontSize_)
    return;
  fontSize_ = pixels;
  textures_.clear(); // one atlas per size
  actor_->SetTexture(textureFor(style_));
  rebuild();
}

std::array<int, 2> FixedPitchText::blockSize() const {
  const Atlas& atlas = atlasFor(fontSize_, style_);
  int lines = 1, columns = 0, longest = 0;
  for (std::size_t at = 0; at < drawn_.size();) {
    if (drawn_[at] == '\n') {
      ++at;
      ++lines;
      columns = 0;
      continue;
    }
    nextGlyph(drawn_, at);
    longest = std::max(longest, ++columns);
  }
  return {longest * atlas.advance, (lines - 1) * atlas.linePitch + atlas.lineHeight};
}

std::array<int, 2> FixedPitchText::cellSize() const {
  const Atlas& atlas = atlasFor(fontSize_, style_);
  return {atlas.advance, atlas.linePitch};
}

void FixedPitchText::setPosition(double x, double y) {
  actor_->GetPositionCoordinate()->SetValue(x, y);
}

void FixedPitchText::setStyle(const TextStyle& style) {
  if (style == style_)
    return;
  style_ = style;
  actor_->SetTexture(textureFor(style));
  rebuild(); // another weight may have other cell sizes
}

void FixedPitchText::rebuild() {
  const Atlas& atlas = atlasFor(fontSize_, style_);
  const int* dims = atlas.image->GetDimensions();
  const double textureWidth = dims[0], textureHeight = dims[1];

  int lines = 1;
  for (char c : drawn_)
    lines += c == '\n';
  const int blockHeight = (lines - 1) * atlas.linePitch + atlas.lineHeight;
  // The bottom of the first line's box, relative to the anchor (pixels).
  int firstBottom = (lines - 1) * atlas.linePitch;
  if (anchor_ == Anchor::Top)
    firstBottom -= blockHeight;
  else if (anchor_ == Anchor::Middle)
    firstBottom -= blockHeight / 2;

  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetNumberOfComponents(2);
  tcoords->SetName("atlas");
  vtkNew<vtkCellArray> cells;
  int column = 0, bottom = firstBottom;
  for (std::size_t at = 0; at < drawn_.size();) {
    if (drawn_[at] == '\n') {
      ++at;
      column = 0;
      bottom -= atlas.linePitch;
      continue;
    }
    const int glyph = nextGlyph(drawn_, at);
    const int x = column++ * atlas.advance;
    if (glyph == 0)
      continue; // a space: nothing to draw
    const int width = atlas.advance + atlas.overhang[static_cast<std::size_t>(glyph)];
    const float u0 = static_cast<float>(2 * glyph * atlas.advance / textureWidth);
    const float u1 = static_cast<float>((2 * glyph * atlas.advance + width) / textureWidth);
    const float v1 = static_cast<float>(atlas.cellHeight / textureHeight);
    const vtkIdType first = points->GetNumberOfPoints();
    points->InsertNextPoint(x, bottom, 0.0);
    points->InsertNextPoint(x + width, bottom, 0.0);
    points->InsertNextPoint(x + width, bottom + atlas.cellHeight, 0.0);
    points->InsertNextPoint(x, bottom + atlas.cellHeight, 0.0);
    for (const auto& uv :
         {std::array{u0, 0.0f}, std::array{u1, 0.0f}, std::array{u1, v1}, std::array{u0, v1}})
      tcoords->InsertNextTuple2(uv[0], uv[1]);
    const vtkIdType quad[4] = {first, first + 1, first + 2, first + 3};
    cells->InsertNextCell(4, quad);
  }
  quads_->SetPoints(points);
  quads_->SetPolys(cells);
  quads_->GetPointData()->SetTCoords(tcoords);
  quads_->Modified();
}

} // namespace gaitscope::views::detail
