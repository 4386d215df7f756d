#pragma once
// The skeleton view's 2D furniture: title and note (fitted to the width), the |sin ζ| colour
// bar, the status line (atlas text: it changes every frame) and the "1 m/s" scale bar of the
// foot velocity ellipses, whose length in pixels follows the camera's zoom. Laid out again
// whenever the viewport changes size.

#include <memory>
#include <string>
#include <vector>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "gaitscope_views/text_layout.h"

class vtkActor2D;
class vtkPolyData;
class vtkRenderer;
class vtkScalarsToColors;
class vtkTextActor;

namespace gaitscope::views::detail {

class ColourBar;
class FixedPitchText;

class SkeletonOverlay {
public:
  SkeletonOverlay(vtkRenderer* renderer, vtkScalarsToColors* kneeColours);
  ~SkeletonOverlay();
  SkeletonOverlay(const SkeletonOverlay&) = delete;
  SkeletonOverlay& operator=(const SkeletonOverlay&) = delete;

  void setStatus(const std::string& text);
  /// The knee colour map changed (threshold): the colour bar samples it again.
  void refreshColours();
  /// The scale bar's length at the last render, pixels (-1 before one).
  double scaleBarPixels() const { return scaleBarPixels_; }
  vtkActor2D* statusActor() const;
  std::vector<vtkTextActor*> textActors() const;

private:
  void layout(int width, int height);
  void placeScaleBar();

  vtkRenderer* renderer_;
  vtkSmartPointer<vtkTextActor> title_, note_, scaleLabel_;
  std::unique_ptr<ColourBar> bar_;
  std::unique_ptr<FixedPitchText> status_;
  vtkNew<vtkPolyData> scaleBar_; // viewport pixels: the camera zooms
  vtkNew<vtkActor2D> scaleBarActor_;
  unsigned long scaleObserver_ = 0;
  double scaleBarPixels_ = -1.0;
  int viewportWidth_ = 0;
  std::unique_ptr<ResizeHook> resize_;
};

} // namespace gaitscope::views::detail
