#pragma once
// A 2D view's static layer drawn once, then copied back on every frame.
//
// The chart, the det J field and the workspace map change only a cursor or a few markers
// from one frame to the next; the rest (a texture-mapped field, contours, axes, labels,
// scalar bars, the whole vtkChartXY) is the same picture. Under software GL every pixel of
// that picture costs fragment work on every frame. So the static props are painted live
// once per content or size change; their pixels are then copied on the GPU into a
// snapshot framebuffer (glBlitFramebuffer) and, on later frames, blitted back into the
// viewport while the static props stay hidden. The moving parts are overlay props added to
// the renderer after the snapshot, so they are drawn over it either way.

#include <functional>
#include <memory>

class vtkProp;
class vtkRenderer;

namespace gaitscope::views::detail {

class ViewportSnapshot {
public:
  /// Adds the snapshot's own prop to `renderer` now: the static props must already be in
  /// the renderer, the moving overlays are added after. Multisampled windows, hardware
  /// selection and any render pass drawing elsewhere than the window's framebuffer paint
  /// live, as if there were no snapshot.
  explicit ViewportSnapshot(vtkRenderer* renderer);
  ~ViewportSnapshot();
  ViewportSnapshot(const ViewportSnapshot&) = delete;
  ViewportSnapshot& operator=(const ViewportSnapshot&) = delete;

  /// A prop of the static layer: hidden while the snapshot stands in for it.
  void addStaticProp(vtkProp* prop);
  /// Every prop the renderer holds so far joins the static layer.
  void addStaticPropsSoFar();
  /// The static layer changed: the next render paints it live and takes a new snapshot.
  void invalidate();
  /// Called right after the static layer was painted live and copied (the chart reads its
  /// laid-out plot area there).
  void onPaintedLive(std::function<void()> callback);
  /// Whether the last render drew the viewport from the snapshot.
  bool lastRenderUsedSnapshot() const;

  struct Impl;

private:
  std::unique_ptr<Impl> impl_;
};

} // namespace gaitscope::views::detail
