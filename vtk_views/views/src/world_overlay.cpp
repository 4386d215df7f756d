#include "world_overlay.h"

#include <cmath>
#include <numbers>

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>

using namespace gaitscope::solver;

namespace gaitscope::views::detail {
namespace {
constexpr int kDiscSides = 24;
}

vtkSmartPointer<vtkActor2D> makeWorldOverlay(vtkPolyData* shape) {
  vtkNew<vtkCoordinate> world;
  world->SetCoordinateSystemToWorld();
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(shape);
  mapper->SetTransformCoordinate(world);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor2D>::New();
  actor->SetMapper(mapper);
  return actor;
}

WorldDisc::WorldDisc(double radius) : radius_(radius), shape_(vtkSmartPointer<vtkPolyData>::New()) {
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(kDiscSides);
  vtkNew<vtkCellArray> polygon;
  polygon->InsertNextCell(kDiscSides);
  for (vtkIdType i = 0; i < kDiscSides; ++i)
    polygon->InsertCellPoint(i);
  shape_->SetPoints(points);
  shape_->SetPolys(polygon);
  actor_ = makeWorldOverlay(shape_);
  place(centre_, scale_, kTextColour);
}

void WorldDisc::place(glm::dvec2 centre, double scale, const Rgb& colour) {
  centre_ = centre;
  scale_ = scale;
  vtkPoints* points = shape_->GetPoints();
  for (vtkIdType i = 0; i < kDiscSides; ++i) {
    const double angle = 2.0 * std::numbers::pi * static_cast<double>(i) / kDiscSides;
    points->SetPoint(i, centre.x + scale * radius_ * std::cos(angle),
                     centre.y + scale * radius_ * std::sin(angle), 0.0);
  }
  points->Modified();
  shape_->Modified();
  actor_->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
}

} // namespace gaitscope::views::detail
