#pragma once
/// @file normative_chart.h
/// The gait chart's normative mode: both legs' θ (thigh) and ζ (knee) over each leg's own gait
/// cycle (foot strike to foot strike, 0–100 %, the walk's complete strides averaged), θ and
/// ζ each in its own panel against the reference class: the reference mean as a dashed line,
/// ±1 SD as a band behind it, vertical marks at each leg's and the reference's foot off, and
/// the GVS of each curve in the legend, which sits outside the plots at their right. Fonts
/// are the views' DejaVu, in proportion to the height. A cursor shows where the current frame
/// is in one leg's own stride (`leg`).

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "gaitscope/analysis/realism.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope_views/view.h"

class vtkRenderer;
class vtkTextActor;

namespace gaitscope::views {

/// One panel of the normative chart.
enum class NormativePanel { Thigh, Knee };

class NormativeChart : public View {
public:
  /// `frames` must outlive the chart; `report` is the realism analysis of these frames (see
  /// gaitscope/realism.h) and is copied. `leg`: the leg whose stride the cursor follows.
  /// Shows frame 0.
  NormativeChart(std::span<const solver::FrameData> frames, const analysis::RealismReport& report,
                 solver::Side leg = solver::Side::Right);
  ~NormativeChart();
  NormativeChart(const NormativeChart&) = delete;
  NormativeChart& operator=(const NormativeChart&) = delete;

  vtkRenderer* renderer() const;
  std::vector<vtkRenderer*> renderers() const override { return {renderer()}; }
  bool drawsFromSnapshot() const override { return true; }
  /// Takes other frames of the same walk (its strides are found again); the realism report
  /// stays the one it was made with: for another walk, make a new chart with its analysis.
  void setFrames(std::span<const solver::FrameData> frames) override;
  void setFrame(int index) override;
  int frame() const override;
  solver::Side leg() const;
  const analysis::RealismReport& report() const;

  // Pipeline facts for tests.
  /// Where the current frame is in the leg's stride that contains it, % (0 at its foot
  /// strike). When the frames end before that stride closes, the time since its foot strike
  /// over the walk's mean stride duration (the report's). nullopt before the leg's first
  /// foot strike, after a stop or turn, or beyond 100 % (no cursor is drawn).
  std::optional<double> cursorPercent() const;
  /// A panel's title: what is compared with what.
  std::string panelTitle(NormativePanel panel) const;
  /// The legend entries of a panel, in drawing order.
  std::vector<std::string> legendLabels(NormativePanel panel) const;
  /// The fixed y range of a panel, degrees.
  std::pair<double, double> angleRangeDeg(NormativePanel panel) const;
  /// Layout facts in viewport pixels after a render (left, right, bottom, top): a panel's
  /// rectangle (its title, axes and plot), its plot area, and its legend's rows.
  std::array<double, 4> panelRectPixels(NormativePanel panel) const;
  std::array<double, 4> plotAreaPixels(NormativePanel panel) const;
  std::array<double, 4> legendAreaPixels(NormativePanel panel) const;
  /// The title, the note, the panel titles and the legend labels (the panels' axis text is
  /// VTK's chart text).
  std::vector<vtkTextActor*> textActors() const override;
  /// The foot-off marks: the right leg's, the left leg's and the reference's, % (NaN when
  /// unknown or the leg has no complete stride).
  std::array<double, 3> footOffMarksPercent() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace gaitscope::views
