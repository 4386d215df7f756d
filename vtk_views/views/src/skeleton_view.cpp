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
#include <vtkProperty2D.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include "colour_bar.h"
#include "ellipse_overlay.h"
#include "fixed_pitch_text.h"
#include "gaitscope/kinematics.h"
#include "knee_colour_map.h"
#include "skeleton_parts.h"
#include "gaitscope_views/text_layout.h"
#include "view_support.h"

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
  bool trails = true;
  int current = 0;

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkPolyData> jointCloud; // glyph input: the mode's joints
  vtkNew<vtkPolyData> bones;      // all 13 joints as points, the mode's bones as lines
  vtkNew<vtkTubeFilter> tubes;
  vtkNew<vtkActor> boneActor;
  vtkNew<vtkActor> jointActor;
  vtkNew<vtkActor> torsoActor;
  vtkNew<vtkActor> headActor;
  std::array<vtkNew<vtkPolyData>, 2> trailData;
  std::array<vtkNew<vtkActor>, 2> trailActors;
  vtkSmartPointer<vtkColorTransferFunction> kneeColours;
  vtkSmartPointer<vtkActor> ground;
  std::unique_ptr<detail::FixedPitchText> status; // changes every frame: atlas text
  vtkSmartPointer<vtkTextActor> title, note, scaleLabel;
  std::unique_ptr<detail::ColourBar> bar;
  std::unique_ptr<ResizeHook> resize;
  std::array<std::unique_ptr<detail::EllipseOverlay>, 2> ellipses;
  // The "1 m/s" bar at the ellipses' scale, in viewport pixels (the camera zooms).
  vtkNew<vtkPolyData> scaleBar;
  vtkNew<vtkActor2D> scaleBarActor;
  unsigned long scaleObserver = 0;
  double scaleBarPixels = -1.0;
  int viewportWidth = 0;

  // Derived per frame (kept for the test accessors).
  std::vector<Joint> visibleJoints;
  std::vector<std::size_t> visibleBones;
  std::vector<Joint> highlighted;
  std::array<bool, 2> legHighlighted{false, false};

  void build(const GaitModel& model);
  void buildTrails();
  void fillTrails();
  void buildScaleBar();
  void placeScaleBar();
  void rebuildTopology();
  void layout(int width, int height);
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
  buildTrails();

  bar = std::make_unique<detail::ColourBar>(renderer, kneeColours, 0.0, 1.0,
                                            std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0},
                                            "|sin \xce\xb6|");
  title = detail::makeTitle();
  renderer->AddActor2D(title);
  note = detail::makeText(11);
  note->GetTextProperty()->SetVerticalJustificationToTop();
  renderer->AddActor2D(note);
  status = std::make_unique<detail::FixedPitchText>(12, 0.01, 0.02);
  renderer->AddActor2D(status->actor());
  for (auto& ellipse : ellipses) {
    ellipse = std::make_unique<detail::EllipseOverlay>();
    renderer->AddActor2D(ellipse->actor());
  }
  buildScaleBar();
  resize = std::make_unique<ResizeHook>(renderer, [this](int w, int h) { layout(w, h); });

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(0.5 * figureHeight + 0.4); // room for the title and the ground
  camera->SetClippingRange(1.0, 40.0);
}

void SkeletonView::Impl::fillTrails() {
  for (Side side : detail::kSides) {
    const int s = static_cast<int>(side);
    vtkNew<vtkPoints> points;
    points->SetNumberOfPoints(static_cast<vtkIdType>(frames.size()));
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const auto& p = frames[i].joint(footOf(side));
      points->SetPoint(static_cast<vtkIdType>(i), p.x, p.y, p.z);
    }
    trailData[s]->SetPoints(points);
    trailData[s]->SetLines(vtkNew<vtkCellArray>());
    trailData[s]->Modified();
  }
}

void SkeletonView::Impl::buildScaleBar() {
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(6);
  vtkNew<vtkCellArray> cells;
  for (vtkIdType i = 0; i < 3; ++i) {
    const vtkIdType ids[2] = {2 * i, 2 * i + 1};
    cells->InsertNextCell(2, ids);
  }
  scaleBar->SetPoints(points);
  scaleBar->SetLines(cells);
  vtkNew<vtkPolyDataMapper2D> mapper; // viewport pixels
  mapper->SetInputData(scaleBar);
  scaleBarActor->SetMapper(mapper);
  scaleBarActor->GetProperty()->SetColor(detail::kTextColour[0], detail::kTextColour[1],
                                         detail::kTextColour[2]);
  scaleBarActor->GetProperty()->SetLineWidth(2.0);
  renderer->AddActor2D(scaleBarActor);
  scaleLabel = detail::makeText(10);
  scaleLabel->GetTextProperty()->SetJustificationToCentered();
  scaleLabel->SetInput("1 m/s");
  renderer->AddActor2D(scaleLabel);
  // The camera's zoom (the viewer's wheel) changes the bar's length in pixels: checked
  // before every render, redrawn only when it changed.
  vtkNew<vtkCallbackCommand> command;
  command->SetClientData(this);
  command->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<Impl*>(self)->placeScaleBar();
  });
  scaleObserver = renderer->AddObserver(vtkCommand::StartEvent, command);
}

void SkeletonView::Impl::placeScaleBar() {
  const int* size = renderer->GetSize();
  if (size[1] <= 0)
    return;
  const double metresPerPixel = 2.0 * renderer->GetActiveCamera()->GetParallelScale() / size[1];
  const double pixels = kEllipseMetresPerMetrePerSecond / metresPerPixel;
  if (pixels == scaleBarPixels && size[0] == viewportWidth)
    return;
  scaleBarPixels = pixels;
  viewportWidth = size[0];
  const double font = scaleLabel->GetTextProperty()->GetFontSize();
  const double x1 = size[0] - detail::kPadPixels - 0.5 * font, x0 = x1 - pixels;
  const double y = detail::kPadPixels + 0.5 * font, tick = 0.4 * font;
  const double ends[6][2] = {{x0, y}, {x1, y}, {x0, y - tick}, {x0, y + tick},
                             {x1, y - tick}, {x1, y + tick}};
  for (vtkIdType i = 0; i < 6; ++i)
    scaleBar->GetPoints()->SetPoint(i, ends[i][0], ends[i][1], 0.0);
  scaleBar->GetPoints()->Modified();
  scaleBar->Modified();
  scaleLabel->SetPosition(0.5 * (x0 + x1), y + tick + 2.0);
}

void SkeletonView::Impl::layout(int width, int height) {
  using namespace detail;
  const int titleFont = scaledFontSize(kTitleFont, kTitleFloor, height);
  const int noteFont = scaledFontSize(kNoteFont, kNoteFloor, height);
  const int labelFont = scaledFontSize(kLabelFont, kLabelFloor, height);
  const int textWidth = width - 2 * kPadPixels;
  title->GetTextProperty()->SetFontSize(titleFont);
  const int titleHeight = fitText(title,
                                  {"Skeleton (side view, camera follows the pelvis)",
                                   "Skeleton (side view)", "Skeleton"},
                                  textWidth);
  placeText(title, kPadPixels, height - kPadPixels);
  note->GetTextProperty()->SetFontSize(noteFont);
  const int noteHeight = fitText(note,
                                 {"ellipses: foot velocity at 1 rad/s of joint speed",
                                  "ellipses: foot velocity at 1 rad/s", "ellipse: foot velocity"},
                                 textWidth);
  placeText(note, kPadPixels, height - kPadPixels - titleHeight - 2);
  const int barWidth = bar->layout(labelFont);
  const int below = kPadPixels + titleHeight + 2 + noteHeight + 2 * kPadPixels;
  // The colour bar at the right, from under the notes to a third of the height.
  bar->place(width - kPadPixels, height / 3, height - below);
  (void)barWidth;
  status->setFontSize(scaledFontSize(kLabelFont, kLabelFloor, height));
  status->setPosition(static_cast<double>(kPadPixels) / width,
                      static_cast<double>(kPadPixels) / height);
  scaleLabel->GetTextProperty()->SetFontSize(labelFont);
  scaleBarPixels = -1.0; // re-placed with the new font
  placeScaleBar();
}

void SkeletonView::Impl::buildTrails() {
  fillTrails();
  for (Side side : detail::kSides) {
    const int s = static_cast<int>(side);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(trailData[s]);
    trailActors[s]->SetMapper(mapper);
    // A lighter shade of the leg colour (opaque, see the torso).
    const auto& rgb = detail::legColour(side);
    trailActors[s]->GetProperty()->SetColor(0.4 * rgb[0] + 0.6, 0.4 * rgb[1] + 0.6,
                                            0.4 * rgb[2] + 0.6);
    trailActors[s]->GetProperty()->SetLineWidth(1.5);
    trailActors[s]->GetProperty()->LightingOff();
    renderer->AddActor(trailActors[s]);
  }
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

  for (Side side : detail::kSides) {
    const int s = static_cast<int>(side);
    vtkNew<vtkCellArray> trail;
    if (trails && current > 0) {
      std::vector<vtkIdType> ids(static_cast<std::size_t>(current) + 1);
      for (std::size_t i = 0; i < ids.size(); ++i)
        ids[i] = static_cast<vtkIdType>(i);
      trail->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
    trailData[s]->SetLines(trail);
    trailActors[s]->SetVisibility(trails);
  }

  char text[160];
  std::snprintf(text, sizeof text, "frame %d   t = %.2f s   state %d", frame.frame, frame.time,
                frame.state);
  status->setText(text);

  // Each foot's velocity ellipse in the walker's sagittal plane: forward is the heading's.
  const glm::dvec3 forward{std::cos(frame.heading), 0.0, -std::sin(frame.heading)};
  for (Side side : detail::kSides) {
    const LegFrame& leg = frame.leg(side);
    detail::Rgb colour;
    kneeColours->GetColor(leg.absSinKnee, colour.data());
    ellipses[static_cast<std::size_t>(side)]->place(detail::ellipseAt(
        frame.joint(footOf(side)), forward, {0.0, 1.0, 0.0}, legs.upper, legs.lower, leg, colour));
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

SkeletonView::~SkeletonView() {
  impl_->renderer->RemoveObserver(impl_->scaleObserver);
}

vtkRenderer* SkeletonView::renderer() const {
  return impl_->renderer;
}

void SkeletonView::setFrames(std::span<const FrameData> frames) {
  Impl& d = *impl_;
  d.frames = frames;
  d.fillTrails();
  d.renderer->RemoveActor(d.ground);
  d.ground = detail::makeGroundWithStepMarks(frames);
  d.renderer->AddActor(d.ground);
  d.current = detail::clampFrame(d.current, frames.size());
  d.update();
}

std::vector<vtkTextActor*> SkeletonView::textActors() const {
  std::vector<vtkTextActor*> all = impl_->bar->textActors();
  for (vtkTextActor* text : {impl_->title.Get(), impl_->note.Get(), impl_->scaleLabel.Get()})
    all.push_back(text);
  return all;
}

vtkActor2D* SkeletonView::statusActor() const {
  return impl_->status->actor();
}

DrawnEllipse SkeletonView::velocityEllipse(Side side) const {
  return impl_->ellipses[static_cast<std::size_t>(side)]->drawn();
}

double SkeletonView::scaleBarPixels() const {
  return impl_->scaleBarPixels;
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
  impl_->bar->refresh();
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
  impl_->trails = visible;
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
  const auto& trail = impl_->trailData[static_cast<int>(side)];
  if (trail->GetNumberOfLines() == 0)
    return 0;
  return static_cast<int>(trail->GetLines()->GetNumberOfConnectivityIds());
}

} // namespace gaitscope::views
