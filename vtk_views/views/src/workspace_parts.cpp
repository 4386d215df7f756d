#include "workspace_parts.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "gaitscope_views/velocity_ellipse.h"
#include "view_support.h"
#include "world_overlay.h"

using namespace gaitscope::solver;

namespace gaitscope::views::detail {
namespace {
constexpr int kBandDashes = 60; // dashes around each band edge (3° on, 3° off)
}

std::optional<double> kneeFlexionForReach(const LegGeometry& leg, double r) {
  const double cosZeta =
      (r * r - leg.upper * leg.upper - leg.lower * leg.lower) / (2.0 * leg.upper * leg.lower);
  if (cosZeta > 1.0 || cosZeta < -1.0)
    return std::nullopt;
  return std::acos(cosZeta);
}

double reachAt(const LegGeometry& leg, double zeta) {
  const double u = leg.upper, l = leg.lower;
  return std::sqrt(std::max(0.0, u * u + l * l + 2.0 * u * l * std::cos(zeta)));
}

std::pair<double, double> bandEdgeRadii(const LegGeometry& leg, double threshold) {
  const double zeta = std::asin(std::clamp(threshold, 0.0, 1.0));
  return {reachAt(leg, zeta), reachAt(leg, std::numbers::pi - zeta)};
}

void fillBandEdges(vtkPolyData* edges, const LegGeometry& leg, double threshold) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> dashes;
  const auto [straight, folded] = bandEdgeRadii(leg, threshold);
  for (double radius : {straight, folded}) {
    for (int d = 0; d < kBandDashes; ++d) {
      constexpr int kSteps = 4;
      dashes->InsertNextCell(kSteps + 1);
      for (int k = 0; k <= kSteps; ++k) {
        const double angle = 2.0 * std::numbers::pi * (d + 0.5 * k / kSteps) / kBandDashes;
        dashes->InsertCellPoint(
            points->InsertNextPoint(radius * std::cos(angle), radius * std::sin(angle), 0.0));
      }
    }
  }
  edges->SetPoints(points);
  edges->SetLines(dashes);
  edges->Modified();
}

vtkSmartPointer<vtkTextActor> addScaleBar(vtkRenderer* renderer, glm::dvec2 rightEnd) {
  const double x1 = rightEnd.x, x0 = x1 - kEllipseMetresPerMetrePerSecond, y = rightEnd.y;
  const double tick = 0.025;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  for (const auto& [a, b] : {std::pair{glm::dvec2(x0, y), glm::dvec2(x1, y)},
                             std::pair{glm::dvec2(x0, y - tick), glm::dvec2(x0, y + tick)},
                             std::pair{glm::dvec2(x1, y - tick), glm::dvec2(x1, y + tick)}}) {
    const vtkIdType ids[2] = {points->InsertNextPoint(a.x, a.y, 0.0),
                              points->InsertNextPoint(b.x, b.y, 0.0)};
    cells->InsertNextCell(2, ids);
  }
  vtkNew<vtkPolyData> shape;
  shape->SetPoints(points);
  shape->SetLines(cells);
  auto actor = makeWorldOverlay(shape);
  actor->GetProperty()->SetColor(kTextColour[0], kTextColour[1], kTextColour[2]);
  actor->GetProperty()->SetLineWidth(2.0);
  renderer->AddActor2D(actor);
  auto label = makeText(10);
  vtkNew<vtkCoordinate> anchor;
  anchor->SetCoordinateSystemToWorld();
  anchor->SetValue(0.5 * (x0 + x1), y + tick, 0.0);
  label->GetPositionCoordinate()->SetReferenceCoordinate(anchor);
  label->GetPositionCoordinate()->SetValue(0.0, 2.0);
  label->GetTextProperty()->SetJustificationToCentered();
  label->SetInput("1 m/s");
  renderer->AddActor2D(label);
  return label;
}

} // namespace gaitscope::views::detail
