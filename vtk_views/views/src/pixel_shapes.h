#pragma once
// Private to the views: rectangles and line segments in viewport pixels, one colour per
// cell, rebuilt by a view's layout (legends and bars drawn outside VTK's charts).

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include "view_support.h"

namespace gaitscope::views::detail {

/// How a line is drawn: solid, dashed or dotted (as short segments: 2D line stipple is not
/// portable).
enum class Stroke { Solid, Dashed, Dotted, DashDot };

class PixelShapes {
public:
  /// Filled polygons (`lines` false) or line segments (`lines` true) of `lineWidth` pixels.
  explicit PixelShapes(bool lines, float lineWidth = 1.0f);
  vtkActor2D* actor() const { return actor_; }
  /// Starts a new drawing (layout()).
  void clear();
  void rect(double x0, double x1, double y0, double y1, const Rgb& rgb);
  void line(double x0, double y0, double x1, double y1, const Rgb& rgb);
  /// A horizontal line from x0 to x1 in `stroke`, the pattern scaled by `unit` pixels.
  void horizontal(double x0, double x1, double y, Stroke stroke, double unit, const Rgb& rgb);
  /// Hands the drawing to the mapper.
  void commit();

private:
  void colour(const Rgb& rgb);
  bool lines_;
  vtkNew<vtkPolyData> data_;
  vtkNew<vtkPoints> points_;
  vtkNew<vtkCellArray> cells_;
  vtkNew<vtkUnsignedCharArray> colours_;
  vtkNew<vtkActor2D> actor_;
};

} // namespace gaitscope::views::detail
