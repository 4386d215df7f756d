#pragma once
/// @file view.h
/// The interface every view implements: the skeleton, the gait chart and its normative mode,
/// the det J field, the workspace map, the atlas heat map, and the dashboard that lays the
/// walk views out in one window. The offscreen scene (offscreen.h), the dashboard and the
/// viewer hold views through it; view_registry.h makes one of each ViewKind.
///
/// A view owns its vtkRenderers and builds its actors once. Between frames it is told what
/// changed (the frame, the walk, the threshold, the display mode) and rewrites data in place.
/// Resizing needs no call: a view lays itself out again at the start of the first render after
/// its viewport changed size (ResizeHook, text_layout.h). Views whose picture is mostly the
/// same from frame to frame paint that static layer once and restore it from a snapshot with
/// only the moving overlays drawn live (drawsFromSnapshot()).

#include <array>
#include <span>
#include <vector>

#include "gaitscope/solver/frame.h"
#include "gaitscope_views/view_options.h"

class vtkRenderWindow;
class vtkRenderer;
class vtkTextActor;

namespace gaitscope::views {

/// A rectangle of a render window, normalised: {xmin, ymin, xmax, ymax} as for
/// vtkViewport::SetViewport.
using Viewport = std::array<double, 4>;
inline constexpr Viewport kWholeWindow{0.0, 0.0, 1.0, 1.0};

/// `part`, given in the normalised coordinates of `area`, in the window's coordinates: where
/// a view laid out in `area` puts a part that fills `part` of it.
Viewport viewportWithin(const Viewport& area, const Viewport& part);

class View {
public:
  virtual ~View();
  View(const View&) = delete;
  View& operator=(const View&) = delete;

  // Layout.
  /// Every renderer of the view, in the order addToWindow() adds them.
  virtual std::vector<vtkRenderer*> renderers() const = 0;
  /// Adds the view's renderers to `window`, laid out in `area` (default: the whole window).
  /// The default gives every renderer the whole area; views of several parts place each.
  virtual void addToWindow(vtkRenderWindow* window, const Viewport& area = kWholeWindow) const;
  /// Removes the view's renderers from `window` (before the view is destroyed or rebuilt).
  void removeFromWindow(vtkRenderWindow* window) const;
  /// True when the view restores its static layer from a snapshot (viewport_snapshot.h):
  /// a window draws such views first, since copying a snapshot in waits for what was drawn
  /// before it in the frame (software GL copies synchronously).
  virtual bool drawsFromSnapshot() const { return false; }

  // The walk. A view that does not show something ignores the call (the atlas view every
  // one of them, the normative chart the threshold, every view but the skeleton the mode).
  /// Takes another walk of the same model in place of the frames it holds, which must
  /// outlive the view (the viewer's walk grew, moved or turned); keeps the current index,
  /// clamped.
  virtual void setFrames(std::span<const solver::FrameData> frames);
  /// Shows frame `index` (0-based position in the frames held), clamped to the valid range.
  virtual void setFrame(int index);
  /// The index shown (0 for a view that shows no walk).
  virtual int frame() const;
  /// A knee is drawn singular when |sin ζ| < threshold (default: the model's).
  virtual void setSingularThreshold(double threshold);
  /// How the figure is drawn (the skeleton's display mode).
  virtual void setDisplayMode(DisplayMode mode);
  /// The walk's length when the frames held are only its first ones (framesForPicture):
  /// what the dashboard's header counts.
  virtual void setWalkFrameCount(int frames);

  // Structure, for the scene's find<>() and for layout tests.
  /// The views this one is made of and shows (the dashboard's panels); none by default.
  virtual std::vector<View*> children() const { return {}; }
  /// Every text actor the view draws (titles, notes, axes, legends), its children's too.
  virtual std::vector<vtkTextActor*> textActors() const { return {}; }

protected:
  View() = default;
};

/// `root` or the first of its children (depth first) that is a `V`; nullptr when none is.
template <class V> V* findView(View& root) {
  if (auto* found = dynamic_cast<V*>(&root))
    return found;
  for (View* child : root.children())
    if (V* found = findView<V>(*child))
      return found;
  return nullptr;
}

} // namespace gaitscope::views
