#include "view_support.h"

#include <algorithm>
#include <cmath>

#include <vtkAxisActor2D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkCoordinate.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace gaitscope::views::detail {
namespace {

glm::dvec2 toSagittal(const glm::dvec3& offset, double heading) {
  // Rotating +x by `heading` about +y gives (cos h, 0, −sin h): the walker's forward.
  const glm::dvec3 forward{std::cos(heading), 0.0, -std::sin(heading)};
  return {offset.x * forward.x + offset.z * forward.z, offset.y};
}

struct FramingRequest {
  double xMin, xMax, yMin, yMax;
  double marginLeft, marginRight, marginBottom, marginTop;
};

void frameOnRender(vtkObject* caller, unsigned long, void* clientData, void*) {
  auto* renderer = static_cast<vtkRenderer*>(caller);
  const auto& r = *static_cast<FramingRequest*>(clientData);
  // The viewport's own pixel size (GetAspect() can be stale at StartEvent).
  const int* pixels = renderer->GetSize();
  const double aspect = pixels[1] > 0 ? static_cast<double>(pixels[0]) / pixels[1] : 1.0;
  const double usableX = 1.0 - r.marginLeft - r.marginRight;
  const double usableY = 1.0 - r.marginBottom - r.marginTop;
  const double visibleHeight =
      std::max((r.yMax - r.yMin) / usableY, (r.xMax - r.xMin) / (usableX * aspect));
  const double visibleWidth = aspect * visibleHeight;
  const double centreX =
      0.5 * (r.xMin + r.xMax) - (r.marginLeft + 0.5 * usableX - 0.5) * visibleWidth;
  const double centreY =
      0.5 * (r.yMin + r.yMax) - (r.marginBottom + 0.5 * usableY - 0.5) * visibleHeight;
  vtkCamera* camera = renderer->GetActiveCamera();
  const double* focal = camera->GetFocalPoint();
  if (camera->GetParallelProjection() && focal[0] == centreX && focal[1] == centreY &&
      camera->GetParallelScale() == 0.5 * visibleHeight)
    return; // unchanged: leave the camera's MTime alone so 2D actors keep their layout
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(centreX, centreY, 0.0);
  camera->SetPosition(centreX, centreY, 10.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(0.5 * visibleHeight);
  camera->SetClippingRange(1.0, 20.0);
}

vtkSmartPointer<vtkAxisActor2D> makeAxis(double x1, double y1, double x2, double y2, double from,
                                         double to, int labels, const std::string& title) {
  auto axis = vtkSmartPointer<vtkAxisActor2D>::New();
  axis->GetPositionCoordinate()->SetCoordinateSystemToWorld();
  axis->GetPositionCoordinate()->SetValue(x1, y1, 0.0);
  axis->GetPosition2Coordinate()->SetCoordinateSystemToWorld();
  axis->GetPosition2Coordinate()->SetValue(x2, y2, 0.0);
  axis->SetRange(from, to);
  axis->SetNumberOfLabels(labels);
  axis->AdjustLabelsOff();
  axis->SetTitle(title.c_str());
  axis->SetLabelFormat("%g");
  axis->SetFontFactor(0.9);
  axis->SetLabelFactor(0.8);
  axis->GetProperty()->SetColor(kTextColour[0], kTextColour[1], kTextColour[2]);
  for (vtkTextProperty* text : {axis->GetTitleTextProperty(), axis->GetLabelTextProperty()}) {
    text->SetColor(kTextColour[0], kTextColour[1], kTextColour[2]);
    text->SetFontFamilyToArial();
    text->ShadowOff();
    text->ItalicOff();
  }
  axis->GetTitleTextProperty()->BoldOff();
  return axis;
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

vtkSmartPointer<vtkTextActor> makeText(double x, double y, int fontSize, bool bold) {
  auto text = vtkSmartPointer<vtkTextActor>::New();
  text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  text->SetPosition(x, y);
  vtkTextProperty* property = text->GetTextProperty();
  property->SetFontFamilyToArial();
  property->SetFontSize(fontSize);
  property->SetBold(bold);
  property->ShadowOff();
  property->SetColor(kTextColour[0], kTextColour[1], kTextColour[2]);
  return text;
}

vtkSmartPointer<vtkTextActor> makeTitle(const std::string& title) {
  auto text = makeText(0.01, 0.99, 14, true);
  text->GetTextProperty()->SetVerticalJustificationToTop();
  text->SetInput(title.c_str());
  return text;
}

vtkSmartPointer<vtkTextActor> makeSubtitle() {
  auto text = makeText(0.0, 0.0, 11);
  vtkNew<vtkCoordinate> topLeft;
  topLeft->SetCoordinateSystemToNormalizedViewport();
  topLeft->SetValue(0.0, 1.0);
  text->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  text->GetPositionCoordinate()->SetReferenceCoordinate(topLeft);
  text->GetPositionCoordinate()->SetValue(6.0, -22.0); // below the 14-pixel title
  text->GetTextProperty()->SetVerticalJustificationToTop();
  return text;
}

vtkSmartPointer<vtkScalarBarActor> makeScalarBar(const std::string& title) {
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetTitle(title.c_str());
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%-#5.2g");
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->GetPositionCoordinate()->SetValue(0.83, 0.12);
  bar->SetWidth(0.12);
  bar->SetHeight(0.74);
  bar->SetBarRatio(0.3);
  bar->UnconstrainedFontSizeOn();
  for (vtkTextProperty* text : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    text->SetColor(kTextColour[0], kTextColour[1], kTextColour[2]);
    text->SetFontFamilyToArial();
    text->ShadowOff();
    text->ItalicOff();
    text->SetFontSize(11);
  }
  return bar;
}

void frameRectangleOnEveryRender(vtkRenderer* renderer, double xMin, double xMax, double yMin,
                                 double yMax, double marginLeft, double marginRight,
                                 double marginBottom, double marginTop) {
  vtkNew<vtkCallbackCommand> command;
  command->SetCallback(frameOnRender);
  auto* request =
      new FramingRequest{xMin, xMax, yMin, yMax, marginLeft, marginRight, marginBottom, marginTop};
  command->SetClientData(request);
  command->SetClientDataDeleteCallback(
      [](void* data) { delete static_cast<FramingRequest*>(data); });
  renderer->AddObserver(vtkCommand::StartEvent, command);
  frameOnRender(renderer, 0, request, nullptr); // usable before the first render, too
}

vtkSmartPointer<vtkActor2D> makeHorizontalAxis(double y, double xMin, double xMax, int labels,
                                               const std::string& title) {
  return makeAxis(xMin, y, xMax, y, xMin, xMax, labels, title);
}

vtkSmartPointer<vtkActor2D> makeVerticalAxis(double x, double yMin, double yMax, int labels,
                                             const std::string& title) {
  // Drawn top to bottom so the labels land on the left (vtkAxisActor2D puts them on the
  // right-hand side of its direction), as vtkXYPlotActor does.
  return makeAxis(x, yMax, x, yMin, yMax, yMin, labels, title);
}

vtkSmartPointer<vtkActor2D> makeHorizontalValueAxis(double y, double xMin, double xMax, double from,
                                                    double to, int labels,
                                                    const std::string& title) {
  return makeAxis(xMin, y, xMax, y, from, to, labels, title);
}

vtkSmartPointer<vtkActor2D> makeVerticalValueAxis(double x, double yMin, double yMax, double from,
                                                  double to, int labels, const std::string& title) {
  return makeAxis(x, yMax, x, yMin, to, from, labels, title);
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
