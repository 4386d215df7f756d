#include "pixel_shapes.h"

#include <algorithm>
#include <cmath>

#include <vtkCellData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>

namespace gaitscope::views::detail {

PixelShapes::PixelShapes(bool lines, float lineWidth) : lines_(lines) {
  colours_->SetNumberOfComponents(3);
  vtkNew<vtkPolyDataMapper2D> mapper; // points in viewport pixels
  mapper->SetInputData(data_);
  mapper->SetScalarModeToUseCellData();
  actor_->SetMapper(mapper);
  actor_->GetProperty()->SetLineWidth(lineWidth);
  commit();
}

void PixelShapes::clear() {
  points_->Reset();
  cells_->Reset();
  colours_->Reset();
}

void PixelShapes::colour(const Rgb& rgb) {
  colours_->InsertNextTuple3(std::lround(255 * rgb[0]), std::lround(255 * rgb[1]),
                             std::lround(255 * rgb[2]));
}

void PixelShapes::rect(double x0, double x1, double y0, double y1, const Rgb& rgb) {
  const vtkIdType first = points_->InsertNextPoint(x0, y0, 0.0);
  points_->InsertNextPoint(x1, y0, 0.0);
  points_->InsertNextPoint(x1, y1, 0.0);
  points_->InsertNextPoint(x0, y1, 0.0);
  const vtkIdType ids[4] = {first, first + 1, first + 2, first + 3};
  cells_->InsertNextCell(4, ids);
  colour(rgb);
}

void PixelShapes::line(double x0, double y0, double x1, double y1, const Rgb& rgb) {
  const vtkIdType ids[2] = {points_->InsertNextPoint(x0, y0, 0.0),
                            points_->InsertNextPoint(x1, y1, 0.0)};
  cells_->InsertNextCell(2, ids);
  colour(rgb);
}

void PixelShapes::horizontal(double x0, double x1, double y, Stroke stroke, double unit,
                             const Rgb& rgb) {
  if (stroke == Stroke::Solid)
    return line(x0, y, x1, y, rgb);
  // Dash and gap lengths of each pattern, in units.
  const double dash = stroke == Stroke::Dotted ? 0.35 : 1.0;
  const double gap = stroke == Stroke::Dotted ? 0.45 : 0.6;
  unit = std::max(unit, 2.0);
  bool dot = false; // DashDot alternates a dash and a dot
  for (double x = x0; x < x1;) {
    const double length = (stroke == Stroke::DashDot && dot ? 0.35 : dash) * unit;
    line(x, y, std::min(x + length, x1), y, rgb);
    x += length + gap * unit;
    dot = !dot;
  }
}

void PixelShapes::commit() {
  data_->SetPoints(points_);
  if (lines_)
    data_->SetLines(cells_);
  else
    data_->SetPolys(cells_);
  data_->GetCellData()->SetScalars(colours_);
  data_->Modified();
}

} // namespace gaitscope::views::detail
