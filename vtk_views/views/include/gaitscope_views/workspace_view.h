#pragma once
/// @file workspace_view.h
/// Where the foot can reach around the hip, coloured by |det J|: the singular rings at
/// r = u + L (leg straight) and r = |u − L| (leg folded) are where |det J| falls to 0.
/// Both feet's paths (relative to their hips, in the walker's sagittal plane) are drawn over
/// it with the current legs, feet and foot velocity ellipses; the band edges
/// |sin ζ| = threshold are dashed over the rings.

#include <memory>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope_views/velocity_ellipse.h"
#include "gaitscope_views/view.h"

class vtkRenderer;
class vtkTextActor;

namespace gaitscope::views {

/// The workspace map. World coordinates are metres relative to the hip: x forward, y up.
class WorkspaceView : public View {
public:
  static constexpr double kSampleStep = 0.01; ///< grid spacing of the map, metres

  /// `frames` must outlive the view. Shows frame 0.
  WorkspaceView(std::span<const solver::FrameData> frames, const solver::GaitModel& model);
  ~WorkspaceView();
  WorkspaceView(const WorkspaceView&) = delete;
  WorkspaceView& operator=(const WorkspaceView&) = delete;

  vtkRenderer* renderer() const;
  std::vector<vtkRenderer*> renderers() const override { return {renderer()}; }
  bool drawsFromSnapshot() const override { return true; }
  /// Takes a new walk (same model) in place of the frames it holds, which must outlive it
  /// (the viewer's walk grew, moved or turned); keeps the current index, clamped.
  void setFrames(std::span<const solver::FrameData> frames) override;
  void setFrame(int index) override;
  int frame() const override;
  void setSingularThreshold(double threshold) override;
  /// Whether (forward, up) metres from the hip lies on the drawn map (picking in the viewer).
  bool fieldCovers(double forward, double up) const;

  // Pipeline facts for tests.
  /// |det J| (m²) at the map sample nearest to (forward, up) metres; NaN out of reach.
  double fieldValueAt(double forward, double up) const;
  /// Points in the foot path of `side` (one per frame).
  int footPathPointCount(solver::Side side) const;
  /// The current foot marker of `side`, (forward, up) metres from its hip.
  glm::dvec2 currentFootPosition(solver::Side side) const;
  /// Radii of the drawn singular rings, metres: {|u − L|, u + L}.
  std::pair<double, double> ringRadii() const;
  /// Radii of the drawn band edges |sin ζ| = threshold, metres: {near the straight leg
  /// (just inside u + L), near the folded leg (just outside |u − L|)}.
  std::pair<double, double> bandEdgeRadii() const;
  /// The foot velocity ellipse of `side` as drawn (x forward, y up from its hip, metres).
  DrawnEllipse velocityEllipse(solver::Side side) const;

  /// Every text actor the view draws (titles, notes, axes, legends), for layout tests.
  std::vector<vtkTextActor*> textActors() const override;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace gaitscope::views
