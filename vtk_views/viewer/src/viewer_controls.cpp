#include "viewer_controls.h"

#include <algorithm>
#include <cmath>

#include <utility>

#include <vtkActor2D.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkPolyLineSource.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSliderRepresentation2D.h>
#include <vtkSliderWidget.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "gaitscope_viewer/viewer_state.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::views::detail {
namespace {

// vtkSliderRepresentation2D measures along the track in units of the renderer's width and
// across it (and its fonts) in units of the renderer's height; these are pixels, converted
// with the strip's initial size (the strip scales with the window afterwards).
constexpr double kTubePixels = 5.0, kKnobLengthPixels = 10.0, kKnobWidthPixels = 16.0;
constexpr double kCapLengthPixels = 3.0, kTitlePixels = 11.0, kLabelPixels = 11.0;

vtkSmartPointer<vtkSliderWidget> makeSlider(vtkRenderer* strip, vtkRenderWindowInteractor* iren,
                                            double x0, double x1, double y, double stripWidth,
                                            double stripHeight, const char* title,
                                            const char* format) {
  vtkNew<vtkSliderRepresentation2D> rep;
  rep->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedViewport();
  rep->GetPoint1Coordinate()->SetValue(x0, y);
  rep->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  rep->GetPoint2Coordinate()->SetValue(x1, y);
  rep->SetTubeWidth(kTubePixels / stripHeight);
  rep->SetSliderLength(std::max(0.01, kKnobLengthPixels / stripWidth));
  rep->SetSliderWidth(kKnobWidthPixels / stripHeight);
  rep->SetEndCapLength(kCapLengthPixels / stripWidth);
  rep->SetEndCapWidth(kKnobWidthPixels / stripHeight);
  rep->SetTitleHeight(kTitlePixels / stripHeight);
  rep->SetLabelHeight(kLabelPixels / stripHeight);
  rep->SetTitleText(forDisplay(title).c_str());
  rep->SetLabelFormat(format);
  for (vtkTextProperty* text : {rep->GetTitleProperty(), rep->GetLabelProperty()}) {
    text->SetColor(0.1, 0.1, 0.1);
    applyFont(text, Font::Sans);
  }
  rep->GetTubeProperty()->SetColor(0.55, 0.55, 0.6);
  rep->GetCapProperty()->SetColor(0.35, 0.35, 0.4);
  rep->GetSliderProperty()->SetColor(0.15, 0.35, 0.75);
  rep->GetSelectedProperty()->SetColor(1.0, 0.55, 0.0);
  auto widget = vtkSmartPointer<vtkSliderWidget>::New();
  widget->SetInteractor(iren);
  widget->SetRepresentation(rep);
  widget->SetCurrentRenderer(strip); // the strip is one of several viewports
  widget->SetAnimationModeToJump();  // a click on the track moves the knob there
  widget->EnabledOn();
  return widget;
}

vtkSmartPointer<vtkTextActor> makeText(double x, double y, int size, Font font = Font::Sans) {
  auto text = vtkSmartPointer<vtkTextActor>::New();
  text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  text->GetPositionCoordinate()->SetValue(x, y);
  vtkTextProperty* p = text->GetTextProperty();
  applyFont(p, font);
  p->SetFontSize(size);
  p->SetColor(0.05, 0.05, 0.05);
  p->SetVerticalJustificationToTop();
  return text;
}

} // namespace

ViewerControls makeViewerControls(vtkRenderWindow* window, vtkRenderWindowInteractor* iren) {
  ViewerControls c;
  c.strip = vtkSmartPointer<vtkRenderer>::New();
  c.strip->SetViewport(0.0, 0.0, 1.0, kControlStripHeight);
  c.strip->SetBackground(0.90, 0.91, 0.93);
  window->AddRenderer(c.strip);

  c.overlay = vtkSmartPointer<vtkRenderer>::New();
  c.overlay->SetLayer(1); // drawn over the dashboard, keeping its pixels
  c.overlay->SetInteractive(0);
  c.overlay->SetViewport(0.0, 0.0, 1.0, 1.0);
  window->SetNumberOfLayers(2);
  window->AddRenderer(c.overlay);

  const int* size = window->GetSize();
  const double width = std::max(size[0], 100),
               height = kControlStripHeight * std::max(size[1], 100);
  c.timeSlider = makeSlider(c.strip, iren, 0.02, 0.48, 0.66, width, height, "time (frame)", "%.0f");
  const auto& parameters = viewerParameters();
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const double x0 = 0.02 + 0.12 * static_cast<double>(i);
    c.parameterSliders[i] =
        makeSlider(c.strip, iren, x0, x0 + 0.10, 0.28, width, height, parameters[i].label, "%.3g");
    setSliderRange(c.parameterSliders[i], parameters[i].sliderMin, parameters[i].sliderMax);
  }

  // Text on the right half: one status line, then the inspector (up to five lines).
  c.status = makeText(kInspectorLeft, 0.95, 12, Font::SansBold);
  c.strip->AddActor2D(c.status);
  c.inspector = makeText(kInspectorLeft, kInspectorTop, 11, Font::Mono);
  c.strip->AddActor2D(c.inspector);

  // The banner sits under the header, across the dashboard's upper row.
  c.banner = makeText(0.01, 0.90, 13);
  c.banner->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 0.88);
  c.banner->GetTextProperty()->SetBackgroundOpacity(0.92);
  c.banner->GetTextProperty()->SetFrame(1);
  c.overlay->AddActor2D(c.banner);

  // The help: its own renderer, which clears its box to an opaque background (a renderer of
  // a higher layer keeps the pixels under it unless told otherwise), and the text inside.
  c.helpPanel = vtkSmartPointer<vtkRenderer>::New();
  c.helpPanel->SetLayer(1);
  c.helpPanel->SetInteractive(0);
  c.helpPanel->SetPreserveColorBuffer(0);
  c.helpPanel->SetBackground(1.0, 1.0, 0.97);
  c.helpPanel->SetDraw(0);
  window->AddRenderer(c.helpPanel); // after the overlay, whose layout places it
  vtkNew<vtkPoints> corners;        // the panel's edge, in its normalised viewport
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}, {0.0, 0.0}})
    corners->InsertNextPoint(x, y, 0.0);
  vtkNew<vtkPolyLineSource> edge;
  edge->SetPoints(corners);
  vtkNew<vtkCoordinate> normalised;
  normalised->SetCoordinateSystemToNormalizedViewport();
  vtkNew<vtkPolyDataMapper2D> edgeMapper;
  edgeMapper->SetInputConnection(edge->GetOutputPort());
  edgeMapper->SetTransformCoordinate(normalised);
  vtkNew<vtkActor2D> edgeActor;
  edgeActor->SetMapper(edgeMapper);
  edgeActor->GetProperty()->SetColor(0.35, 0.35, 0.4);
  edgeActor->GetProperty()->SetLineWidth(2.0);
  c.helpPanel->AddActor2D(edgeActor);
  c.help = makeText(0.0, 0.0, 14, Font::Mono);
  c.help->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  c.help->SetInput(forDisplay(viewerHelpText()).c_str());
  c.help->SetVisibility(0);
  c.helpPanel->AddActor2D(c.help);

  // Sizes in proportion to the strip (1280x900: 12 pixels; the inspector: inspectorFontSize)
  // and the window (13).
  c.stripFonts = std::make_unique<ResizeHook>(c.strip, [status = c.status](int, int height) {
    status->GetTextProperty()->SetFontSize(scaledFontSize(0.067, 10, height));
  });
  c.overlayFonts = std::make_unique<ResizeHook>(
      c.overlay, [banner = c.banner, help = c.help, panel = c.helpPanel](int width, int height) {
        banner->GetTextProperty()->SetFontSize(scaledFontSize(0.0145, 11, height));
        // The panel: the text's box and a padding, centred over the dashboard.
        const std::string text = help->GetInput();
        vtkTextProperty* font = help->GetTextProperty();
        font->SetFontSize(helpFontSize(text, width, height));
        const auto box = measureText(font, text);
        const int pad = std::max(6, font->GetFontSize() / 2);
        const double w = std::min(1.0, static_cast<double>(box[0] + 2 * pad) / width);
        const double h = std::min(1.0, static_cast<double>(box[1] + 2 * pad) / height);
        const double x0 = 0.5 * (1.0 - w);
        const double y0 = std::clamp(0.5 * (1.0 + kControlStripHeight) - 0.5 * h, 0.0, 1.0 - h);
        panel->SetViewport(x0, y0, x0 + w, y0 + h);
        help->SetPosition(pad, std::min(height, box[1] + 2 * pad) - pad);
      });
  return c;
}

int helpFontSize(const std::string& text, int width, int height) {
  vtkNew<vtkTextProperty> probe;
  applyFont(probe, Font::Mono);
  int size = scaledFontSize(0.0155, 10, height);
  for (; size > 8; --size) {
    probe->SetFontSize(size);
    const auto box = measureText(probe, text);
    const int pad = std::max(6, size / 2);
    if (box[0] + 2 * pad <= width && box[1] + 2 * pad <= height)
      break;
  }
  return size;
}

std::string fitInspector(vtkTextActor* inspector, const std::string& text, int width, int height) {
  if (width <= 0 || height <= 0)
    return text;
  // The text starts at kInspectorTop of the strip and may reach its bottom edge.
  const int wide = static_cast<int>((1.0 - kInspectorLeft) * width) - 8;
  const int tall = static_cast<int>(kInspectorTop * height) - 3;
  vtkTextProperty* font = inspector->GetTextProperty();
  std::string wrapped;
  for (int size = scaledFontSize(0.061, 9, height);; --size) {
    font->SetFontSize(size);
    wrapped = wrapToWidth(font, text, wide);
    if (measureText(font, wrapped)[1] <= tall || size <= kInspectorFloor)
      break;
  }
  // Still too long at the smallest size: the lines that fit, and a mark that more follows.
  while (measureText(font, wrapped)[1] > tall && wrapped.find('\n') != std::string::npos)
    wrapped = wrapped.substr(0, wrapped.rfind('\n'));
  if (wrapped.size() < text.size() && measureText(font, wrapToWidth(font, text, wide))[1] > tall)
    wrapped += " \xe2\x80\xa6";
  return wrapped;
}

void showHelp(ViewerControls& controls, bool shown) {
  controls.help->SetVisibility(shown);
  controls.helpPanel->SetDraw(shown);
}

void setSliderTitle(vtkSliderWidget* slider, const std::string& title) {
  auto* rep = vtkSliderRepresentation2D::SafeDownCast(slider->GetRepresentation());
  const std::string text = forDisplay(title);
  if (!rep->GetTitleText() || text != rep->GetTitleText())
    rep->SetTitleText(text.c_str());
}

std::array<int, 2> sliderTrackPosition(vtkSliderWidget* slider, vtkRenderer* renderer,
                                       double fraction) {
  auto* rep = vtkSliderRepresentation2D::SafeDownCast(slider->GetRepresentation());
  const int* p1 = rep->GetPoint1Coordinate()->GetComputedDisplayValue(renderer);
  const double a[2] = {static_cast<double>(p1[0]), static_cast<double>(p1[1])};
  const int* p2 = rep->GetPoint2Coordinate()->GetComputedDisplayValue(renderer);
  const double b[2] = {static_cast<double>(p2[0]), static_cast<double>(p2[1])};
  // Inverse of vtkSliderRepresentation2D::ComputePickPosition (horizontal sliders): the pick
  // runs along the tube between the end caps and is stretched by the knob's length.
  const double width = renderer->GetSize()[0];
  const double halfLength = 0.5 * (b[0] - a[0]) / width; // "X", renderer widths
  const double cap = rep->GetEndCapLength(), knob = rep->GetSliderLength();
  const double scale = (2.0 * halfLength - 2.0 * cap) / (2.0 * halfLength - 2.0 * cap - knob);
  const double alongTube = 0.5 + (fraction - 0.5) / scale;
  const double left = a[0] + cap * width, right = b[0] - cap * width;
  return {static_cast<int>(std::lround(left + alongTube * (right - left))),
          static_cast<int>(std::lround(0.5 * (a[1] + b[1])))};
}

void setSliderRange(vtkSliderWidget* slider, double minimum, double maximum) {
  auto* rep = vtkSliderRepresentation2D::SafeDownCast(slider->GetRepresentation());
  rep->SetMinimumValue(minimum);
  rep->SetMaximumValue(maximum);
}

void setSliderValue(vtkSliderWidget* slider, double value) {
  auto* rep = vtkSliderRepresentation2D::SafeDownCast(slider->GetRepresentation());
  if (rep->GetValue() != value)
    rep->SetValue(value);
}

double sliderValue(vtkSliderWidget* slider) {
  return vtkSliderRepresentation2D::SafeDownCast(slider->GetRepresentation())->GetValue();
}

} // namespace gaitscope::views::detail
