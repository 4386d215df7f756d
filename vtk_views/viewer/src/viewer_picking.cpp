#include "viewer_picking.h"

#include <cmath>
#include <limits>

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>

using namespace gaitscope::solver;

namespace gaitscope::views::detail {

std::array<double, 3> worldToDisplay(vtkRenderer* renderer, double x, double y, double z) {
  renderer->SetWorldPoint(x, y, z, 1.0);
  renderer->WorldToDisplay();
  const double* d = renderer->GetDisplayPoint();
  return {d[0], d[1], d[2]};
}

std::optional<std::array<double, 2>> displayToWorldXY(vtkRenderer* renderer, int x, int y) {
  if (!renderer->IsInViewport(x, y))
    return std::nullopt;
  // Parallel projection looking along −z: any depth gives the same (x, y).
  renderer->SetDisplayPoint(x, y, 0.0);
  renderer->DisplayToWorld();
  const double* w = renderer->GetWorldPoint();
  if (w[3] == 0.0)
    return std::nullopt;
  return std::array<double, 2>{w[0] / w[3], w[1] / w[3]};
}

std::optional<Joint> nearestJoint(vtkRenderer* skeleton, const FrameData& frame, DisplayMode mode,
                                  int x, int y, double maxPixels) {
  if (!skeleton->IsInViewport(x, y))
    return std::nullopt;
  std::optional<Joint> best;
  double bestDistance = std::numeric_limits<double>::infinity(), bestDepth = 0.0;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const auto joint = static_cast<Joint>(j);
    // Legs mode draws the pelvis and the legs only (the first seven joints).
    if (mode == DisplayMode::Legs && j > index(Joint::FootL))
      continue;
    const glm::dvec3& p = frame.joints[j];
    const auto d = worldToDisplay(skeleton, p.x, p.y, p.z);
    const double distance = std::hypot(d[0] - x, d[1] - y);
    if (distance > maxPixels)
      continue;
    // Within half a pixel the joints overlap on screen: the one nearer the camera wins.
    const bool overlapping = std::abs(distance - bestDistance) < 0.5;
    if ((overlapping && d[2] < bestDepth) || (!overlapping && distance < bestDistance)) {
      best = joint;
      bestDistance = distance;
      bestDepth = d[2];
    }
  }
  return best;
}

double ChartPlotArea::percentAt(double displayX) const {
  return minPercent + (displayX - left) / (right - left) * (maxPercent - minPercent);
}

double ChartPlotArea::displayXAt(double percent) const {
  return left + (percent - minPercent) / (maxPercent - minPercent) * (right - left);
}

std::optional<ChartPlotArea> chartPlotArea(vtkRenderer* chartRenderer) {
  vtkPropCollection* props = chartRenderer->GetViewProps();
  props->InitTraversal();
  while (vtkProp* prop = props->GetNextProp()) {
    auto* actor = vtkContextActor::SafeDownCast(prop);
    if (!actor || !actor->GetScene())
      continue;
    vtkContextScene* scene = actor->GetScene();
    for (unsigned int i = 0; i < scene->GetNumberOfItems(); ++i) {
      auto* chart = vtkChartXY::SafeDownCast(scene->GetItem(i));
      if (!chart)
        continue;
      vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
      vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
      // Axis points are in scene pixels, which start at the renderer's viewport origin.
      const int* origin = chartRenderer->GetOrigin();
      ChartPlotArea area;
      area.left = origin[0] + bottom->GetPoint1()[0];
      area.right = origin[0] + bottom->GetPoint2()[0];
      area.bottom = origin[1] + left->GetPoint1()[1];
      area.top = origin[1] + left->GetPoint2()[1];
      area.minPercent = bottom->GetMinimum();
      area.maxPercent = bottom->GetMaximum();
      if (!(area.right > area.left) || !(area.top > area.bottom))
        return std::nullopt; // not laid out yet (no render)
      return area;
    }
  }
  return std::nullopt;
}

} // namespace gaitscope::views::detail
