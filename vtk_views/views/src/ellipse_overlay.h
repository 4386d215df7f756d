#pragma once
// Both feet's velocity ellipses (gaitscope_views/velocity_ellipse.h) as one world-coordinate
// overlay: each leg's outline and two semi-axes, in that leg's colour, moved and recoloured
// per frame (one prop, one draw, for both legs).

#include <array>

#include <vtkSmartPointer.h>

#include "gaitscope_views/velocity_ellipse.h"
#include "view_support.h"

class vtkActor2D;
class vtkPolyData;

namespace gaitscope::views::detail {

class EllipseOverlay {
public:
  EllipseOverlay();
  vtkActor2D* actor() const { return actor_; }
  /// Outline centre + major·cos φ + minor·sin φ, and both axes through the centre.
  void place(solver::Side side, const DrawnEllipse& ellipse);
  const DrawnEllipse& drawn(solver::Side side) const {
    return drawn_[static_cast<std::size_t>(side)];
  }

private:
  std::array<DrawnEllipse, 2> drawn_;
  vtkSmartPointer<vtkPolyData> shape_;
  vtkSmartPointer<vtkActor2D> actor_;
};

/// The drawn ellipse of one leg at a frame: `foot` and the sagittal directions `forward`
/// and `up` in world coordinates, and the colour for its |sin ζ|.
DrawnEllipse ellipseAt(const glm::dvec3& foot, const glm::dvec3& forward, const glm::dvec3& up,
                       double upperLeg, double lowerLeg, const solver::LegFrame& leg,
                       const Rgb& colour);

} // namespace gaitscope::views::detail
