#pragma once
/// @file dashboard.h
/// All four views in one window: skeleton (side view) and gait chart on top, the det J field
/// and the workspace map below, a header with frame/time/state, and a live per-leg readout
/// of |det J|, |sin ζ|, the singular values σmin, σmax, their ratio (the condition number)
/// and the IK branch. Text sizes follow the window (gaitscope_views/text_layout.h). The four
/// views are made by the view registry (view_registry.h) and held as View (view.h).

#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "gaitscope/analysis/realism.h"
#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope_views/view.h"
#include "gaitscope_views/view_options.h"

class vtkActor2D;
class vtkRenderWindow;
class vtkRenderer;
class vtkTextActor;

namespace gaitscope::views {

class SkeletonView;
class GaitChart;
class NormativeChart;
class DetJFieldView;
class WorkspaceView;

/// The dashboard: owns the four views and two text panels, one renderer each.
class Dashboard : public View {
public:
  /// `frames` must outlive the dashboard. Shows frame 0. With `normative` (the realism
  /// analysis of these frames, copied) the chart's place shows its NormativeChart instead
  /// of the gait chart.
  Dashboard(std::span<const solver::FrameData> frames, const solver::GaitModel& model,
            const analysis::RealismReport* normative = nullptr);
  ~Dashboard();
  Dashboard(const Dashboard&) = delete;
  Dashboard& operator=(const Dashboard&) = delete;

  /// Every renderer, in the order addToWindow() adds them: the views drawn from snapshots
  /// (View::drawsFromSnapshot) first, then the header, the skeleton and the readout.
  std::vector<vtkRenderer*> renderers() const override;
  /// Adds every renderer to `window`, each in its place within `area`.
  void addToWindow(vtkRenderWindow* window, const Viewport& area = kWholeWindow) const override;

  /// Moves every view to frame `index` (clamped) and refreshes the readouts.
  void setFrame(int index) override;
  /// Takes a new walk (same model), which must outlive the dashboard: the viewer's walk
  /// grew, moved its window or turned. Keeps the current index, clamped.
  void setFrames(std::span<const solver::FrameData> frames) override;
  int frame() const override;
  /// Changes the singular threshold of every view and readout.
  void setSingularThreshold(double threshold) override;
  void setDisplayMode(DisplayMode mode) override;
  /// The walk's length for the header ("frame k / N−1") when the dashboard holds only the
  /// first frames of a longer walk (framesForPicture); by default the number of frames held.
  void setWalkFrameCount(int frames) override;

  /// The four views shown: skeleton, chart (or normative chart), det J field, workspace map.
  std::vector<View*> children() const override;
  SkeletonView& skeleton() const;
  /// The gait chart, or nullptr when the normative chart is in its place.
  GaitChart* chart() const;
  /// The normative chart shown in the chart's place, or nullptr (the gait chart is shown).
  NormativeChart* normativeChart() const;
  DetJFieldView& detJField() const;
  WorkspaceView& workspace() const;

  /// The header line (frame, time, state, cycle) as drawn.
  std::string headerText() const;
  /// The per-leg readout as drawn.
  std::string readoutText() const;
  /// Every vtkTextActor of the dashboard, and the atlas-text props with their renderers
  /// (header, readout blocks, skeleton status), for layout tests.
  std::vector<vtkTextActor*> textActors() const override;
  std::vector<std::pair<vtkActor2D*, vtkRenderer*>> atlasTextActors() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace gaitscope::views
