#pragma once
/// @file skeleton_view.h
/// Side view of the walking figure: joints as sphere glyphs coloured by the knee's |sin ζ|,
/// bones as tubes, torso box and head, ground line with step marks, foot trails, and each
/// foot's velocity ellipse (velocity_ellipse.h) with a "1 m/s" scale bar.

#include <memory>
#include <span>
#include <vector>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope_views/velocity_ellipse.h"
#include "gaitscope_views/view.h"
#include "gaitscope_views/view_options.h"

class vtkActor2D;
class vtkRenderer;
class vtkTextActor;

namespace gaitscope::views {

/// The skeleton pipeline. Actors are built once in the constructor; setFrame() only
/// rewrites point data in place. The camera looks along −z at the x–y plane (+x to the
/// right) and follows the pelvis horizontally with a fixed scale, so the figure and its
/// knees stay large at every frame; the ground's step marks show the progress of the walk.
class SkeletonView : public View {
public:
  /// `frames` must outlive the view (it is not copied). Shows frame 0.
  SkeletonView(std::span<const solver::FrameData> frames, const solver::GaitModel& model);
  ~SkeletonView();
  SkeletonView(const SkeletonView&) = delete;
  SkeletonView& operator=(const SkeletonView&) = delete;

  /// The renderer holding every actor of this view (put it in any window/viewport).
  vtkRenderer* renderer() const;
  std::vector<vtkRenderer*> renderers() const override { return {renderer()}; }
  /// Takes a new walk (same model) in place of the frames it holds, which must outlive it
  /// (the viewer's walk grew, moved or turned); keeps the current index, clamped.
  void setFrames(std::span<const solver::FrameData> frames) override;

  /// Shows frame `index` (0-based position in `frames`); clamped to the valid range.
  void setFrame(int index) override;
  int frame() const override;
  /// The knee is drawn singular when |sin ζ| < threshold (default: the model's).
  void setSingularThreshold(double threshold) override;
  double singularThreshold() const;
  void setDisplayMode(DisplayMode mode) override;
  DisplayMode displayMode() const;
  /// Show each foot's path up to the current frame.
  void setFootTrailsVisible(bool visible);

  // Pipeline facts for tests (no pixels needed).
  /// Number of joint sphere glyphs drawn (13 full/stick, 7 legs only).
  int jointGlyphCount() const;
  /// Number of bone line cells fed to the tube filter.
  int boneCount() const;
  /// Joints drawn enlarged as singular at the current frame (the knees in the band).
  std::vector<solver::Joint> highlightedJoints() const;
  /// True when the leg's thigh and shank are drawn in the highlight colour.
  bool legHighlighted(solver::Side side) const;
  /// Points in the foot trail of `side` (current frame + 1 when trails are on, else 0).
  int footTrailPointCount(solver::Side side) const;
  /// The foot velocity ellipse of `side` as drawn (world coordinates, metres).
  DrawnEllipse velocityEllipse(solver::Side side) const;
  /// Length of the "1 m/s" scale bar in pixels at the last render (-1 before one).
  double scaleBarPixels() const;
  /// The status line's prop (atlas text), for layout tests.
  vtkActor2D* statusActor() const;

  /// Every text actor the view draws (titles, notes, axes, legends), for layout tests.
  std::vector<vtkTextActor*> textActors() const override;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace gaitscope::views
