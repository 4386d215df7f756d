#pragma once
// Screen <-> view coordinates for the viewer's picks: world-to-display math on the views'
// parallel cameras (no ray casting: every view is a flat side or plane view).
#include <array>
#include <optional>

#include "gaitscope/solver/frame.h"
#include "gaitscope_views/view_options.h"

class vtkRenderer;

namespace gaitscope::views::detail {

/// Display pixel (x, y) and depth of a world point in `renderer`.
std::array<double, 3> worldToDisplay(vtkRenderer* renderer, double x, double y, double z);
/// World (x, y) on the z = 0 plane under display pixel (x, y); nullopt outside the viewport.
std::optional<std::array<double, 2>> displayToWorldXY(vtkRenderer* renderer, int x, int y);

/// The joint drawn nearest to display pixel (x, y) within `maxPixels`, among those the
/// display mode shows; overlapping joints (both hips in a side view) go to the nearer one.
std::optional<solver::Joint> nearestJoint(vtkRenderer* skeleton, const solver::FrameData& frame,
                                          DisplayMode mode, int x, int y, double maxPixels);

/// The plot area of the gait chart in display pixels and its x range (cycle percent).
struct ChartPlotArea {
  double left = 0, right = 0, bottom = 0, top = 0; ///< display pixels
  double minPercent = 0, maxPercent = 100;
  double percentAt(double displayX) const;
  double displayXAt(double percent) const;
  bool contains(double x, double y) const {
    return x >= left && x <= right && y >= bottom && y <= top;
  }
};
/// Reads the layout of the vtkChartXY inside the chart renderer (valid after a render).
std::optional<ChartPlotArea> chartPlotArea(vtkRenderer* chartRenderer);

} // namespace gaitscope::views::detail
