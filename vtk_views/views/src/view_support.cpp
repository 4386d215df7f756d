#include "view_support.h"

#include "gaitscope_views/text_layout.h"

#include <algorithm>
#include <cmath>

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkCoordinate.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

using namespace gaitscope::solver;

namespace gaitscope::views::detail {
namespace {

glm::dvec2 toSagittal(const glm::dvec3& offset, double heading) {
  // Rotating +x by `heading` about +y gives (cos h, 0, −sin h): the walker's forward.
  const glm::dvec3 forward{std::cos(heading), 0.0, -std::sin(heading)};
  return {offset.x * forward.x + offset.z * forward.z, offset.y};
}

} // namespace

bool imageCovers(vtkImageData* image, double x, double y) {
  double bounds[6];
  image->GetBounds(bounds);
  return x >= bounds[0] && x <= bounds[1] && y >= bounds[2] && y <= bounds[3];
}

glm::dvec2 footRelativeToHipSagittal(const FrameData& frame, Side side) {
  const Joint hip = side == Side::Right ? Joint::HipR : Joint::HipL;
  const Joint foot = side == Side::Right ? Joint::FootR : Joint::FootL;
  return toSagittal(frame.joint(foot) - frame.joint(hip), frame.heading);
}

glm::dvec2 kneeRelativeToHipSagittal(const FrameData& frame, Side side) {
  const Joint hip = side == Side::Right ? Joint::HipR : Joint::HipL;
  const Joint knee = side == Side::Right ? Joint::KneeR : Joint::KneeL;
  return toSagittal(frame.joint(knee) - frame.joint(hip), frame.heading);
}

vtkSmartPointer<vtkTextActor> makeText(int fontSize, bool bold) {
  auto text = vtkSmartPointer<vtkTextActor>::New();
  text->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  vtkTextProperty* property = text->GetTextProperty();
  applyFont(property, bold ? Font::SansBold : Font::Sans);
  property->SetFontSize(fontSize);
  property->SetColor(kTextColour[0], kTextColour[1], kTextColour[2]);
  return text;
}

vtkSmartPointer<vtkTextActor> makeTitle() {
  auto text = makeText(14, true);
  text->GetTextProperty()->SetVerticalJustificationToTop();
  return text;
}

void placeText(vtkTextActor* text, int x, int y) {
  text->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  text->SetPosition(x, y);
}

double frameRectangle(vtkRenderer* renderer, double xMin, double xMax, double yMin, double yMax,
                      int width, int height, int marginLeft, int marginRight, int marginBottom,
                      int marginTop) {
  const double usableX = std::max(1, width - marginLeft - marginRight);
  const double usableY = std::max(1, height - marginBottom - marginTop);
  const double perPixel = std::max((xMax - xMin) / usableX, (yMax - yMin) / usableY);
  // The rectangle's centre at the centre of the usable area.
  const double centreX =
      0.5 * (xMin + xMax) - (marginLeft + 0.5 * usableX - 0.5 * width) * perPixel;
  const double centreY =
      0.5 * (yMin + yMax) - (marginBottom + 0.5 * usableY - 0.5 * height) * perPixel;
  const double scale = 0.5 * height * perPixel;
  vtkCamera* camera = renderer->GetActiveCamera();
  const double* focal = camera->GetFocalPoint();
  if (camera->GetParallelProjection() && focal[0] == centreX && focal[1] == centreY &&
      camera->GetParallelScale() == scale)
    return perPixel; // unchanged: leave the camera's MTime alone so 2D actors keep their layout
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(centreX, centreY, 0.0);
  camera->SetPosition(centreX, centreY, 10.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(scale);
  camera->SetClippingRange(1.0, 20.0);
  return perPixel;
}

vtkSmartPointer<vtkColorTransferFunction> makeDivergingMap(double extent) {
  auto map = vtkSmartPointer<vtkColorTransferFunction>::New();
  map->SetColorSpaceToDiverging();
  map->AddRGBPoint(-extent, 0.23, 0.30, 0.75);
  map->AddRGBPoint(0.0, 0.87, 0.87, 0.87);
  map->AddRGBPoint(extent, 0.71, 0.02, 0.15);
  return map;
}

} // namespace gaitscope::views::detail
