#pragma once
// The viewer's own renderers: the control strip under the dashboard (time slider, parameter
// sliders, status and inspector text), a top layer with the message banner, and the help: an
// opaque panel of its own on that layer, sized to its text.
#include <array>
#include <memory>
#include <string>

#include <vtkSmartPointer.h>

#include "gaitscope_views/text_layout.h"

class vtkRenderWindow;
class vtkRenderWindowInteractor;
class vtkRenderer;
class vtkSliderWidget;
class vtkTextActor;

namespace gaitscope::views::detail {

/// The strip's share of the window height; the dashboard is squeezed into the rest.
inline constexpr double kControlStripHeight = 0.2;
/// Where the status line and the inspector start in the strip (shares of its width and
/// height), and the inspector's smallest font (pixels).
inline constexpr double kInspectorLeft = 0.52, kInspectorTop = 0.80;
inline constexpr int kInspectorFloor = 8;

struct ViewerControls {
  vtkSmartPointer<vtkRenderer> strip;     ///< layer 0, bottom of the window
  vtkSmartPointer<vtkRenderer> overlay;   ///< layer 1, whole window, not interactive
  vtkSmartPointer<vtkRenderer> helpPanel; ///< layer 1, over the overlay: the help's box
  vtkSmartPointer<vtkSliderWidget> timeSlider;
  std::array<vtkSmartPointer<vtkSliderWidget>, 4> parameterSliders; ///< viewerParameters() order
  vtkSmartPointer<vtkTextActor> status, inspector, banner, help;
  /// Font sizes follow the strip's and the window's height; the help panel is laid out
  /// with the overlay (the whole window).
  std::unique_ptr<ResizeHook> stripFonts, overlayFonts;
};

/// The inspector's `text` (already forDisplay) wrapped at spaces to its part of a strip
/// `width` × `height` pixels, in the largest font from its usual size (in proportion to the
/// strip) down to kInspectorFloor that lets it fit; cut to the lines that fit, with "…", when
/// even that is too long. Sets the actor's font; returns the text to show.
std::string fitInspector(vtkTextActor* inspector, const std::string& text, int width, int height);

/// Shows or hides the help panel.
void showHelp(ViewerControls& controls, bool shown);

/// The help's font (DejaVu Sans Mono, pixels) in a window `width` × `height`: in proportion
/// to the height, at most what lets the whole text fit with its padding, at least 8.
int helpFontSize(const std::string& text, int width, int height);

/// Builds the renderers, adds them to `window` and enables the sliders on `interactor`.
ViewerControls makeViewerControls(vtkRenderWindow* window, vtkRenderWindowInteractor* interactor);

/// Display pixel on a slider's track at `fraction` 0..1 from its first end.
std::array<int, 2> sliderTrackPosition(vtkSliderWidget* slider, vtkRenderer* renderer,
                                       double fraction);
void setSliderRange(vtkSliderWidget* slider, double minimum, double maximum);
void setSliderTitle(vtkSliderWidget* slider, const std::string& title);
void setSliderValue(vtkSliderWidget* slider, double value);
double sliderValue(vtkSliderWidget* slider);

} // namespace gaitscope::views::detail
