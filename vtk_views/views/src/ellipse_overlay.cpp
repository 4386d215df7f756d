#include "ellipse_overlay.h"

#include <cmath>
#include <numbers>

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty2D.h>

#include "gaitscope/kinematics.h"
#include "world_overlay.h"

namespace gaitscope::views::detail {
namespace {
constexpr int kOutlinePoints = 64;
}

EllipseOverlay::EllipseOverlay() : shape_(vtkSmartPointer<vtkPolyData>::New()) {
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(kOutlinePoints + 4);
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(kOutlinePoints + 1);
  for (vtkIdType i = 0; i <= kOutlinePoints; ++i)
    lines->InsertCellPoint(i % kOutlinePoints);
  for (vtkIdType axis = 0; axis < 2; ++axis) {
    const vtkIdType ids[2] = {kOutlinePoints + 2 * axis, kOutlinePoints + 2 * axis + 1};
    lines->InsertNextCell(2, ids);
  }
  shape_->SetPoints(points);
  shape_->SetLines(lines);
  actor_ = makeWorldOverlay(shape_);
  actor_->GetProperty()->SetLineWidth(2.0);
  place(drawn_);
}

void EllipseOverlay::place(const DrawnEllipse& e) {
  drawn_ = e;
  vtkPoints* points = shape_->GetPoints();
  for (vtkIdType i = 0; i < kOutlinePoints; ++i) {
    const double phi = 2.0 * std::numbers::pi * static_cast<double>(i) / kOutlinePoints;
    const glm::dvec3 p = e.centre + std::cos(phi) * e.major + std::sin(phi) * e.minor;
    points->SetPoint(i, p.x, p.y, p.z);
  }
  const glm::dvec3 ends[4] = {e.centre - e.major, e.centre + e.major, e.centre - e.minor,
                              e.centre + e.minor};
  for (vtkIdType i = 0; i < 4; ++i)
    points->SetPoint(kOutlinePoints + i, ends[i].x, ends[i].y, ends[i].z);
  points->Modified();
  shape_->Modified();
  actor_->GetProperty()->SetColor(e.colour[0], e.colour[1], e.colour[2]);
}

DrawnEllipse ellipseAt(const glm::dvec3& foot, const glm::dvec3& forward, const glm::dvec3& up,
                       double upperLeg, double lowerLeg, const LegFrame& leg, const Rgb& colour) {
  const FootVelocityEllipse svd =
      footVelocityEllipse({upperLeg, lowerLeg}, {leg.hipAngle, leg.kneeFlexion});
  const double scale = kEllipseMetresPerMetrePerSecond;
  DrawnEllipse e;
  e.centre = foot;
  // The lengths are the frame's own σ (as in the CSV and the readout), the directions J's
  // left singular vectors.
  e.major = scale * leg.sigmaMax * (svd.majorAxis.x * forward + svd.majorAxis.y * up);
  e.minor = scale * leg.sigmaMin * (svd.minorAxis.x * forward + svd.minorAxis.y * up);
  e.colour = colour;
  return e;
}

} // namespace gaitscope::views::detail
