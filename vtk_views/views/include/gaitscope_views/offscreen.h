#pragma once
/// @file offscreen.h
/// Offscreen rendering of any view to an image or PNG, with deterministic pixels
/// (fixed size, no multisampling, back-buffer reads). The scene makes its view through the
/// view registry (view_registry.h) and holds it as a View (view.h). VTK 9.1 here is
/// X11-only: check displayAvailable() before creating a scene, VTK aborts the process
/// without a display.

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include <vtkSmartPointer.h>

#include "gaitscope/analysis/realism.h"
#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope/sweep/atlas_table.h"
#include "gaitscope_views/view.h"
#include "gaitscope_views/view_options.h"
#include "gaitscope_views/view_registry.h"

class vtkImageData;
class vtkRenderWindow;

namespace gaitscope::views {

/// True when an X display can be opened ($DISPLAY set and XOpenDisplay succeeds, probed
/// through libX11 loaded at run time). Otherwise false, with the reason in `reason`.
bool displayAvailable(std::string* reason = nullptr);

/// What a scene shows besides its kind.
struct SceneOptions {
  /// The chart (ViewKind::Chart, and the dashboard's) in its normative mode: a NormativeChart
  /// of this realism analysis of the frames (copied). nullptr: the gait chart. ViewKind::Map
  /// draws its Movement Analysis Profile and needs it.
  const analysis::RealismReport* normative = nullptr;
};

/// One view (or the dashboard) in its own offscreen window of a fixed size.
class OffscreenScene {
public:
  /// The view of `kind` made from `source` (makeView), filling the window. What `source`
  /// points to must outlive the scene. Throws as makeView does (std::invalid_argument when
  /// `source` lacks what the view shows, AtlasUsageError for an unknown atlas metric), then
  /// std::runtime_error when displayAvailable() is false (instead of letting VTK abort).
  OffscreenScene(ViewKind kind, const ViewSource& source, int width, int height);
  /// A view of the walk `frames`, which must outlive the scene; std::invalid_argument for
  /// ViewKind::Atlas and for ViewKind::Map without options.normative.
  OffscreenScene(ViewKind kind, std::span<const solver::FrameData> frames,
                 const solver::GaitModel& model, int width, int height,
                 const SceneOptions& options = {});
  /// The atlas view (ViewKind::Atlas) of `atlas`, which must outlive the scene; `metric` and
  /// `slice` as for AtlasView (AtlasUsageError for an unknown metric).
  OffscreenScene(const sweep::AtlasTable& atlas, std::string_view metric, sweep::AtlasSlice slice,
                 int width,
                 int height);
  ~OffscreenScene();
  OffscreenScene(const OffscreenScene&) = delete;
  OffscreenScene& operator=(const OffscreenScene&) = delete;

  ViewKind kind() const;
  /// The view shown.
  View& view() const;
  /// The view shown or the first view inside it (the dashboard's panels) that is a `V`;
  /// nullptr when there is none (findView).
  template <class V> V* find() const { return findView<V>(view()); }

  // The View calls, forwarded to the view (which ignores what it does not show).
  void setFrame(int index);
  void setDisplayMode(DisplayMode mode); ///< skeleton only; ignored by the other views
  void setSingularThreshold(double threshold);
  /// The walk's length when `frames` are only its first frames (Dashboard::setWalkFrameCount).
  void setWalkFrameCount(int frames);

  /// Renders and returns the pixels (RGB, width × height).
  vtkSmartPointer<vtkImageData> capture();
  /// Renders and writes a PNG to `path` (writePngImage).
  void writePng(const std::filesystem::path& path);

  vtkRenderWindow* window() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The PNG file of an RGB image, in memory; throws std::runtime_error when VTK cannot encode it.
std::string encodePng(vtkImageData* image);

/// Writes an RGB image as PNG to `path` by the rules of output_target.h (a regular file is
/// replaced only by a complete one, a device or FIFO is written directly). Throws
/// std::runtime_error (encoding), OutputTargetError or OutputWriteError.
void writePngImage(vtkImageData* image, const std::filesystem::path& path);

/// Renders `window` and copies its back buffer as an RGB image (front-buffer reads under
/// Mesa llvmpipe can come back black).
vtkSmartPointer<vtkImageData> captureWindow(vtkRenderWindow* window);

} // namespace gaitscope::views
