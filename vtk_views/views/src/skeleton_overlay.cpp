#include "skeleton_overlay.h"

#include <vtkActor2D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "colour_bar.h"
#include "fixed_pitch_text.h"
#include "gaitscope_views/velocity_ellipse.h"
#include "view_support.h"

using namespace gaitscope::solver;

namespace gaitscope::views::detail {

SkeletonOverlay::SkeletonOverlay(vtkRenderer* renderer, vtkScalarsToColors* kneeColours)
    : renderer_(renderer) {
  bar_ =
      std::make_unique<ColourBar>(renderer, kneeColours, 0.0, 1.0,
                                  std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}, "|sin \xce\xb6|");
  title_ = makeTitle();
  renderer->AddActor2D(title_);
  note_ = makeText(11);
  note_->GetTextProperty()->SetVerticalJustificationToTop();
  renderer->AddActor2D(note_);
  status_ = std::make_unique<FixedPitchText>(12, 0.01, 0.02);
  renderer->AddActor2D(status_->actor());

  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(6);
  vtkNew<vtkCellArray> cells;
  for (vtkIdType i = 0; i < 3; ++i) {
    const vtkIdType ids[2] = {2 * i, 2 * i + 1};
    cells->InsertNextCell(2, ids);
  }
  scaleBar_->SetPoints(points);
  scaleBar_->SetLines(cells);
  vtkNew<vtkPolyDataMapper2D> mapper; // viewport pixels
  mapper->SetInputData(scaleBar_);
  scaleBarActor_->SetMapper(mapper);
  scaleBarActor_->GetProperty()->SetColor(kTextColour[0], kTextColour[1], kTextColour[2]);
  scaleBarActor_->GetProperty()->SetLineWidth(2.0);
  renderer_->AddActor2D(scaleBarActor_);
  scaleLabel_ = makeText(10);
  scaleLabel_->GetTextProperty()->SetJustificationToCentered();
  scaleLabel_->SetInput("1 m/s");
  renderer_->AddActor2D(scaleLabel_);
  // The camera's zoom (the viewer's wheel) changes the bar's length in pixels: checked
  // before every render, redrawn only when it changed.
  vtkNew<vtkCallbackCommand> command;
  command->SetClientData(this);
  command->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<SkeletonOverlay*>(self)->placeScaleBar();
  });
  scaleObserver_ = renderer_->AddObserver(vtkCommand::StartEvent, command);
  resize_ = std::make_unique<ResizeHook>(renderer, [this](int w, int h) { layout(w, h); });
}

SkeletonOverlay::~SkeletonOverlay() {
  renderer_->RemoveObserver(scaleObserver_);
}

void SkeletonOverlay::setStatus(const std::string& text) {
  status_->setText(text);
}

void SkeletonOverlay::refreshColours() {
  bar_->refresh();
}

vtkActor2D* SkeletonOverlay::statusActor() const {
  return status_->actor();
}

std::vector<vtkTextActor*> SkeletonOverlay::textActors() const {
  std::vector<vtkTextActor*> all = bar_->textActors();
  for (vtkTextActor* text : {title_.Get(), note_.Get(), scaleLabel_.Get()})
    all.push_back(text);
  return all;
}

void SkeletonOverlay::placeScaleBar() {
  const int* size = renderer_->GetSize();
  if (size[1] <= 0)
    return;
  const double metresPerPixel = 2.0 * renderer_->GetActiveCamera()->GetParallelScale() / size[1];
  const double pixels = kEllipseMetresPerMetrePerSecond / metresPerPixel;
  if (pixels == scaleBarPixels_ && size[0] == viewportWidth_)
    return;
  scaleBarPixels_ = pixels;
  viewportWidth_ = size[0];
  const double font = scaleLabel_->GetTextProperty()->GetFontSize();
  const double x1 = size[0] - kPadPixels - 0.5 * font, x0 = x1 - pixels;
  const double y = kPadPixels + 0.5 * font, tick = 0.4 * font;
  const double ends[6][2] = {{x0, y},        {x1, y},        {x0, y - tick},
                             {x0, y + tick}, {x1, y - tick}, {x1, y + tick}};
  for (vtkIdType i = 0; i < 6; ++i)
    scaleBar_->GetPoints()->SetPoint(i, ends[i][0], ends[i][1], 0.0);
  scaleBar_->GetPoints()->Modified();
  scaleBar_->Modified();
  scaleLabel_->SetPosition(0.5 * (x0 + x1), y + tick + 2.0);
}

void SkeletonOverlay::layout(int width, int height) {
  const int titleFont = scaledFontSize(kTitleFont, kTitleFloor, height);
  const int noteFont = scaledFontSize(kNoteFont, kNoteFloor, height);
  const int labelFont = scaledFontSize(kLabelFont, kLabelFloor, height);
  const int textWidth = width - 2 * kPadPixels;
  title_->GetTextProperty()->SetFontSize(titleFont);
  const int titleHeight = fitText(
      title_,
      {"Skeleton (side view, camera follows the pelvis)", "Skeleton (side view)", "Skeleton"},
      textWidth);
  placeText(title_, kPadPixels, height - kPadPixels);
  note_->GetTextProperty()->SetFontSize(noteFont);
  const int noteHeight = fitText(note_,
                                 {"ellipses: foot velocity at 1 rad/s of joint speed",
                                  "ellipses: foot velocity at 1 rad/s", "ellipse: foot velocity"},
                                 textWidth);
  placeText(note_, kPadPixels, height - kPadPixels - titleHeight - 2);
  bar_->layout(labelFont);
  const int below = kPadPixels + titleHeight + 2 + noteHeight + 2 * kPadPixels;
  // The colour bar at the right, from under the notes to a third of the height.
  bar_->place(width - kPadPixels, height / 3, height - below);
  status_->setFontSize(scaledFontSize(kLabelFont, kLabelFloor, height));
  status_->setPosition(static_cast<double>(kPadPixels) / width,
                       static_cast<double>(kPadPixels) / height);
  scaleLabel_->GetTextProperty()->SetFontSize(labelFont);
  scaleBarPixels_ = -1.0; // re-placed with the new font
  placeScaleBar();
}

} // namespace gaitscope::views::detail
