#include "gaitscope_views/workspace_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkContourFilter.h>
#include <vtkDoubleArray.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageMapToColors.h>
#include <vtkImageMapper3D.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "gaitscope/kinematics.h"
#include "view_support.h"
#include "viewport_snapshot.h"
#include "world_overlay.h"

namespace gaitscope::views {
namespace {
constexpr double kContourZ = 0.2, kPathZ = 0.4;
constexpr double kMarkerRadius = 0.025; // metres

/// Knee flexion that puts the foot at distance r from the hip (law of cosines:
/// r² = u² + L² + 2uL cos ζ); nullopt out of reach.
std::optional<double> kneeFlexionForReach(const LegGeometry& leg, double r) {
  const double cosZeta =
      (r * r - leg.upper * leg.upper - leg.lower * leg.lower) / (2.0 * leg.upper * leg.lower);
  if (cosZeta > 1.0 || cosZeta < -1.0)
    return std::nullopt;
  return std::acos(cosZeta);
}
} // namespace

struct WorkspaceView::Impl {
  std::span<const FrameData> frames;
  LegGeometry leg;
  double threshold = 0.0;
  double extent = 1.0; // half-size of the map, metres
  int current = 0;

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkImageData> field;
  vtkNew<vtkContourFilter> bandContour;
  std::array<vtkNew<vtkPolyData>, 2> paths;
  std::array<vtkNew<vtkPolyData>, 2> legLines;
  // The field, rings, paths, axes and labels are the same picture from frame to frame:
  // drawn once, then restored from a snapshot; the legs and feet are overlays over it.
  std::unique_ptr<detail::ViewportSnapshot> snapshot;
  std::array<std::unique_ptr<detail::WorldDisc>, 2> markers;

  void build(const GaitModel& model);
  void buildField();
  void addRing(double radius);
  void update();
};

void WorkspaceView::Impl::build(const GaitModel& model) {
  leg = {model.upperLeg(), model.lowerLeg()};
  threshold = model.singularThreshold();
  extent = 0.25 * std::ceil(4.0 * 1.05 * (leg.upper + leg.lower)); // round axis labels
  renderer->SetBackground(detail::kBackground[0], detail::kBackground[1], detail::kBackground[2]);
  buildField();

  // Orange where |det J| = 0 (singular), through pale yellow, to blue (well conditioned).
  vtkNew<vtkColorTransferFunction> colours;
  const double top = leg.upper * leg.lower;
  colours->AddRGBPoint(0.0, detail::kSingularColour[0], detail::kSingularColour[1],
                       detail::kSingularColour[2]);
  colours->AddRGBPoint(0.35 * top, 0.98, 0.95, 0.80);
  colours->AddRGBPoint(top, 0.20, 0.35, 0.70);
  colours->SetNanColor(0.85, 0.85, 0.85); // out of reach
  // One textured quad (colours mapped once, bilinear texture filtering) instead of a mesh
  // of the grid: the field never changes with the frame, and software GL pays per vertex.
  vtkNew<vtkImageMapToColors> fieldColours;
  fieldColours->SetInputData(field);
  fieldColours->SetLookupTable(colours);
  fieldColours->SetOutputFormatToRGB();
  vtkNew<vtkImageActor> fieldActor;
  fieldActor->GetMapper()->SetInputConnection(fieldColours->GetOutputPort());
  fieldActor->InterpolateOn();
  renderer->AddActor(fieldActor);

  bandContour->SetInputData(field);
  bandContour->SetValue(0, threshold);
  bandContour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
                                      "absSinKnee");
  vtkNew<vtkPolyDataMapper> contourMapper;
  contourMapper->SetInputConnection(bandContour->GetOutputPort());
  contourMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> contourActor;
  contourActor->SetMapper(contourMapper);
  contourActor->SetPosition(0.0, 0.0, kContourZ);
  contourActor->GetProperty()->SetColor(detail::kSingularColour[0], detail::kSingularColour[1],
                                        detail::kSingularColour[2]);
  contourActor->GetProperty()->SetLineWidth(1.0);
  contourActor->GetProperty()->LightingOff();
  renderer->AddActor(contourActor);
  addRing(leg.upper + leg.lower);
  addRing(std::abs(leg.upper - leg.lower));

  for (Side side : detail::kSides) {
    const auto s = static_cast<std::size_t>(side);
    const auto& rgb = detail::legColour(side);
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> line;
    line->InsertNextCell(static_cast<vtkIdType>(frames.size()));
    for (const FrameData& f : frames) {
      const glm::dvec2 foot = detail::footRelativeToHipSagittal(f, side);
      line->InsertCellPoint(points->InsertNextPoint(foot.x, foot.y, kPathZ));
    }
    paths[s]->SetPoints(points);
    paths[s]->SetLines(line);
    vtkNew<vtkPolyDataMapper> pathMapper;
    pathMapper->SetInputData(paths[s]);
    vtkNew<vtkActor> pathActor;
    pathActor->SetMapper(pathMapper);
    pathActor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
    pathActor->GetProperty()->SetLineWidth(1.5);
    pathActor->GetProperty()->LightingOff();
    renderer->AddActor(pathActor);
  }

  auto bar = detail::makeScalarBar("|det J| (m\xc2\xb2)");
  bar->SetLookupTable(colours);
  renderer->AddActor2D(bar);
  renderer->AddActor2D(detail::makeHorizontalAxis(-extent, -extent, extent,
                                                  static_cast<int>(std::lround(4.0 * extent)) + 1,
                                                  "forward of hip (m)"));
  renderer->AddActor2D(detail::makeVerticalAxis(-extent, -extent, extent,
                                                static_cast<int>(std::lround(4.0 * extent)) + 1,
                                                "up from hip (m)"));
  renderer->AddActor2D(detail::makeTitle("Foot workspace around the hip, |det J|"));
  auto note = detail::makeSubtitle();
  note->SetInput("rings: r = u+L (straight), |u-L| (folded): det J = 0");
  renderer->AddActor2D(note);
  detail::frameRectangleOnEveryRender(renderer, -extent, extent, -extent, extent, 0.23, 0.21, 0.15,
                                      0.16);

  snapshot = std::make_unique<detail::ViewportSnapshot>(renderer);
  snapshot->addStaticPropsSoFar();
  for (Side side : detail::kSides) {
    const auto s = static_cast<std::size_t>(side);
    const auto& rgb = detail::legColour(side);
    vtkNew<vtkPoints> legPoints;
    legPoints->SetNumberOfPoints(3);
    vtkNew<vtkCellArray> legCell;
    const vtkIdType ids[3] = {0, 1, 2};
    legCell->InsertNextCell(3, ids);
    legLines[s]->SetPoints(legPoints);
    legLines[s]->SetLines(legCell);
    auto legActor = detail::makeWorldOverlay(legLines[s]);
    legActor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
    legActor->GetProperty()->SetLineWidth(3.0);
    renderer->AddActor2D(legActor);
  }
  for (Side side : detail::kSides) {
    auto& marker = markers[static_cast<std::size_t>(side)];
    marker = std::make_unique<detail::WorldDisc>(kMarkerRadius);
    renderer->AddActor2D(marker->actor());
  }
}

void WorkspaceView::Impl::buildField() {
  const int n = static_cast<int>(std::lround(2.0 * extent / kSampleStep)) + 1;
  field->SetDimensions(n, n, 1);
  field->SetOrigin(-extent, -extent, 0.0);
  field->SetSpacing(kSampleStep, kSampleStep, 1.0);
  vtkNew<vtkDoubleArray> absDetJ;
  absDetJ->SetName("absDetJ");
  absDetJ->SetNumberOfTuples(static_cast<vtkIdType>(n) * n);
  vtkNew<vtkDoubleArray> absSin; // 0 out of reach, so the band contour closes at the rims
  absSin->SetName("absSinKnee");
  absSin->SetNumberOfTuples(static_cast<vtkIdType>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const vtkIdType id = static_cast<vtkIdType>(j) * n + i;
      const double r = std::hypot(-extent + i * kSampleStep, -extent + j * kSampleStep);
      const auto zeta = kneeFlexionForReach(leg, r);
      const double value = zeta ? std::abs(jacobianDeterminant(leg, *zeta))
                                : std::numeric_limits<double>::quiet_NaN();
      absDetJ->SetValue(id, value);
      absSin->SetValue(id, zeta ? value / (leg.upper * leg.lower) : 0.0);
    }
  field->GetPointData()->SetScalars(absDetJ);
  field->GetPointData()->AddArray(absSin);
}

void WorkspaceView::Impl::addRing(double radius) {
  vtkNew<vtkRegularPolygonSource> ring;
  ring->SetNumberOfSides(180);
  ring->SetRadius(std::max(radius, 0.004)); // u = L folds to a point: keep it visible
  ring->SetCenter(0.0, 0.0, kContourZ + 0.05);
  ring->GeneratePolygonOff();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(ring->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.75, 0.0, 0.0);
  actor->GetProperty()->SetLineWidth(2.5);
  actor->GetProperty()->LightingOff();
  renderer->AddActor(actor);
}

void WorkspaceView::Impl::update() {
  if (frames.empty())
    return;
  const FrameData& frame = frames[static_cast<std::size_t>(current)];
  for (Side side : detail::kSides) {
    const auto s = static_cast<std::size_t>(side);
    const glm::dvec2 knee = detail::kneeRelativeToHipSagittal(frame, side);
    const glm::dvec2 foot = detail::footRelativeToHipSagittal(frame, side);
    vtkPoints* points = legLines[s]->GetPoints();
    points->SetPoint(0, 0.0, 0.0, 0.0);
    points->SetPoint(1, knee.x, knee.y, 0.0);
    points->SetPoint(2, foot.x, foot.y, 0.0);
    points->Modified();
    legLines[s]->Modified();
    const bool singular = detail::isSingular(frame, side, threshold);
    markers[s]->place(foot, singular ? 1.6 : 1.0,
                      singular ? detail::kSingularColour : detail::legColour(side));
  }
}

WorkspaceView::WorkspaceView(std::span<const FrameData> frames, const GaitModel& model)
    : impl_(std::make_unique<Impl>()) {
  impl_->frames = frames;
  impl_->build(model);
  impl_->update();
}

WorkspaceView::~WorkspaceView() = default;

vtkRenderer* WorkspaceView::renderer() const {
  return impl_->renderer;
}

void WorkspaceView::setFrame(int index) {
  impl_->current = detail::clampFrame(index, impl_->frames.size());
  impl_->update();
}

int WorkspaceView::frame() const {
  return impl_->current;
}

void WorkspaceView::setSingularThreshold(double threshold) {
  impl_->threshold = threshold;
  impl_->bandContour->SetValue(0, threshold);
  impl_->snapshot->invalidate();
  impl_->update();
}

bool WorkspaceView::fieldCovers(double x, double y) const {
  return detail::imageCovers(impl_->field, x, y);
}

double WorkspaceView::fieldValueAt(double forward, double up) const {
  const vtkIdType id = impl_->field->FindPoint(forward, up, 0.0);
  if (id < 0)
    return std::numeric_limits<double>::quiet_NaN();
  return impl_->field->GetPointData()->GetArray("absDetJ")->GetTuple1(id);
}

int WorkspaceView::footPathPointCount(Side side) const {
  return static_cast<int>(impl_->paths[static_cast<std::size_t>(side)]->GetNumberOfPoints());
}

glm::dvec2 WorkspaceView::currentFootPosition(Side side) const {
  return impl_->markers[static_cast<std::size_t>(side)]->centre();
}

std::pair<double, double> WorkspaceView::ringRadii() const {
  return {std::abs(impl_->leg.upper - impl_->leg.lower), impl_->leg.upper + impl_->leg.lower};
}

} // namespace gaitscope::views
