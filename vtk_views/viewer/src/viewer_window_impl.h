#pragma once
// The viewer window's internals, shared by viewer_window.cpp (building, events) and
// viewer_window_output.cpp (pixels, screenshots, where things are on screen).
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSliderWidget.h>

#include "gaitscope/analysis/realism.h"
#include "gaitscope_viewer/viewer_window.h"
#include "gaitscope_views/atlas_view.h"
#include "gaitscope_views/dashboard.h"
#include "gaitscope_views/skeleton_view.h"
#include "viewer_controls.h"
#include "viewer_style.h"

class vtkCamera;

namespace gaitscope::views {

using ViewerClock = std::chrono::steady_clock;

struct ViewerWindow::Impl {
  ViewerState& state;
  ViewerOptions options;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<detail::ViewerInteractorStyle> style;
  detail::ViewerControls controls;
  std::unique_ptr<ResizeHook> inspectorLayout; ///< fits the inspector to the strip's size
  std::vector<vtkSmartPointer<detail::FunctionCommand>> commands;

  std::unique_ptr<Dashboard> dashboard;
  std::unique_ptr<AtlasView> atlasPanel; ///< with an atlas: right of the dashboard
  std::uint64_t markedRevision = 0;      ///< the walk whose parameters the panel marks
  std::uint64_t builtRevision = 0, builtModelRevision = 0;
  bool built = false;
  bool builtNormative = false;                    ///< the dashboard shows the normative chart
  std::optional<analysis::RealismReport> realism; ///< its analysis of the walk on display
  std::optional<DisplayMode> appliedMode;
  std::optional<double> appliedThreshold;
  double defaultZoom = 1.0;

  std::string bannerMessage;
  ViewerClock::time_point bannerSince;
  bool bannerShown = false;
  bool scrubbing = false;
  bool chartDragging = false;
  std::optional<std::size_t> draggedParameter;
  bool running = false;
  std::optional<double> exitAfter;
  ViewerClock::time_point started, lastTick;

  Impl(ViewerState& s, const ViewerOptions& o) : state(s), options(o) {}

  void rebuildDashboard();
  /// The time slider's range (frame numbers of the walk on display) and caption.
  void updateTimeSlider();
  void sync();
  void onKey();
  /// The inspector's text for the selection, wrapped to its part of the strip.
  void showInspector();
  /// options.report, or "gaitscope: <message>" on standard error.
  void report(const std::string& message) const;
  bool pick(int x, int y, bool click);
  void onTimer();
  vtkSmartPointer<vtkImageData> capture();
  std::filesystem::path saveScreenshot();
  void observe(vtkSliderWidget* slider, unsigned long event, std::function<void()> f);
  vtkCamera* skeletonCamera() const;
};

} // namespace gaitscope::views
