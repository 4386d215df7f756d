#include "gaitscope_views/detj_field_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkContourFilter.h>
#include <vtkDoubleArray.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageMapper3D.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "colour_bar.h"
#include "gaitscope/solver/kinematics.h"
#include "gaitscope_views/text_layout.h"
#include "plot_axes.h"
#include "view_support.h"
#include "viewport_snapshot.h"
#include "world_overlay.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace gaitscope::views {
namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kMarkerRadiusDeg = 2.2;
// Depths (world z) that keep the overlays in front of the field under the −z camera.
constexpr double kContourZ = 0.4, kTrajectoryZ = 0.6;
} // namespace

struct DetJFieldView::Impl {
  std::span<const FrameData> frames;
  LegGeometry leg;
  double threshold = 0.0;
  int current = 0;
  double thetaMin = kThetaMinDeg, thetaMax = kThetaMaxDeg;
  double zetaMin = kZetaMinDeg, zetaMax = kZetaMaxDeg;

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkImageData> field;
  vtkNew<vtkContourFilter> bandContour;
  vtkNew<vtkImageData> fieldRgb; // det J through the colour map, band tinted
  vtkSmartPointer<vtkColorTransferFunction> fieldColourMap;
  std::array<vtkNew<vtkPolyData>, 2> trajectories;
  vtkSmartPointer<vtkTextActor> title, bandLabel;
  std::unique_ptr<detail::PlotAxes> axes;
  std::unique_ptr<detail::ColourBar> bar;
  std::unique_ptr<ResizeHook> resize;
  // Everything but the current points is the same picture from frame to frame: drawn once,
  // then restored from a snapshot; the points are overlays drawn over it.
  std::unique_ptr<detail::ViewportSnapshot> snapshot;
  std::array<std::unique_ptr<detail::WorldDisc>, 2> markers;

  void build(const GaitModel& model);
  /// The field's extent from the walk: true when it changed.
  bool fitExtent();
  void buildField();
  void fillTrajectories();
  void updateBand();
  void recolour();
  void layout(int width, int height);
  void update();
};

bool DetJFieldView::Impl::fitExtent() {
  double tMin = kThetaMinDeg, tMax = kThetaMaxDeg, zMax = kZetaMaxDeg;
  for (const FrameData& f : frames)
    for (const LegFrame& l : f.legs) {
      // Widen in steps of 20° so the axis labels stay round numbers.
      tMin = std::min(tMin, 20.0 * std::floor((l.hipAngle * kDegPerRad - 5.0) / 20.0));
      tMax = std::max(tMax, 20.0 * std::ceil((l.hipAngle * kDegPerRad + 5.0) / 20.0));
      zMax = std::max(zMax, 20.0 * std::ceil((l.kneeFlexion * kDegPerRad + 5.0) / 20.0));
    }
  const bool changed = tMin != thetaMin || tMax != thetaMax || zMax != zetaMax;
  thetaMin = tMin;
  thetaMax = tMax;
  zetaMax = zMax;
  return changed;
}

void DetJFieldView::Impl::build(const GaitModel& model) {
  leg = {model.upperLeg(), model.lowerLeg()};
  threshold = model.singularThreshold();
  fitExtent();
  renderer->SetBackground(detail::kBackground[0], detail::kBackground[1], detail::kBackground[2]);
  buildField();

  const double extent = leg.upper * leg.lower;
  auto colours = detail::makeDivergingMap(extent);
  // One textured quad (bilinear filtering) instead of a mesh of the grid: the field never
  // changes with the frame, and software GL pays per vertex. The band's tint is blended
  // into the texture (recolour()), so no translucent geometry forces VTK's
  // order-independent transparency passes.
  fieldColourMap = colours;
  vtkNew<vtkImageActor> fieldActor;
  fieldActor->GetMapper()->SetInputData(fieldRgb);
  fieldActor->InterpolateOn();
  renderer->AddActor(fieldActor);

  // The band: contour of |sin ζ| = threshold, and a translucent tint between the contours.
  bandContour->SetInputData(field);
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
  contourActor->GetProperty()->SetLineWidth(2.0);
  contourActor->GetProperty()->LightingOff();
  renderer->AddActor(contourActor);

  for (Side side : detail::kSides) {
    const auto s = static_cast<std::size_t>(side);
    const auto& rgb = detail::legColour(side);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(trajectories[s]);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
    actor->GetProperty()->SetLineWidth(side == Side::Right ? 2.5 : 1.5);
    actor->GetProperty()->LightingOff();
    renderer->AddActor(actor);
  }
  fillTrajectories();

  bar = std::make_unique<detail::ColourBar>(
      renderer, colours, -extent, extent,
      std::vector<double>{-extent, -0.5 * extent, 0.0, 0.5 * extent, extent}, "det J (m\xc2\xb2)");
  axes = std::make_unique<detail::PlotAxes>(renderer);
  axes->setTicks({thetaMin, thetaMax, 20.0, "hip \xce\xb8 (deg)"},
                 {zetaMin, zetaMax, 20.0, "knee \xce\xb6 (deg)"});
  title = detail::makeTitle();
  renderer->AddActor2D(title);
  bandLabel = detail::makeText(11);
  bandLabel->GetTextProperty()->SetVerticalJustificationToTop();
  renderer->AddActor2D(bandLabel);
  resize = std::make_unique<ResizeHook>(renderer, [this](int w, int h) { layout(w, h); });

  snapshot = std::make_unique<detail::ViewportSnapshot>(renderer);
  snapshot->addStaticPropsSoFar();
  for (Side side : detail::kSides) {
    auto& marker = markers[static_cast<std::size_t>(side)];
    marker = std::make_unique<detail::WorldDisc>(kMarkerRadiusDeg);
    renderer->AddActor2D(marker->actor());
  }
}

void DetJFieldView::Impl::fillTrajectories() {
  for (Side side : detail::kSides) {
    const auto s = static_cast<std::size_t>(side);
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> line;
    line->InsertNextCell(static_cast<vtkIdType>(frames.size()));
    for (const FrameData& f : frames) {
      const LegFrame& l = f.leg(side);
      line->InsertCellPoint(points->InsertNextPoint(l.hipAngle * kDegPerRad,
                                                    l.kneeFlexion * kDegPerRad, kTrajectoryZ));
    }
    trajectories[s]->SetPoints(points);
    trajectories[s]->SetLines(line);
    trajectories[s]->Modified();
  }
}

void DetJFieldView::Impl::layout(int width, int height) {
  using namespace detail;
  const int titleFont = scaledFontSize(kTitleFont, kTitleFloor, height);
  const int noteFont = scaledFontSize(kNoteFont, kNoteFloor, height);
  const int labelFont = scaledFontSize(kLabelFont, kLabelFloor, height);
  const int textWidth = width - 2 * kPadPixels;
  title->GetTextProperty()->SetFontSize(titleFont);
  const int titleHeight =
      fitText(title,
              {"det J = u\xc2\xb7L\xc2\xb7sin \xce\xb6 over (\xce\xb8, \xce\xb6)",
               "det J = u\xc2\xb7L\xc2\xb7sin \xce\xb6", "det J"},
              textWidth);
  placeText(title, kPadPixels, height - kPadPixels);
  bandLabel->GetTextProperty()->SetFontSize(noteFont);
  char full[96], shorter[64];
  std::snprintf(full, sizeof full,
                "singular band |sin \xce\xb6| < %.3g (|\xce\xb6| < %.2f\xc2\xb0)", threshold,
                std::asin(std::clamp(threshold, 0.0, 1.0)) * kDegPerRad);
  std::snprintf(shorter, sizeof shorter, "band |sin \xce\xb6| < %.3g", threshold);
  const int noteHeight = fitText(bandLabel, {full, shorter}, textWidth);
  placeText(bandLabel, kPadPixels, height - kPadPixels - titleHeight - 2);
  const PlotAxes::Margins margins = axes->layout(labelFont, noteFont);
  const int barWidth = bar->layout(labelFont);
  const int top = kPadPixels + titleHeight + 2 + noteHeight + kPadPixels;
  const int right = kPadPixels + barWidth + kPadPixels;
  const double perPixel = frameRectangle(renderer, thetaMin, thetaMax, zetaMin, zetaMax, width,
                                         height, kPadPixels + margins.left, right + margins.right,
                                         kPadPixels + margins.bottom, top + margins.top);
  axes->setWorldPerPixel(perPixel);
  bar->place(width - kPadPixels, kPadPixels + margins.bottom, height - top);
}

void DetJFieldView::Impl::buildField() {
  const int nx = static_cast<int>(std::lround((thetaMax - thetaMin) / kSampleStepDeg)) + 1;
  const int ny = static_cast<int>(std::lround((zetaMax - zetaMin) / kSampleStepDeg)) + 1;
  field->SetDimensions(nx, ny, 1);
  field->SetOrigin(thetaMin, zetaMin, 0.0);
  field->SetSpacing(kSampleStepDeg, kSampleStepDeg, 1.0);
  vtkNew<vtkDoubleArray> detJ;
  detJ->SetName("detJ");
  detJ->SetNumberOfTuples(static_cast<vtkIdType>(nx) * ny);
  vtkNew<vtkDoubleArray> absSin;
  absSin->SetName("absSinKnee");
  absSin->SetNumberOfTuples(static_cast<vtkIdType>(nx) * ny);
  for (int j = 0; j < ny; ++j) {
    const double zeta = (zetaMin + j * kSampleStepDeg) * kRadPerDeg;
    const double value = jacobianDeterminant(leg, zeta); // independent of θ
    for (int i = 0; i < nx; ++i) {
      const vtkIdType id = static_cast<vtkIdType>(j) * nx + i;
      detJ->SetValue(id, value);
      absSin->SetValue(id, std::abs(value) / (leg.upper * leg.lower));
    }
  }
  field->GetPointData()->SetScalars(detJ);
  field->GetPointData()->AddArray(absSin);
  fieldRgb->Initialize();
  fieldRgb->CopyStructure(field);
  fieldRgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
}

void DetJFieldView::Impl::recolour() {
  constexpr double kTint = 0.4; // weight of the band colour inside |sin ζ| < threshold
  auto* detJ = field->GetPointData()->GetArray("detJ");
  auto* absSin = field->GetPointData()->GetArray("absSinKnee");
  auto* rgb = static_cast<unsigned char*>(fieldRgb->GetScalarPointer());
  for (vtkIdType i = 0; i < field->GetNumberOfPoints(); ++i) {
    double colour[3];
    fieldColourMap->GetColor(detJ->GetTuple1(i), colour);
    const bool inBand = absSin->GetTuple1(i) < threshold;
    for (int c = 0; c < 3; ++c) {
      const double value =
          inBand ? (1.0 - kTint) * colour[c] + kTint * detail::kSingularColour[c] : colour[c];
      rgb[3 * i + c] = static_cast<unsigned char>(std::lround(255.0 * std::clamp(value, 0.0, 1.0)));
    }
  }
  fieldRgb->Modified();
}

void DetJFieldView::Impl::updateBand() {
  if (snapshot)
    snapshot->invalidate();
  bandContour->SetValue(0, threshold);
  recolour();
  if (resize)
    resize->invalidate(); // the band's note changes
}

void DetJFieldView::Impl::update() {
  if (frames.empty())
    return;
  const FrameData& frame = frames[static_cast<std::size_t>(current)];
  for (Side side : detail::kSides) {
    const LegFrame& l = frame.leg(side);
    const bool singular = detail::isSingular(frame, side, threshold);
    markers[static_cast<std::size_t>(side)]->place(
        {l.hipAngle * kDegPerRad, l.kneeFlexion * kDegPerRad}, singular ? 1.6 : 1.0,
        singular ? detail::kSingularColour : detail::legColour(side));
  }
}

DetJFieldView::DetJFieldView(std::span<const FrameData> frames, const GaitModel& model)
    : impl_(std::make_unique<Impl>()) {
  impl_->frames = frames;
  impl_->build(model);
  impl_->updateBand();
  impl_->update();
}

DetJFieldView::~DetJFieldView() = default;

vtkRenderer* DetJFieldView::renderer() const {
  return impl_->renderer;
}

void DetJFieldView::setFrames(std::span<const FrameData> frames) {
  Impl& d = *impl_;
  d.frames = frames;
  if (d.fitExtent()) { // a new rectangle: field, axes and framing follow
    d.buildField();
    d.axes->setTicks({d.thetaMin, d.thetaMax, 20.0, "hip \xce\xb8 (deg)"},
                     {d.zetaMin, d.zetaMax, 20.0, "knee \xce\xb6 (deg)"});
    for (vtkTextActor* text : d.axes->textActors())
      d.snapshot->addStaticProp(text);
    d.recolour();
    d.resize->invalidate();
  }
  d.fillTrajectories();
  d.snapshot->invalidate();
  d.current = detail::clampFrame(d.current, frames.size());
  d.update();
}

std::vector<vtkTextActor*> DetJFieldView::textActors() const {
  std::vector<vtkTextActor*> all = impl_->axes->textActors();
  for (vtkTextActor* text : impl_->bar->textActors())
    all.push_back(text);
  all.push_back(impl_->title);
  all.push_back(impl_->bandLabel);
  return all;
}

void DetJFieldView::setFrame(int index) {
  impl_->current = detail::clampFrame(index, impl_->frames.size());
  impl_->update();
}

int DetJFieldView::frame() const {
  return impl_->current;
}

void DetJFieldView::setSingularThreshold(double threshold) {
  impl_->threshold = threshold;
  impl_->updateBand();
  impl_->update();
}

bool DetJFieldView::fieldCovers(double x, double y) const {
  return detail::imageCovers(impl_->field, x, y);
}

double DetJFieldView::fieldValueAt(double thetaDeg, double zetaDeg) const {
  const vtkIdType id = impl_->field->FindPoint(thetaDeg, zetaDeg, 0.0);
  if (id < 0)
    return std::nan("");
  return impl_->field->GetPointData()->GetArray("detJ")->GetTuple1(id);
}

int DetJFieldView::fieldSampleCount() const {
  return static_cast<int>(impl_->field->GetNumberOfPoints());
}

int DetJFieldView::trajectoryPointCount(Side side) const {
  return static_cast<int>(impl_->trajectories[static_cast<std::size_t>(side)]->GetNumberOfPoints());
}

glm::dvec2 DetJFieldView::currentPointDeg(Side side) const {
  return impl_->markers[static_cast<std::size_t>(side)]->centre();
}

std::vector<double> DetJFieldView::bandContourZetaDeg() const {
  impl_->bandContour->Update();
  vtkPolyData* lines = impl_->bandContour->GetOutput();
  std::vector<double> zetas;
  for (vtkIdType i = 0; i < lines->GetNumberOfPoints(); ++i)
    zetas.push_back(lines->GetPoint(i)[1]);
  return zetas;
}

} // namespace gaitscope::views
