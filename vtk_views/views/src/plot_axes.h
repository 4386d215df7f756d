#pragma once
// The axes of the 2D field views (det J field, workspace map): a bottom and a left axis
// along a world rectangle, with ticks, value labels and titles as ordinary text actors.
// Labels sit outside the rectangle at fixed pixel offsets; layout() reports the margins
// they need, so the view frames its camera to leave exactly that room (no clipping at any
// size), and the y title is turned 90° so a long title needs no width.

#include <array>
#include <map>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

class vtkActor2D;
class vtkCoordinate;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace gaitscope::views::detail {

/// Ticks at from, from + step, … ≤ to (world units = label values) and the axis title.
struct AxisTicks {
  double from = 0.0, to = 1.0, step = 0.5;
  std::string title;
};

class PlotAxes {
public:
  /// Adds the axes' props to `renderer` (they belong to its static layer).
  explicit PlotAxes(vtkRenderer* renderer);
  ~PlotAxes();
  PlotAxes(const PlotAxes&) = delete;
  PlotAxes& operator=(const PlotAxes&) = delete;

  /// The rectangle [x.from, x.to] × [y.from, y.to]; rebuilds the labels.
  void setTicks(const AxisTicks& x, const AxisTicks& y);
  /// Room the axes need outside the rectangle, pixels.
  struct Margins {
    int left = 0, bottom = 0, right = 0, top = 0;
  };
  /// Sets the label and title fonts (pixels); returns the margins they need (the end labels
  /// reach half a label past the rectangle's right and top edges).
  Margins layout(int labelFont, int titleFont);
  /// After the camera is framed: draws the ticks `kTickPixels` long at this scale, and
  /// labels only every k-th tick where they would otherwise touch.
  void setWorldPerPixel(double worldPerPixel);

  std::vector<vtkTextActor*> textActors() const;

  static constexpr int kTickPixels = 4;
  static constexpr int kGapPixels = 3;

private:
  void rebuildLines();
  vtkRenderer* renderer_;
  AxisTicks x_, y_;
  double worldPerPixel_ = 0.0;
  std::array<int, 2> labelSize_{0, 0}; // widest x label, tallest label (pixels)
  vtkSmartPointer<vtkPolyData> lines_;
  vtkSmartPointer<vtkActor2D> lineActor_;
  std::vector<vtkSmartPointer<vtkTextActor>> xLabels_, yLabels_;
  std::map<vtkTextActor*, std::string> texts_; // each label's full text
  vtkSmartPointer<vtkTextActor> xTitle_, yTitle_;
};

} // namespace gaitscope::views::detail
