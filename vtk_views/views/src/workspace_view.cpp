#include "gaitscope_views/workspace_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkCoordinate.h>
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
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "colour_bar.h"
#include "ellipse_overlay.h"
#include "gaitscope/solver/kinematics.h"
#include "gaitscope_views/text_layout.h"
#include "knee_colour_map.h"
#include "plot_axes.h"
#include "view_support.h"
#include "viewport_snapshot.h"
#include "workspace_parts.h"
#include "world_overlay.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace gaitscope::views {
namespace {
constexpr double kRingZ = 0.25, kBandZ = 0.3, kPathZ = 0.4;
constexpr double kMarkerRadius = 0.025; // metres

} // namespace

struct WorkspaceView::Impl {
  std::span<const FrameData> frames;
  LegGeometry leg;
  double threshold = 0.0;
  double extent = 1.0; // half-size of the map, metres
  int current = 0;

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkImageData> field;
  vtkNew<vtkPolyData> bandEdges; // dashed circles |sin ζ| = threshold, over the rings
  std::array<vtkNew<vtkPolyData>, 2> paths;
  std::array<vtkNew<vtkPolyData>, 2> legLines;
  vtkSmartPointer<vtkColorTransferFunction> kneeColours; // the ellipses' |sin ζ| colours
  vtkSmartPointer<vtkTextActor> title, note, scaleLabel;
  std::unique_ptr<detail::PlotAxes> axes;
  std::unique_ptr<detail::ColourBar> bar;
  std::unique_ptr<ResizeHook> resize;
  // The field, rings, paths, axes and labels are the same picture from frame to frame:
  // drawn once, then restored from a snapshot; the legs, feet and ellipses are overlays.
  std::unique_ptr<detail::ViewportSnapshot> snapshot;
  std::array<std::unique_ptr<detail::WorldDisc>, 2> markers;
  std::unique_ptr<detail::EllipseOverlay> ellipses; // both feet

  void build(const GaitModel& model);
  void buildField();
  void addRing(double radius);
  void addScaleBar();
  void fillPaths();
  void updateBand();
  void layout(int width, int height);
  void update();
  std::pair<double, double> bandRadii() const { return detail::bandEdgeRadii(leg, threshold); }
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

  addRing(leg.upper + leg.lower);
  addRing(std::abs(leg.upper - leg.lower));
  // The band edges lie within a few millimetres of the rings at small thresholds: drawn
  // dashed and above them, so both are seen at every threshold.
  vtkNew<vtkPolyDataMapper> bandMapper;
  bandMapper->SetInputData(bandEdges);
  vtkNew<vtkActor> bandActor;
  bandActor->SetMapper(bandMapper);
  bandActor->SetPosition(0.0, 0.0, kBandZ);
  bandActor->GetProperty()->SetColor(detail::kSingularColour[0], detail::kSingularColour[1],
                                     detail::kSingularColour[2]);
  bandActor->GetProperty()->SetLineWidth(2.5);
  bandActor->GetProperty()->LightingOff();
  renderer->AddActor(bandActor);

  for (Side side : detail::kSides) {
    const auto& rgb = detail::legColour(side);
    vtkNew<vtkPolyDataMapper> pathMapper;
    pathMapper->SetInputData(paths[static_cast<std::size_t>(side)]);
    vtkNew<vtkActor> pathActor;
    pathActor->SetMapper(pathMapper);
    pathActor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
    pathActor->GetProperty()->SetLineWidth(1.5);
    pathActor->GetProperty()->LightingOff();
    renderer->AddActor(pathActor);
  }
  fillPaths();
  addScaleBar();

  bar = std::make_unique<detail::ColourBar>(
      renderer, colours, 0.0, top, std::vector<double>{0.0, 0.5 * top, top}, "|det J| (m\xc2\xb2)");
  axes = std::make_unique<detail::PlotAxes>(renderer);
  axes->setTicks({-extent, extent, 0.25, "forward of hip (m)"},
                 {-extent, extent, 0.25, "up from hip (m)"});
  title = detail::makeTitle();
  renderer->AddActor2D(title);
  note = detail::makeText(11);
  note->GetTextProperty()->SetVerticalJustificationToTop();
  renderer->AddActor2D(note);
  resize = std::make_unique<ResizeHook>(renderer, [this](int w, int h) { layout(w, h); });
  updateBand();

  snapshot = std::make_unique<detail::ViewportSnapshot>(renderer);
  snapshot->addStaticPropsSoFar();
  kneeColours = detail::makeKneeColourMap(threshold);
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
  ellipses = std::make_unique<detail::EllipseOverlay>();
  renderer->AddActor2D(ellipses->actor());
  for (Side side : detail::kSides) {
    const auto s = static_cast<std::size_t>(side);
    markers[s] = std::make_unique<detail::WorldDisc>(kMarkerRadius);
    renderer->AddActor2D(markers[s]->actor());
  }
}

void WorkspaceView::Impl::fillPaths() {
  for (Side side : detail::kSides) {
    const auto s = static_cast<std::size_t>(side);
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> line;
    line->InsertNextCell(static_cast<vtkIdType>(frames.size()));
    for (const FrameData& f : frames) {
      const glm::dvec2 foot = detail::footRelativeToHipSagittal(f, side);
      line->InsertCellPoint(points->InsertNextPoint(foot.x, foot.y, kPathZ));
    }
    paths[s]->SetPoints(points);
    paths[s]->SetLines(line);
    paths[s]->Modified();
  }
}

void WorkspaceView::Impl::addScaleBar() {
  // "1 m/s" at the ellipses' scale, in the map's lower right corner.
  scaleLabel = detail::addScaleBar(renderer, {extent - 0.06, -extent + 0.08});
}

void WorkspaceView::Impl::buildField() {
  const int n = static_cast<int>(std::lround(2.0 * extent / kSampleStep)) + 1;
  field->SetDimensions(n, n, 1);
  field->SetOrigin(-extent, -extent, 0.0);
  field->SetSpacing(kSampleStep, kSampleStep, 1.0);
  vtkNew<vtkDoubleArray> absDetJ;
  absDetJ->SetName("absDetJ");
  absDetJ->SetNumberOfTuples(static_cast<vtkIdType>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const vtkIdType id = static_cast<vtkIdType>(j) * n + i;
      const double r = std::hypot(-extent + i * kSampleStep, -extent + j * kSampleStep);
      const auto zeta = detail::kneeFlexionForReach(leg, r);
      absDetJ->SetValue(id, zeta ? std::abs(jacobianDeterminant(leg, *zeta))
                                 : std::numeric_limits<double>::quiet_NaN());
    }
  field->GetPointData()->SetScalars(absDetJ);
}

void WorkspaceView::Impl::addRing(double radius) {
  vtkNew<vtkRegularPolygonSource> ring;
  ring->SetNumberOfSides(180);
  ring->SetRadius(std::max(radius, 0.004)); // u = L folds to a point: keep it visible
  ring->SetCenter(0.0, 0.0, kRingZ);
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

void WorkspaceView::Impl::updateBand() {
  detail::fillBandEdges(bandEdges, leg, threshold);
  if (snapshot)
    snapshot->invalidate();
  if (resize)
    resize->invalidate(); // the note names the threshold
}

void WorkspaceView::Impl::layout(int width, int height) {
  using namespace detail;
  const int titleFont = scaledFontSize(kTitleFont, kTitleFloor, height);
  const int noteFont = scaledFontSize(kNoteFont, kNoteFloor, height);
  const int labelFont = scaledFontSize(kLabelFont, kLabelFloor, height);
  const int textWidth = width - 2 * kPadPixels;
  title->GetTextProperty()->SetFontSize(titleFont);
  const int titleHeight = fitText(
      title, {"Foot workspace around the hip, |det J|", "Foot workspace, |det J|", "Workspace"},
      textWidth);
  placeText(title, kPadPixels, height - kPadPixels);
  note->GetTextProperty()->SetFontSize(noteFont);
  char longNote[200], shortNote[120], shortest[80];
  std::snprintf(longNote, sizeof longNote,
                "red rings: det J = 0 (r = u + L straight, |u \xe2\x88\x92 L| folded)\n"
                "orange dashes: band |sin \xce\xb6| < %.3g; ellipses: foot velocity at 1 rad/s",
                threshold);
  std::snprintf(shortNote, sizeof shortNote,
                "red: det J = 0 (straight, folded)\norange: |sin \xce\xb6| < %.3g; "
                "ellipse: foot velocity",
                threshold);
  std::snprintf(shortest, sizeof shortest, "red: det J = 0; orange: |sin \xce\xb6| < %.3g",
                threshold);
  const int noteHeight = fitText(note, {longNote, shortNote, shortest}, textWidth);
  placeText(note, kPadPixels, height - kPadPixels - titleHeight - 2);
  scaleLabel->GetTextProperty()->SetFontSize(labelFont);
  const PlotAxes::Margins margins = axes->layout(labelFont, noteFont);
  const int barWidth = bar->layout(labelFont);
  const int top = kPadPixels + titleHeight + 2 + noteHeight + kPadPixels;
  const int right = kPadPixels + barWidth + kPadPixels;
  const double perPixel = frameRectangle(renderer, -extent, extent, -extent, extent, width, height,
                                         kPadPixels + margins.left, right + margins.right,
                                         kPadPixels + margins.bottom, top + margins.top);
  axes->setWorldPerPixel(perPixel);
  bar->place(width - kPadPixels, kPadPixels + margins.bottom, height - top);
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
    const LegFrame& l = frame.leg(side);
    detail::Rgb colour;
    kneeColours->GetColor(l.absSinKnee, colour.data());
    ellipses->place(side, detail::ellipseAt({foot.x, foot.y, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0},
                                            leg.upper, leg.lower, l, colour));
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

void WorkspaceView::setFrames(std::span<const FrameData> frames) {
  Impl& d = *impl_;
  d.frames = frames;
  d.fillPaths();
  d.snapshot->invalidate();
  d.current = detail::clampFrame(d.current, frames.size());
  d.update();
}

void WorkspaceView::setFrame(int index) {
  impl_->current = detail::clampFrame(index, impl_->frames.size());
  impl_->update();
}

int WorkspaceView::frame() const {
  return impl_->current;
}

void WorkspaceView::setSingularThreshold(double threshold) {
  Impl& d = *impl_;
  d.threshold = threshold;
  detail::updateKneeColourMap(d.kneeColours, threshold);
  d.updateBand();
  d.update();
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

std::pair<double, double> WorkspaceView::bandEdgeRadii() const {
  return impl_->bandRadii();
}

DrawnEllipse WorkspaceView::velocityEllipse(Side side) const {
  return impl_->ellipses->drawn(side);
}

std::vector<vtkTextActor*> WorkspaceView::textActors() const {
  std::vector<vtkTextActor*> all = impl_->axes->textActors();
  for (vtkTextActor* text : impl_->bar->textActors())
    all.push_back(text);
  for (vtkTextActor* text : {impl_->title.Get(), impl_->note.Get(), impl_->scaleLabel.Get()})
    all.push_back(text);
  return all;
}

} // namespace gaitscope::views
