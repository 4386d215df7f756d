#include "skeleton_parts.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include "view_support.h"

using namespace gaitscope::solver;

namespace gaitscope::views::detail {
namespace {
Joint footOf(Side side) {
  return side == Side::Right ? Joint::FootR : Joint::FootL;
}
} // namespace

FootTrails::FootTrails(vtkRenderer* renderer) {
  for (Side side : kSides) {
    const auto s = static_cast<std::size_t>(side);
    data_[s] = vtkSmartPointer<vtkPolyData>::New();
    actors_[s] = vtkSmartPointer<vtkActor>::New();
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(data_[s]);
    actors_[s]->SetMapper(mapper);
    // A lighter shade of the leg colour (opaque: translucency costs a transparency pass).
    const auto& rgb = legColour(side);
    actors_[s]->GetProperty()->SetColor(0.4 * rgb[0] + 0.6, 0.4 * rgb[1] + 0.6, 0.4 * rgb[2] + 0.6);
    actors_[s]->GetProperty()->SetLineWidth(1.5);
    actors_[s]->GetProperty()->LightingOff();
    renderer->AddActor(actors_[s]);
  }
}

FootTrails::~FootTrails() = default;

void FootTrails::setFrames(std::span<const FrameData> frames) {
  for (Side side : kSides) {
    const auto s = static_cast<std::size_t>(side);
    vtkNew<vtkPoints> points;
    points->SetNumberOfPoints(static_cast<vtkIdType>(frames.size()));
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const auto& p = frames[i].joint(footOf(side));
      points->SetPoint(static_cast<vtkIdType>(i), p.x, p.y, p.z);
    }
    data_[s]->SetPoints(points);
    data_[s]->SetLines(vtkNew<vtkCellArray>());
    data_[s]->Modified();
  }
}

void FootTrails::show(int current, bool visible) {
  for (Side side : kSides) {
    const auto s = static_cast<std::size_t>(side);
    vtkNew<vtkCellArray> trail;
    if (visible && current > 0) {
      std::vector<vtkIdType> ids(static_cast<std::size_t>(current) + 1);
      for (std::size_t i = 0; i < ids.size(); ++i)
        ids[i] = static_cast<vtkIdType>(i);
      trail->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
    data_[s]->SetLines(trail);
    actors_[s]->SetVisibility(visible);
  }
}

int FootTrails::pointCount(Side side) const {
  const auto& trail = data_[static_cast<std::size_t>(side)];
  if (trail->GetNumberOfLines() == 0)
    return 0;
  return static_cast<int>(trail->GetLines()->GetNumberOfConnectivityIds());
}

vtkSmartPointer<vtkActor> makeGroundWithStepMarks(std::span<const FrameData> frames) {
  double xMin = 0.0, xMax = 0.0;
  for (const FrameData& f : frames)
    for (const auto& p : f.joints) {
      xMin = std::min(xMin, p.x);
      xMax = std::max(xMax, p.x);
    }
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  auto addSegment = [&](double x0, double y0, double x1, double y1, const Rgb& rgb) {
    const vtkIdType a = points->InsertNextPoint(x0, y0, 0.0);
    const vtkIdType b = points->InsertNextPoint(x1, y1, 0.0);
    const vtkIdType ids[2] = {a, b};
    lines->InsertNextCell(2, ids);
    colours->InsertNextTuple3(255 * rgb[0], 255 * rgb[1], 255 * rgb[2]);
  };
  addSegment(xMin - 2.0, 0.0, xMax + 2.0, 0.0, {0.2, 0.2, 0.2});
  // A step mark where each foot lands: the first frame of each stance.
  for (Side side : kSides)
    for (std::size_t i = 1; i < frames.size(); ++i)
      if (frames[i].leg(side).stance && !frames[i - 1].leg(side).stance) {
        const double x = frames[i].joint(footOf(side)).x;
        addSegment(x, -0.06, x, 0.0, legColour(side));
      }
  vtkNew<vtkPolyData> ground;
  ground->SetPoints(points);
  ground->SetLines(lines);
  ground->GetCellData()->SetScalars(colours);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(ground);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUseCellData();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(2.0);
  actor->GetProperty()->LightingOff();
  return actor;
}

vtkSmartPointer<vtkMatrix4x4> torsoPose(const FrameData& frame) {
  const glm::dvec3 pelvis = frame.joint(Joint::Pelvis);
  const glm::dvec3 neck = frame.joint(Joint::Neck);
  glm::dvec3 up = neck - pelvis;
  const double length = std::max(glm::length(up), 1e-9);
  up /= length;
  const glm::dvec3 heading{std::cos(frame.heading), 0.0, -std::sin(frame.heading)};
  glm::dvec3 lateral = glm::normalize(glm::cross(heading, up)); // walker's right
  const glm::dvec3 forward = glm::cross(up, lateral);
  const glm::dvec3 centre = 0.5 * (pelvis + neck);
  auto pose = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int row = 0; row < 3; ++row) {
    pose->SetElement(row, 0, forward[row]);
    pose->SetElement(row, 1, up[row]);
    pose->SetElement(row, 2, lateral[row]);
    pose->SetElement(row, 3, centre[row]);
  }
  return pose;
}

} // namespace gaitscope::views::detail
