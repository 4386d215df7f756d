#pragma once
/// @file movement_profile_view.h
/// The Movement Analysis Profile (`render --view map`): one bar per variable and leg (the
/// sagittal GVS of thigh θ and knee ζ, right and left) and one for the sagittal GPS, each
/// over a grey block up to the typical healthy subject's score (the RMS of the reference SD)
/// with a dashed line 1.6° (the minimal clinically important difference) above it; the
/// values on the bars, the legend outside the plot at its right. Drawn in viewport pixels,
/// laid out again at every size (fonts follow the height like the other views). A `View` that
/// shows no walk: the frame calls are ignored (the profile is the whole walk's).

#include <array>
#include <memory>
#include <vector>

#include "gaitscope/analysis/movement_profile.h"
#include "gaitscope/analysis/realism.h"
#include "gaitscope_views/view.h"

class vtkRenderer;
class vtkTextActor;

namespace gaitscope::views {

class MovementProfileView : public View {
public:
  /// `report` (the realism analysis of a walk) is copied.
  explicit MovementProfileView(const analysis::RealismReport& report);
  ~MovementProfileView();
  MovementProfileView(const MovementProfileView&) = delete;
  MovementProfileView& operator=(const MovementProfileView&) = delete;

  vtkRenderer* renderer() const;
  std::vector<vtkRenderer*> renderers() const override { return {renderer()}; }
  const analysis::MovementProfile& profile() const;

  // Layout facts for tests, in viewport pixels after a render (or layoutNow()).
  /// The plot area: left, right, bottom, top.
  std::array<double, 4> plotArea() const;
  /// A bar's rectangle (profile().bars order): left, right, bottom, top (top = bottom for a
  /// score that is not a number).
  std::array<double, 4> barRect(std::size_t bar) const;
  /// The legend's box: left, right, bottom, top.
  std::array<double, 4> legendBox() const;
  /// The y axis's top, degrees (its bottom is 0).
  double scaleTopDeg() const;
  /// Every text of the view (title, note, ticks, axis title, values, labels, legend).
  std::vector<vtkTextActor*> textActors() const override;
  /// Lays the view out now for a viewport of this size (the same as a render does).
  void layoutNow(int width, int height);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace gaitscope::views
