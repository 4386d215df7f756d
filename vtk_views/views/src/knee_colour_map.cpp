#include "knee_colour_map.h"

#include <algorithm>

namespace gaitscope::views::detail {

vtkSmartPointer<vtkColorTransferFunction> makeKneeColourMap(double threshold) {
  auto map = vtkSmartPointer<vtkColorTransferFunction>::New();
  updateKneeColourMap(map, threshold);
  return map;
}

void updateKneeColourMap(vtkColorTransferFunction* map, double threshold) {
  const double edge = std::clamp(threshold, 1e-4, 0.999);
  map->RemoveAllPoints();
  map->SetColorSpaceToRGB();
  map->AddRGBPoint(0.0, 1.00, 0.35, 0.00);         // straight knee: hot orange
  map->AddRGBPoint(edge, 1.00, 0.80, 0.00);        // band edge: yellow
  map->AddRGBPoint(edge + 1e-4, 0.45, 0.70, 0.45); // just outside: green
  map->AddRGBPoint(1.0, 0.15, 0.30, 0.50);         // fully bent (90°): slate blue
  map->Build();
}

} // namespace gaitscope::views::detail
