#include "fixed_pitch_text.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <tuple>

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

namespace gaitscope::views::detail {
namespace {

constexpr int kDpi = 72; // vtkRenderWindow's default, which vtkTextActor renders at

// The atlas holds printable ASCII, then these (UTF-8), one cell each, in this order.
constexpr std::array<std::string_view, 3> kExtraGlyphs = {"\xc2\xb0", "\xc2\xb2", "\xc2\xb7"};
constexpr char32_t kExtraCodePoints[] = {0xB0, 0xB2, 0xB7};
constexpr int kAsciiFirst = 32, kAsciiLast = 126;
constexpr int kGlyphCount = kAsciiLast - kAsciiFirst + 1 + static_cast<int>(kExtraGlyphs.size());

/// One style's glyphs side by side in one line: cell i spans x ∈ [i·advance, (i+1)·advance).
struct Atlas {
  vtkSmartPointer<vtkImageData> image;
  int advance = 0;    // pixels per character
  int cellHeight = 0; // rows used in the image (row 0 = bottom of the line box)
  int lineHeight = 0; // height of one line's box
  int linePitch = 0;  // baseline-to-baseline distance of consecutive lines
};

vtkNew<vtkTextProperty> propertyFor(int fontSize, const TextStyle& style) {
  vtkNew<vtkTextProperty> property;
  property->SetFontFamilyToCourier();
  property->SetFontSize(fontSize);
  property->SetBold(style.bold);
  property->SetColor(style.colour[0], style.colour[1], style.colour[2]);
  property->ShadowOff();
  property->ItalicOff();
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

Atlas buildAtlas(int fontSize, const TextStyle& style) {
  auto property = propertyFor(fontSize, style);
  std::string glyphs;
  for (int c = kAsciiFirst; c <= kAsciiLast; ++c)
    glyphs += static_cast<char>(c);
  for (std::string_view extra : kExtraGlyphs)
    glyphs += extra;
  Atlas atlas;
  atlas.image = vtkSmartPointer<vtkImageData>::New();
  int used[2] = {0, 0};
  if (!vtkTextRenderer::GetInstance()->RenderString(property, vtkStdString(glyphs), atlas.image,
                                                    used, kDpi))
    throw std::runtime_error("FreeType could not rasterise the glyph atlas");
  // Fixed pitch: VTK's text box is the sum of the advances, so the line is exactly
  // kGlyphCount cells wide.
  if (used[0] % kGlyphCount != 0)
    throw std::logic_error("the atlas font is not fixed-pitch");
  atlas.advance = used[0] / kGlyphCount;
  atlas.cellHeight = used[1];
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
  // A two-byte sequence is all the extra glyphs need; anything longer is skipped whole.
  std::size_t length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : 2;
  char32_t code = 0;
  if (length == 2 && at + 1 < text.size())
    code = (lead & 0x1Fu) << 6 | (static_cast<unsigned char>(text[at + 1]) & 0x3Fu);
  at = std::min(text.size(), at + length);
  for (std::size_t i = 0; i < kExtraGlyphs.size(); ++i)
    if (kExtraCodePoints[i] == code)
      return kAsciiLast - kAsciiFirst + 1 + static_cast<int>(i);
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
  rebuild();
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
  for (char c : text_)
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
  for (std::size_t at = 0; at < text_.size();) {
    if (text_[at] == '\n') {
      ++at;
      column = 0;
      bottom -= atlas.linePitch;
      continue;
    }
    const int glyph = nextGlyph(text_, at);
    const int x = column++ * atlas.advance;
    if (glyph == 0)
      continue; // a space: nothing to draw
    const float u0 = static_cast<float>(glyph * atlas.advance / textureWidth);
    const float u1 = static_cast<float>((glyph + 1) * atlas.advance / textureWidth);
    const float v1 = static_cast<float>(atlas.cellHeight / textureHeight);
    const vtkIdType first = points->GetNumberOfPoints();
    points->InsertNextPoint(x, bottom, 0.0);
    points->InsertNextPoint(x + atlas.advance, bottom, 0.0);
    points->InsertNextPoint(x + atlas.advance, bottom + atlas.cellHeight, 0.0);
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
