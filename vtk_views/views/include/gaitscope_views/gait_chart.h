#pragma once
/// @file gait_chart.h
/// θ and ζ of both legs over one gait cycle (x: 0–100 % of the cycle, y: degrees), with
/// the model's phases as bands (grid lines at their boundaries, their labels on top), the
/// intervals in which each knee is singular shaded, a cursor, and
/// the legend outside the plot at its right.

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope_views/view.h"

class vtkRenderer;
class vtkTextActor;

namespace gaitscope::views {

/// A closed interval of the cycle, percent.
struct PercentInterval {
  double from = 0.0;
  double to = 0.0;
};

/// A phase's band as the chart draws it.
struct PhaseBand {
  double fromPercent = 0.0; ///< its grid line at the start
  double toPercent = 0.0;   ///< and at the end
  std::string label;        ///< the label over it (the phase's label, or abbreviation)
};

/// The gait-cycle chart (a vtkChartXY in a vtkContextActor, so it shares windows with 3D
/// views). It shows the cycle of the current frame; during a rest, stop or turn it shows
/// the next cycle (or the last one when none follows), without a cursor.
class GaitChart : public View {
public:
  /// `frames` must outlive the chart. Shows frame 0.
  GaitChart(std::span<const solver::FrameData> frames, const solver::GaitModel& model);
  ~GaitChart();
  GaitChart(const GaitChart&) = delete;
  GaitChart& operator=(const GaitChart&) = delete;

  vtkRenderer* renderer() const;
  std::vector<vtkRenderer*> renderers() const override { return {renderer()}; }
  bool drawsFromSnapshot() const override { return true; }
  /// Takes a new walk (same model) in place of the frames it holds, which must outlive it
  /// (the viewer's walk grew, moved or turned); keeps the current index, clamped.
  void setFrames(std::span<const solver::FrameData> frames) override;
  void setFrame(int index) override;
  int frame() const override;
  void setSingularThreshold(double threshold) override;

  // Pipeline facts for tests.
  /// The cycle (FrameData::cycle) on display, 0 when the walk has no cycle.
  int displayedCycle() const;
  /// Frames of the displayed cycle that are plotted (one table row each).
  int plottedSampleCount() const;
  /// Cursor x in percent, nullopt when the current frame is not in a walking state.
  std::optional<double> cursorPercent() const;
  /// Shaded intervals of `side`: each run of consecutive singular frames, widened by half a
  /// frame on both sides (so one singular frame is a visible strip), clipped to [0, 100].
  std::vector<PercentInterval> shadedIntervals(solver::Side side) const;
  /// The bands of the model's phases, in order, read back from the chart's axes (the labels
  /// as last laid out: empty before the first render).
  std::vector<PhaseBand> phaseBands() const;
  /// The fixed y range of the chart, degrees.
  std::pair<double, double> angleRangeDeg() const;
  /// The plot area and the legend box as last painted: {left, right, bottom, top},
  /// viewport pixels (zeros before the first render).
  std::array<double, 4> plotAreaPixels() const;
  std::array<double, 4> legendAreaPixels() const;

  /// Every text actor the view draws (titles, notes, axes, legends), for layout tests.
  std::vector<vtkTextActor*> textActors() const override;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace gaitscope::views
