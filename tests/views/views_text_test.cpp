// The glyph-atlas text that the live readouts use (vtk_views/views/src/fixed_pitch_text.h) must
// draw the same pixels as vtkTextActor drawing the same string in the same font: it is a
// cache of VTK's own rasterisation, not another look. "Same" as VTK's image tests mean it:
// up to a one-pixel shift of the block (VTK's box grows with glyphs that overflow the line,
// such as '|') and a small per-channel difference at blended glyph edges. Needs an X
// display (xvfb-run).
#include <string>

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkMapper2D.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include "fixed_pitch_text.h"
#include "gaitscope_views/offscreen.h"
#include "gaitscope_views/text_layout.h"
#include "image_compare.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

using views::detail::FixedPitchText;
using views::detail::TextStyle;

constexpr int kWidth = 320, kHeight = 160;

vtkSmartPointer<vtkImageData> renderAlone(vtkProp* text) {
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(kWidth, kHeight);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddViewProp(text);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  renderer->RemoveViewProp(text);
  return image;
}

/// vtkTextActor with the atlas's font and placement: DejaVu Sans Mono (regular or bold),
/// left-justified, the anchor at the block's top or bottom in normalized viewport coordinates.
vtkSmartPointer<vtkTextActor> referenceText(const std::string& text, int size,
                                            const TextStyle& style, double x, double y, bool top) {
  auto actor = vtkSmartPointer<vtkTextActor>::New();
  actor->SetInput(text.c_str());
  actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  actor->GetPositionCoordinate()->SetValue(x, y);
  vtkTextProperty* property = actor->GetTextProperty();
  views::applyFont(property, style.bold ? views::Font::MonoBold : views::Font::Mono);
  property->SetFontSize(size);
  property->SetColor(style.colour[0], style.colour[1], style.colour[2]);
  property->ShadowOff();
  property->SetJustificationToLeft();
  if (top)
    property->SetVerticalJustificationToTop();
  else
    property->SetVerticalJustificationToBottom();
  return actor;
}

double differingPixels(vtkImageData* a, vtkImageData* b) {
  vtkNew<vtkImageDifference> difference;
  difference->SetInputData(a);
  difference->SetImageData(b);
  // Per channel (0–255): edge pixels are blended per glyph here and per string there.
  difference->SetThreshold(16);
  difference->AllowShiftOn(); // VTK's own tolerance: a block may sit one pixel off
  difference->AveragingOff();
  difference->Update();
  return difference->GetThresholdedError();
}

TEST(FixedPitchText, DrawsTheSamePixelsAsVtkTextActor) {
  ASSERT_TRUE(gaitscope::testing::displayAvailableForTests());
  struct Case {
    std::string text;
    int size;
    TextStyle style;
    double x, y;
    bool top;
  };
  const Case cases[] = {
      {"Right leg  SINGULAR\n |det J| = 0.0187 m\xc2\xb2\n cond J  = inf",
       13,
       {{1.0, 0.55, 0.0}, true},
       0.04,
       0.9,
       true},
      {"frame 51   t = 0.51 s   state 3", 12, {{0.05, 0.05, 0.05}, false}, 0.02, 0.05, false},
      {"heading 180\xc2\xb0  u\xc2\xb7L", 16, {{0.1, 0.35, 0.8}, false}, 0.1, 0.4, false},
      // Greek and the other extra glyphs, UTF-8, regular and bold, several sizes.
      {" |sin \xce\xb6| = 0.0904\n \xcf\x83min 0.0185 \xcf\x83max 1.014 m/rad\n"
       " \xce\xb8 \xce\xb1 \xc3\x97 \xe2\x89\xa4 \xe2\x89\xa5 \xe2\x86\x92",
       13,
       {{0.1, 0.35, 0.8}, false},
       0.02,
       0.95,
       true},
      {"\xcf\x83max/\xcf\x83min = cond J = 55.0", 9, {{1.0, 0.55, 0.0}, true}, 0.02, 0.1, false},
      {"\xce\xb8 = 12.3\xc2\xb0  \xce\xb6 = 4.5\xc2\xb0",
       21,
       {{0.05, 0.05, 0.05}, true},
       0.02,
       0.5,
       false},
  };
  for (const Case& c : cases) {
    FixedPitchText atlas(c.size, c.x, c.y,
                         c.top ? FixedPitchText::Anchor::Top : FixedPitchText::Anchor::Bottom);
    atlas.setStyle(c.style);
    atlas.setText(c.text);
    const auto fromAtlas = renderAlone(atlas.actor());
    const auto fromActor = renderAlone(referenceText(c.text, c.size, c.style, c.x, c.y, c.top));
    EXPECT_EQ(differingPixels(fromAtlas, fromActor), 0.0) << c.text;
  }
}

TEST(FixedPitchText, OneQuadPerVisibleCharacterAndUnknownOnesAsQuestionMarks) {
  ASSERT_TRUE(gaitscope::testing::displayAvailableForTests());
  FixedPitchText text(13, 0.1, 0.5);
  text.setText("a b\n  c");
  auto* quads = vtkPolyDataMapper2D::SafeDownCast(text.actor()->GetMapper())->GetInput();
  EXPECT_EQ(quads->GetNumberOfPolys(), 3); // spaces and line breaks draw nothing
  EXPECT_EQ(text.text(), "a b\n  c");
  text.setText("\xce\xa9=1"); // Ω is not in the atlas
  EXPECT_EQ(quads->GetNumberOfPolys(), 3);
  const auto unknown = renderAlone(text.actor());
  FixedPitchText question(13, 0.1, 0.5);
  question.setText("?=1");
  EXPECT_EQ(differingPixels(unknown, renderAlone(question.actor())), 0.0);
}

} // namespace
} // namespace gaitscope::testing

namespace gaitscope::testing {
namespace {

// Greek letters need the DejaVu files (fonts-dejavu-core, installed by scripts/setup):
// without them the views fall back to VTK's Arial and spell the letters out.
TEST(Fonts, DejaVuIsInstalledAndUsedForGreekLetters) {
  ASSERT_TRUE(views::greekFontAvailable())
      << "fonts-dejavu-core is missing: run scripts/setup (or apt-get install fonts-dejavu-core)";
  EXPECT_EQ(views::fontFile(views::Font::Sans), "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
  EXPECT_EQ(views::fontFile(views::Font::Mono),
            "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf");
  EXPECT_EQ(views::forDisplay("\xce\xb8, \xce\xb6"), "\xce\xb8, \xce\xb6"); // drawn as they are
}

} // namespace
} // namespace gaitscope::testing
