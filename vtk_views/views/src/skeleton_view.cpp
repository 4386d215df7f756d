#include "gaitscope_views/skeleton_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkCubeSource.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include "ellipse_overlay.h"
#include "gaitscope/solver/kinematics.h"
#include "gaitscope_views/text_layout.h"
#include "knee_colour_map.h"
#include "skeleton_overlay.h"
#include "skeleton_parts.h"
#include "view_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace gaitscope::views {
namespace {
using detail::Rgb;

constexpr double kJointRadius = 0.035;     // metres (glyph scale 1)
constexpr double kSingularKneeScale = 2.2; // a singular knee is drawn this much larger
constexpr double kFullTubeRadius = 0.03;   // metres
constexpr double kStickTubeRadius = 0.009; // metres

constexpr std::array<Joint, 7> kLegJoints = {Joint::Pelvis, Joint::HipR, Joint::KneeR,
                                             Joint::FootR,  Joint::HipL, Joint::KneeL,
                                             Joint::FootL};

std::vector<Joint> jointsOf(DisplayMode mode) {
  if (mode == DisplayMode::Legs)
    return {kLegJoints.begin(), kLegJoints.end()};
  std::vector<Joint> all;
  for (std::size_t i = 0; i < kJointCount; ++i)
    all.push_back(static_cast<Joint>(i));
  return all;
}

bool isLegBone(std::size_t bone) {
  return bone < 6;
} // kBones lists both legs first

Joint kneeOf(Side side) {
  return side == Side::Right ? Joint::KneeR : Joint::KneeL;
}
Joint footOf(Side side) {
  return side == Side::Right ? Joint::FootR : Joint::FootL;
}

void setRgb(vtkUnsignedCharArray* colours, vtkIdType cell, const Rgb& rgb) {
  colours->SetTuple3(cell, 255.0 * rgb[0], 255.0 * rgb[1], 255.0 * rgb[2]);
}

} // namespace

struct SkeletonView::Impl {
  std::span<const FrameData> frames;
  BodyDimensions body;
  LegGeometry legs;
  double figureHeight = 0.0;
  double threshold = 0.0;
  DisplayMode mode = DisplayMode::Full;
  bool trailsVisible = true;
  int current = 0;

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkPolyData> jointCloud; // glyph input: the mode's joints
  vtkNew<vtkPolyData> bones;      // all 13 joints as points, the mode's bones as lines
  vtkNew<vtkTubeFilter> tubes;
  vtkNew<vtkActor> boneActor;
  vtkNew<vtkActor> jointActor;
  vtkNew<vtkActor> torsoActor;
  vtkNew<vtkActor> headActor;
  std::unique_ptr<detail::FootTrails> trails; // each foot's path up to the current frame
  vtkSmartPointer<vtkColorTransferFunction> kneeColours;
  vtkSmartPointer<vtkActor> ground;
  // Title, notes, colour bar, status line and scale bar, laid out for the viewport's size.
  std::unique_ptr<detail::SkeletonOverlay> overlay;
  std::unique_ptr<detail::EllipseOverlay> ellipses; // both feet

  // Derived per frame (kept for the test accessors).
  std::vector<Joint> visibleJoints;
  std::vector<std::size_t> visibleBones;
  std::vector<Joint> highlighted;
  std::array<bool, 2> legHighlighted{false, false};

  void build(const GaitModel& model);
  void rebuildTopology();
  void update();
};

void SkeletonView::Impl::build(const GaitModel& model) {
  body = model.parameters().body;
  legs = {model.upperLeg(), model.lowerLeg()};
  threshold = model.singularThreshold();
  figureHeight = model.legLength() + body.torsoLength + body.neckLength + 2.0 * body.headRadius;
  renderer->SetBackground(detail::kBackground[0], detail::kBackground[1], detail::kBackground[2]);

  kneeColours = detail::makeKneeColourMap(threshold);

  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  vtkNew<vtkGlyph3DMapper> glyphs;
  glyphs->SetInputData(jointCloud);
  glyphs->SetSourceConnection(sphere->GetOutputPort());
  glyphs->SetScaleArray("glyphScale");
  glyphs->SetScaleModeToScaleByMagnitude();
  glyphs->SetScaleFactor(2.0 * kJointRadius);
  glyphs->SetLookupTable(kneeColours);
  glyphs->SetScalarModeToUsePointFieldData();
  glyphs->SelectColorArray("kneeAbsSin");
  glyphs->UseLookupTableScalarRangeOn();
  glyphs->ScalarVisibilityOn();
  jointActor->SetMapper(glyphs);
  renderer->AddActor(jointActor);

  tubes->SetInputData(bones);
  tubes->SetNumberOfSides(10);
  tubes->CappingOn();
  vtkNew<vtkPolyDataMapper> boneMapper;
  boneMapper->SetInputConnection(tubes->GetOutputPort());
  boneMapper->SetScalarModeToUseCellData();
  boneMapper->SetColorModeToDirectScalars();
  boneActor->SetMapper(boneMapper);
  renderer->AddActor(boneActor);

  vtkNew<vtkCubeSource> torso; // local axes: x forward (depth), y up (length), z lateral (width)
  torso->SetXLength(body.torsoDepth);
  torso->SetYLength(body.torsoLength);
  torso->SetZLength(body.torsoWidth);
  vtkNew<vtkPolyDataMapper> torsoMapper;
  torsoMapper->SetInputConnection(torso->GetOutputPort());
  torsoActor->SetMapper(torsoMapper);
  torsoActor->GetProperty()->SetColor(detail::kBodyColour[0], detail::kBodyColour[1],
                                      detail::kBodyColour[2]);
  // Opaque on purpose: any translucent prop makes VTK 9.1 run its order-independent
  // transparency passes, which cost more than the whole skeleton under software GL.
  renderer->AddActor(torsoActor);

  vtkNew<vtkSphereSource> head;
  head->SetRadius(body.headRadius);
  head->SetThetaResolution(24);
  head->SetPhiResolution(16);
  vtkNew<vtkPolyDataMapper> headMapper;
  headMapper->SetInputConnection(head->GetOutputPort());
  headActor->SetMapper(headMapper);
  headActor->GetProperty()->SetColor(0.80, 0.70, 0.60);
  renderer->AddActor(headActor);

  ground = detail::makeGroundWithStepMarks(frames);
  renderer->AddActor(ground);
  trails = std::make_unique<detail::FootTrails>(renderer);
  trails->setFrames(frames);

  overlay = std::make_unique<detail::SkeletonOverlay>(renderer, kneeColours);
  ellipses = std::make_unique<detail::EllipseOverlay>();
  renderer->AddActor2D(ellipses->actor());

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(0.5 * figureHeight + 0.4); // room for the title and the ground
  camera->SetClippingRange(1.0, 40.0);
}

void SkeletonView::Impl::rebuildTopology() {
  visibleJoints = jointsOf(mode);
  visibleBones.clear();
  vtkNew<vtkCellArray> lines;
  for (std::size_t b = 0; b < kBoneCount; ++b) {
    if (mode == DisplayMode::Legs && !isLegBone(b))
      continue;
    visibleBones.push_back(b);
    const vtkIdType ids[2] = {static_cast<vtkIdType>(index(kBones[b][0])),
                              static_cast<vtkIdType>(index(kBones[b][1]))};
    lines->InsertNextCell(2, ids);
  }
  vtkNew<vtkPoints> bonePoints;
  bonePoints->SetNumberOfPoints(kJointCount);
  bones->SetPoints(bonePoints);
  bones->SetLines(lines);
  vtkNew<vtkUnsignedCharArray> boneColours;
  boneColours->SetName("boneColour");
  boneColours->SetNumberOfComponents(3);
  boneColours->SetNumberOfTuples(static_cast<vtkIdType>(visibleBones.size()));
  bones->GetCellData()->SetScalars(boneColours);
  tubes->SetRadius(mode == DisplayMode::Full ? kFullTubeRadius : kStickTubeRadius);

  vtkNew<vtkPoints> jointPoints;
  jointPoints->SetNumberOfPoints(static_cast<vtkIdType>(visibleJoints.size()));
  jointCloud->SetPoints(jointPoints);
  for (const char* name : {"kneeAbsSin", "glyphScale"}) {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->SetNumberOfTuples(static_cast<vtkIdType>(visibleJoints.size()));
    jointCloud->GetPointData()->AddArray(array);
  }
  const bool volumes = mode == DisplayMode::Full;
  torsoActor->SetVisibility(volumes);
  headActor->SetVisibility(volumes);
}

void SkeletonView::Impl::update() {
  if (frames.empty())
    return;
  const FrameData& frame = frames[static_cast<std::size_t>(current)];

  vtkPoints* bonePoints = bones->GetPoints();
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const auto& p = frame.joints[j];
    bonePoints->SetPoint(static_cast<vtkIdType>(j), p.x, p.y, p.z);
  }
  bonePoints->Modified();

  highlighted.clear();
  for (Side side : detail::kSides)
    legHighlighted[static_cast<int>(side)] = detail::isSingular(frame, side, threshold);

  auto* boneColours = vtkUnsignedCharArray::SafeDownCast(bones->GetCellData()->GetScalars());
  for (std::size_t c = 0; c < visibleBones.size(); ++c) {
    const std::size_t b = visibleBones[c];
    Rgb rgb = detail::kBodyColour;
    if (isLegBone(b) && b % 3 != 0) { // thigh or shank (not the pelvis–hip link)
      const Side side = b < 3 ? Side::Right : Side::Left;
      rgb = legHighlighted[static_cast<int>(side)] ? detail::kSingularColour
                                                   : detail::legColour(side);
    }
    setRgb(boneColours, static_cast<vtkIdType>(c), rgb);
  }
  boneColours->Modified();
  bones->Modified();

  vtkPoints* jointPoints = jointCloud->GetPoints();
  auto* kneeAbsSin =
      vtkDoubleArray::SafeDownCast(jointCloud->GetPointData()->GetArray("kneeAbsSin"));
  auto* glyphScale =
      vtkDoubleArray::SafeDownCast(jointCloud->GetPointData()->GetArray("glyphScale"));
  for (std::size_t i = 0; i < visibleJoints.size(); ++i) {
    const Joint joint = visibleJoints[i];
    const auto& p = frame.joint(joint);
    const auto id = static_cast<vtkIdType>(i);
    jointPoints->SetPoint(id, p.x, p.y, p.z);
    const auto side = legOf(joint);
    // Joints off the legs take the regular end of the map (|sin ζ| = 1).
    kneeAbsSin->SetValue(id, side ? frame.leg(*side).absSinKnee : 1.0);
    const bool singularKnee =
        side && joint == kneeOf(*side) && legHighlighted[static_cast<int>(*side)];
    glyphScale->SetValue(id, singularKnee ? kSingularKneeScale : 1.0);
    if (singularKnee)
      highlighted.push_back(joint);
  }
  jointPoints->Modified();
  kneeAbsSin->Modified();
  glyphScale->Modified();
  jointCloud->Modified();

  torsoActor->SetUserMatrix(detail::torsoPose(frame));
  headActor->SetPosition(frame.joint(Joint::Head).x, frame.joint(Joint::Head).y,
                         frame.joint(Joint::Head).z);

  trails->show(current, trailsVisible);

  char text[160];
  std::snprintf(text, sizeof text, "frame %d   t = %.2f s   state %d", frame.frame, frame.time,
                frame.state);
  overlay->setStatus(text);

  // Each foot's velocity ellipse in the walker's sagittal plane: forward is the heading's.
  const glm::dvec3 forward{std::cos(frame.heading), 0.0, -std::sin(frame.heading)};
  for (Side side : detail::kSides) {
    const LegFrame& leg = frame.leg(side);
    detail::Rgb colour;
    kneeColours->GetColor(leg.absSinKnee, colour.data());
    ellipses->place(side, detail::ellipseAt(frame.joint(footOf(side)), forward, {0.0, 1.0, 0.0},
                                            legs.upper, legs.lower, leg, colour));
  }

  vtkCamera* camera = renderer->GetActiveCamera();
  const double focusX = frame.joint(Joint::Pelvis).x;
  const double focusY = 0.5 * figureHeight + 0.05;
  camera->SetFocalPoint(focusX, focusY, 0.0);
  camera->SetPosition(focusX, focusY, 10.0);
}

SkeletonView::SkeletonView(std::span<const FrameData> frames, const GaitModel& model)
    : impl_(std::make_unique<Impl>()) {
  impl_->frames = frames;
  impl_->build(model);
  impl_->rebuildTopology();
  impl_->update();
}

SkeletonView::~SkeletonView() = default;

vtkRenderer* SkeletonView::renderer() const {
  return impl_->renderer;
}

void SkeletonView::setFrames(std::span<const FrameData> frames) {
  Impl& d = *impl_;
  d.frames = frames;
  d.trails->setFrames(frames);
  d.renderer->RemoveActor(d.ground);
  d.ground = detail::makeGroundWithStepMarks(frames);
  d.renderer->AddActor(d.ground);
  d.current = detail::clampFrame(d.current, frames.size());
  d.update();
}

std::vector<vtkTextActor*> SkeletonView::textActors() const {
  return impl_->overlay->textActors();
}

vtkActor2D* SkeletonView::statusActor() const {
  return impl_->overlay->statusActor();
}

DrawnEllipse SkeletonView::velocityEllipse(Side side) const {
  return impl_->ellipses->drawn(side);
}

double SkeletonView::scaleBarPixels() const {
  return impl_->overlay->scaleBarPixels();
}

void SkeletonView::setFrame(int index) {
  impl_->current = detail::clampFrame(index, impl_->frames.size());
  impl_->update();
}

int SkeletonView::frame() const {
  return impl_->current;
}

void SkeletonView::setSingularThreshold(double threshold) {
  impl_->threshold = threshold;
  detail::updateKneeColourMap(impl_->kneeColours, threshold);
  impl_->overlay->refreshColours();
  impl_->update();
}

double SkeletonView::singularThreshold() const {
  return impl_->threshold;
}

void SkeletonView::setDisplayMode(DisplayMode mode) {
  impl_->mode = mode;
  impl_->rebuildTopology();
  impl_->update();
}

DisplayMode SkeletonView::displayMode() const {
  return impl_->mode;
}

void SkeletonView::setFootTrailsVisible(bool visible) {
  impl_->trailsVisible = visible;
  impl_->update();
}

int SkeletonView::jointGlyphCount() const {
  return static_cast<int>(impl_->jointCloud->GetNumberOfPoints());
}

int SkeletonView::boneCount() const {
  return static_cast<int>(impl_->bones->GetNumberOfLines());
}

std::vector<Joint> SkeletonView::highlightedJoints() const {
  return impl_->highlighted;
}

bool SkeletonView::legHighlighted(Side side) const {
  return impl_->legHighlighted[static_cast<int>(side)];
}

int SkeletonView::footTrailPointCount(Side side) const {
  return impl_->trails->pointCount(side);
}

} // namespace gaitscope::views
