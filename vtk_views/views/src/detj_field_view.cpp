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
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "gaitscope/kinematics.h"
#include "view_support.h"
#include "viewport_snapshot.h"
#include "world_overlay.h"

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
  vtkSmartPointer<vtkTextActor> bandLabel;
  // Everything but the current points is the same picture from frame to frame: drawn once,
  // then restored from a snapshot; the points are overlays drawn over it.
  std::unique_ptr<detail::ViewportSnapshot> snapshot;
  std::array<std::unique_ptr<detail::WorldDisc>, 2> markers;

  void build(const GaitModel& model);
  void buildField();
  void updateBand();
  void recolour();
  void update();
};

void DetJFieldView::Impl::build(const GaitModel& model) {
  leg = {model.upperLeg(), model.lowerLeg()};
  threshold = model.singularThreshold();
  for (const FrameData& f : frames)
    for (const LegFrame& l : f.legs) {
      // Widen in steps of 20° so the axis labels stay round numbers.
      thetaMin = std::min(thetaMin, 20.0 * std::floor((l.hipAngle * kDegPerRad - 5.0) / 20.0));
      thetaMax = std::max(thetaMax, 20.0 * std::ceil((l.hipAngle * kDegPerRad + 5.0) / 20.0));
      zetaMax = std::max(zetaMax, 20.0 * std::ceil((l.kneeFlexion * kDegPerRad + 5.0) / 20.0));
    }
  renderer->SetBackground(detail::kBackground[0], detail::kBackground[1], detail::kBackground[2]);
  buildField();

  const double extent = leg.upper * leg.lower;
  auto colours = detail::makeDivergingMap(extent);
  // One textured quad (bilinear filtering) instead of a mesh of the grid: the field never
  // changes with the frame, and software GL pays per vertex. The band's tint is blended
  // into the texture (recolour()), so no translucent geometry forces VTK's
  // order-independent transparency passes.
  fieldColourMap = colours;
  fieldRgb->CopyStructure(field);
  fieldRgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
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
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(trajectories[s]);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
    actor->GetProperty()->SetLineWidth(side == Side::Right ? 2.5 : 1.5);
    actor->GetProperty()->LightingOff();
    renderer->AddActor(actor);
  }

  auto bar = detail::makeScalarBar("det J (m\xc2\xb2)");
  bar->SetLookupTable(colours);
  renderer->AddActor2D(bar);
  renderer->AddActor2D(detail::makeHorizontalAxis(
      zetaMin, thetaMin, thetaMax, static_cast<int>(std::lround((thetaMax - thetaMin) / 20.0)) + 1,
      "hip theta (deg)"));
  renderer->AddActor2D(detail::makeVerticalAxis(
      thetaMin, zetaMin, zetaMax, static_cast<int>(std::lround((zetaMax - zetaMin) / 20.0)) + 1,
      "knee zeta (deg)"));
  renderer->AddActor2D(detail::makeTitle("det J = u\xc2\xb7L\xc2\xb7sin zeta over (theta, zeta)"));
  bandLabel = detail::makeSubtitle();
  renderer->AddActor2D(bandLabel);
  detail::frameRectangleOnEveryRender(renderer, thetaMin, thetaMax, zetaMin, zetaMax, 0.23, 0.21,
                                      0.15, 0.16);

  snapshot = std::make_unique<detail::ViewportSnapshot>(renderer);
  snapshot->addStaticPropsSoFar();
  for (Side side : detail::kSides) {
    auto& marker = markers[static_cast<std::size_t>(side)];
    marker = std::make_unique<detail::WorldDisc>(kMarkerRadiusDeg);
    renderer->AddActor2D(marker->actor());
  }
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
  const double edge = std::asin(std::clamp(threshold, 0.0, 1.0)) * kDegPerRad;
  recolour();
  char text[96];
  std::snprintf(text, sizeof text, "singular band |sin zeta| < %.3g (|zeta| < %.2f\xc2\xb0)",
                threshold, edge);
  bandLabel->SetInput(text);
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
