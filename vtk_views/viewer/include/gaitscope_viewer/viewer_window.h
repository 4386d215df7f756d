#pragma once
/// @file viewer_window.h
/// The interactive singularity inspector's window: the dashboard above a strip of controls
/// (time slider, parameter sliders, status and inspector text), a message banner and a help
/// overlay. Keys and mouse events go through the interactor to a ViewerState; the window
/// only draws that state. Needs an X display (check displayAvailable() first).

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <vtkSmartPointer.h>

#include "gaitscope/solver/frame.h"
#include "gaitscope_viewer/viewer_state.h"

class vtkImageData;
class vtkRenderWindow;
class vtkRenderWindowInteractor;

namespace gaitscope::views {

class AtlasView;
class Dashboard;

struct ViewerOptions {
  int width = 1280, height = 900; ///< window size, pixels
  bool offscreen = false;         ///< tests: render offscreen (still needs an X display)
  std::filesystem::path screenshotFolder = "."; ///< where 's' writes gaitscope-<frame>.png
  /// Reports what the window wrote or failed to write (a screenshot), as every command
  /// reports its outputs; the message has no "gaitscope: " prefix. Default: that prefix and
  /// the message on standard error.
  std::function<void(const std::string& message)> report;
  /// With an atlas attached to the state: the slice of a 3-D atlas to show (default: the
  /// one holding the walk's parameters).
  std::optional<sweep::AtlasSlice> atlasSlice;
};

/// The viewer window. `state` must outlive it.
class ViewerWindow {
public:
  ViewerWindow(ViewerState& state, const ViewerOptions& options);
  ~ViewerWindow();
  ViewerWindow(const ViewerWindow&) = delete;
  ViewerWindow& operator=(const ViewerWindow&) = delete;

  /// Opens the window and runs the event loop with a repeating timer that animates in real
  /// time, until q/Escape or the window is closed (or `exitAfterSeconds` of wall time).
  void run(std::optional<double> exitAfterSeconds = std::nullopt);

  /// Brings every view, slider and text up to date with the state and renders.
  void render();
  /// What the animation timer does: advances playback by `seconds` and redraws if needed.
  void tick(double seconds);
  /// Renders and returns the window's pixels (RGB).
  vtkSmartPointer<vtkImageData> capture();
  /// Saves gaitscope-<frame>.png in the screenshot folder (atomically); returns its path.
  /// Throws std::runtime_error when it cannot be written.
  std::filesystem::path saveScreenshot();

  vtkRenderWindow* window() const;
  vtkRenderWindowInteractor* interactor() const;
  Dashboard& dashboard() const;
  /// The atlas panel, or null when the state has no atlas.
  AtlasView* atlasPanel() const;
  /// The skeleton camera's parallel scale (zoom) and x of its focal point (metres).
  double skeletonZoom() const;
  double skeletonCameraX() const;

  // Where things are on the screen (display pixels, origin bottom-left), valid after render():
  // for tests and for scripted interaction.
  std::array<int, 2> displayPositionOf(solver::Joint joint) const;
  std::array<int, 2> displayPositionOfDetJ(double thetaDeg, double zetaDeg) const;
  std::array<int, 2> displayPositionOfWorkspace(double forward, double up) const;
  /// On the chart's plot area at `percent` of the cycle, halfway up.
  std::array<int, 2> displayPositionOfChartPercent(double percent) const;
  /// The centre of an atlas cell (of the shown slice) in the atlas panel.
  std::array<int, 2> displayPositionOfAtlasCell(std::int64_t cell) const;
  /// On the time slider's track, `fraction` 0..1 from its left end.
  std::array<int, 2> timeSliderPosition(double fraction) const;
  std::array<int, 2> parameterSliderPosition(ViewerParameter which, double fraction) const;

  /// A box on the screen, display pixels [x0, x1) × [y0, y1) (origin bottom-left).
  struct ScreenBox {
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  };
  /// The help's panel and its text (after render() with the help shown).
  ScreenBox helpPanelBox() const;
  ScreenBox helpTextBox() const;
  /// The inspector's text and the part of the control strip it may use (right of the
  /// sliders, to the window's edge).
  ScreenBox inspectorTextBox() const;
  ScreenBox inspectorArea() const;

  /// Text on display, for tests.
  std::string statusText() const;
  std::string inspectorText() const;
  std::string bannerText() const; ///< empty when the banner is hidden
  bool helpShown() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace gaitscope::views
