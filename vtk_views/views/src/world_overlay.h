#pragma once
// Moving marks of the 2D views (current points, the leg in the workspace) as overlay props
// placed in world coordinates: the overlay pass draws them after a ViewportSnapshot has
// restored the static layer, which 3D actors (drawn in the opaque pass) could not be.

#include <glm/vec2.hpp>

#include <vtkSmartPointer.h>

#include "view_support.h"

class vtkActor2D;
class vtkPolyData;

namespace gaitscope::views::detail {

/// A 2D actor drawing `shape`, whose points are world coordinates of the renderer's
/// (parallel, −z) camera.
vtkSmartPointer<vtkActor2D> makeWorldOverlay(vtkPolyData* shape);

/// A filled disc of a given world radius, moved and recoloured per frame.
class WorldDisc {
public:
  explicit WorldDisc(double radius);
  vtkActor2D* actor() const { return actor_; }
  /// Centre (world), radius factor, colour.
  void place(glm::dvec2 centre, double scale, const Rgb& colour);
  glm::dvec2 centre() const { return centre_; }
  double scale() const { return scale_; }

private:
  double radius_;
  glm::dvec2 centre_{0.0, 0.0};
  double scale_ = 1.0;
  vtkSmartPointer<vtkPolyData> shape_;
  vtkSmartPointer<vtkActor2D> actor_;
};

} // namespace gaitscope::views::detail
