#pragma once
// A vertical colour legend (the field views' det J scales, the skeleton's |sin ζ|): the
// colour map sampled as a strip of cells in viewport pixels, value labels to its right and
// a title above, all ordinary text actors measured at layout time, so that the legend
// takes exactly the width it needs at any font size.

#include <string>
#include <vector>

#include <vtkSmartPointer.h>

class vtkActor2D;
class vtkPolyData;
class vtkRenderer;
class vtkScalarsToColors;
class vtkTextActor;

namespace gaitscope::views::detail {

class ColourBar {
public:
  /// `labels` values between `from` (bottom) and `to` (top), printed with `format`.
  ColourBar(vtkRenderer* renderer, vtkScalarsToColors* colours, double from, double to,
            std::vector<double> labels, const std::string& title, const char* format = "%.2g");
  ~ColourBar();
  ColourBar(const ColourBar&) = delete;
  ColourBar& operator=(const ColourBar&) = delete;

  /// Sets the fonts (pixels) and returns the width the legend needs, pixels.
  int layout(int fontSize);
  /// Places it with its right edge at `right`, the title's top at `top` and the strip's
  /// bottom at `bottom` (viewport pixels).
  void place(int right, int bottom, int top);
  /// Samples the colour map again (it changed, e.g. with the threshold).
  void refresh();
  std::vector<vtkTextActor*> textActors() const;

private:
  vtkSmartPointer<vtkScalarsToColors> colours_;
  double from_, to_;
  std::vector<double> values_;
  vtkSmartPointer<vtkPolyData> strip_;
  vtkSmartPointer<vtkActor2D> stripActor_;
  std::vector<vtkSmartPointer<vtkTextActor>> labels_;
  vtkSmartPointer<vtkTextActor> title_;
  int labelWidth_ = 0, titleHeight_ = 0, titleWidth_ = 0, fontSize_ = 10;
};

} // namespace gaitscope::views::detail
