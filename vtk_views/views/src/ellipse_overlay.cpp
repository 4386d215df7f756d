#include "ellipse_overlay.h"

#include <cmath>
#include <numbers>

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkUnsignedCharArray.h>

#include "gaitscope/solver/kinematics.h"
#include "world_overlay.h"

using namespace gaitscope::solver;

namespace gaitscope::views::detail {
namespace {
constexpr int kOutlinePoints = 64;
}

EllipseOverlay::EllipseOverlay() : shape_(vtkSmartPointer<vtkPolyData>::New()) {
  constexpr vtkIdType kPerLeg = kOutlinePoints + 4;
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(2 * kPerLeg);
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> colours; // per cell: its leg's colour
  colours->SetNumberOfComponents(3);
  for (vtkIdType leg = 0; leg < 2; ++leg) {
    const vtkIdType first = leg * kPerLeg;
    lines->InsertNextCell(kOutlinePoints + 1);
    for (vtkIdType i = 0; i <= kOutlinePoints; ++i)
      lines->InsertCellPoint(first + i % kOutlinePoints);
    for (vtkIdType axis = 0; axis < 2; ++axis) {
      const vtkIdType ids[2] = {first + kOutlinePoints + 2 * axis,
                                first + kOutlinePoints + 2 * axis + 1};
      lines->InsertNextCell(2, ids);
    }
    for (int cell = 0; cell < 3; ++cell)
      colours->InsertNextTuple3(0, 0, 0);
  }
  shape_->SetPoints(points);
  shape_->SetLines(lines);
  shape_->GetCellData()->SetScalars(colours);
  actor_ = makeWorldOverlay(shape_);
  auto* mapper = vtkPolyDataMapper2D::SafeDownCast(actor_->GetMapper());
  mapper->ScalarVisibilityOn();
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  actor_->GetProperty()->SetLineWidth(2.0);
  for (Side side : kSides)
    place(side, drawn_[static_cast<std::size_t>(side)]);
}

void EllipseOverlay::place(Side side, const DrawnEllipse& e) {
  const auto leg = static_cast<vtkIdType>(side);
  drawn_[static_cast<std::size_t>(leg)] = e;
  const vtkIdType first = leg * (kOutlinePoints + 4);
  vtkPoints* points = shape_->GetPoints();
  for (vtkIdType i = 0; i < kOutlinePoints; ++i) {
    const double phi = 2.0 * std::numbers::pi * static_cast<double>(i) / kOutlinePoints;
    const glm::dvec3 p = e.centre + std::cos(phi) * e.major + std::sin(phi) * e.minor;
    points->SetPoint(first + i, p.x, p.y, p.z);
  }
  const glm::dvec3 ends[4] = {e.centre - e.major, e.centre + e.major, e.centre - e.minor,
                              e.centre + e.minor};
  for (vtkIdType i = 0; i < 4; ++i)
    points->SetPoint(first + kOutlinePoints + i, ends[i].x, ends[i].y, ends[i].z);
  points->Modified();
  auto* colours = vtkUnsignedCharArray::SafeDownCast(shape_->GetCellData()->GetScalars());
  for (vtkIdType cell = 3 * leg; cell < 3 * leg + 3; ++cell)
    colours->SetTuple3(cell, 255.0 * e.colour[0], 255.0 * e.colour[1], 255.0 * e.colour[2]);
  colours->Modified();
  shape_->Modified();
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
