#pragma once
// The viewer's own renderers: the control strip under the dashboard (time slider, parameter
// sliders, status and inspector text) and a top layer with the message banner and the help.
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

struct ViewerControls {
  vtkSmartPointer<vtkRenderer> strip;   ///< layer 0, bottom of the window
  vtkSmartPointer<vtkRenderer> overlay; ///< layer 1, whole window, not interactive
  vtkSmartPointer<vtkSliderWidget> timeSlider;
  std::array<vtkSmartPointer<vtkSliderWidget>, 4> parameterSliders; ///< viewerParameters() order
  vtkSmartPointer<vtkTextActor> status, inspector, banner, help;
  /// Font sizes follow the strip's and the window's height.
  std::unique_ptr<ResizeHook> stripFonts, overlayFonts;
};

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
