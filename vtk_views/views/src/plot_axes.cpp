#include "plot_axes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "gaitscope_views/text_layout.h"
#include "view_support.h"
#include "world_overlay.h"

using namespace gaitscope::solver;

namespace gaitscope::views::detail {
namespace {

/// Tick values from..to by step, the last one kept when rounding leaves it a hair over.
std::vector<double> tickValues(const AxisTicks& axis) {
  std::vector<double> values;
  const int count = static_cast<int>(std::floor((axis.to - axis.from) / axis.step + 1e-9));
  for (int i = 0; i <= count; ++i)
    values.push_back(axis.from + i * axis.step);
  return values;
}

std::string labelFor(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", std::abs(value) < 1e-12 ? 0.0 : value);
  return text;
}

/// A text actor whose anchor is `offset` pixels from a world point.
vtkSmartPointer<vtkTextActor> makeAnchoredText(double worldX, double worldY) {
  auto text = vtkSmartPointer<vtkTextActor>::New();
  vtkNew<vtkCoordinate> anchor;
  anchor->SetCoordinateSystemToWorld();
  anchor->SetValue(worldX, worldY, 0.0);
  text->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  text->GetPositionCoordinate()->SetReferenceCoordinate(anchor);
  text->GetPositionCoordinate()->SetValue(0.0, 0.0);
  vtkTextProperty* property = text->GetTextProperty();
  applyFont(property, Font::Sans);
  property->SetColor(kTextColour[0], kTextColour[1], kTextColour[2]);
  return text;
}

void moveAnchor(vtkTextActor* text, double worldX, double worldY) {
  text->GetPositionCoordinate()->GetReferenceCoordinate()->SetValue(worldX, worldY, 0.0);
}

} // namespace

PlotAxes::PlotAxes(vtkRenderer* renderer)
    : renderer_(renderer), lines_(vtkSmartPointer<vtkPolyData>::New()) {
  lineActor_ = makeWorldOverlay(lines_);
  lineActor_->GetProperty()->SetColor(kTextColour[0], kTextColour[1], kTextColour[2]);
  lineActor_->GetProperty()->SetLineWidth(1.0);
  renderer->AddActor2D(lineActor_);
  xTitle_ = makeAnchoredText(0.0, 0.0);
  xTitle_->GetTextProperty()->SetJustificationToCentered();
  xTitle_->GetTextProperty()->SetVerticalJustificationToTop();
  yTitle_ = makeAnchoredText(0.0, 0.0);
  // Turned 90° counter-clockwise: the text's bottom faces right, towards the labels.
  yTitle_->GetTextProperty()->SetOrientation(90.0);
  yTitle_->GetTextProperty()->SetJustificationToCentered();
  yTitle_->GetTextProperty()->SetVerticalJustificationToBottom();
  renderer->AddActor2D(xTitle_);
  renderer->AddActor2D(yTitle_);
}

PlotAxes::~PlotAxes() = default;

void PlotAxes::setTicks(const AxisTicks& x, const AxisTicks& y) {
  x_ = x;
  y_ = y;
  for (auto* labels : {&xLabels_, &yLabels_}) {
    for (auto& label : *labels)
      renderer_->RemoveActor2D(label);
    labels->clear();
  }
  texts_.clear();
  for (double value : tickValues(x_)) {
    auto label = makeAnchoredText(value, y_.from);
    label->SetInput(labelFor(value).c_str());
    label->GetTextProperty()->SetJustificationToCentered();
    label->GetTextProperty()->SetVerticalJustificationToTop();
    renderer_->AddActor2D(label);
    texts_[label.Get()] = label->GetInput();
    xLabels_.push_back(label);
  }
  for (double value : tickValues(y_)) {
    auto label = makeAnchoredText(x_.from, value);
    label->SetInput(labelFor(value).c_str());
    label->GetTextProperty()->SetJustificationToRight();
    label->GetTextProperty()->SetVerticalJustificationToCentered();
    renderer_->AddActor2D(label);
    texts_[label.Get()] = label->GetInput();
    yLabels_.push_back(label);
  }
  xTitle_->SetInput(forDisplay(x_.title).c_str());
  yTitle_->SetInput(forDisplay(y_.title).c_str());
  moveAnchor(xTitle_, 0.5 * (x_.from + x_.to), y_.from);
  moveAnchor(yTitle_, x_.from, 0.5 * (y_.from + y_.to));
  rebuildLines();
}

PlotAxes::Margins PlotAxes::layout(int labelFont, int titleFont) {
  int labelHeight = 0, labelWidth = 0;
  for (auto* labels : {&xLabels_, &yLabels_})
    for (auto& label : *labels) {
      label->GetTextProperty()->SetFontSize(labelFont);
      const auto size = measureText(label->GetTextProperty(), texts_.at(label.Get()));
      labelHeight = std::max(labelHeight, size[1]);
      if (labels == &yLabels_)
        labelWidth = std::max(labelWidth, size[0]);
    }
  // The x labels start below the half of the lowest y label that hangs under the corner.
  const int drop = std::max(kTickPixels, (labelHeight + 1) / 2) + kGapPixels;
  for (auto& label : xLabels_)
    label->GetPositionCoordinate()->SetValue(0.0, -drop);
  for (auto& label : yLabels_)
    label->GetPositionCoordinate()->SetValue(-(kTickPixels + kGapPixels), 0.0);
  xTitle_->GetTextProperty()->SetFontSize(titleFont);
  yTitle_->GetTextProperty()->SetFontSize(titleFont);
  const int titleHeight = measureText(xTitle_->GetTextProperty(), "Mg")[1];
  labelSize_ = {0, labelHeight};
  for (auto& label : xLabels_)
    labelSize_[0] =
        std::max(labelSize_[0], measureText(label->GetTextProperty(), texts_.at(label.Get()))[0]);
  const int below = drop + labelHeight + kGapPixels;
  const int beside = kTickPixels + kGapPixels + labelWidth + kGapPixels;
  xTitle_->GetPositionCoordinate()->SetValue(0.0, -below);
  yTitle_->GetPositionCoordinate()->SetValue(-beside, 0.0);
  return {beside + titleHeight, below + titleHeight, (labelSize_[0] + 1) / 2,
          (labelHeight + 1) / 2};
}

void PlotAxes::setWorldPerPixel(double worldPerPixel) {
  worldPerPixel_ = worldPerPixel;
  rebuildLines();
  // Where the ticks are closer than the labels are wide (or high), label only the values
  // that are multiples of k steps (0 and round numbers stay). (An empty text, not
  // visibility: a snapshot toggles that.)
  auto thin = [&](std::vector<vtkSmartPointer<vtkTextActor>>& labels, const AxisTicks& axis,
                  int extent) {
    const double spacing = axis.step / std::max(worldPerPixel, 1e-12);
    const int every = std::max(1, static_cast<int>(std::ceil((extent + 2 * kGapPixels) / spacing)));
    const std::vector<double> values = tickValues(axis);
    for (std::size_t i = 0; i < labels.size() && i < values.size(); ++i) {
      const double multiple = values[i] / (every * axis.step);
      const bool shown = std::abs(multiple - std::round(multiple)) < 1e-6;
      labels[i]->SetInput(shown ? texts_.at(labels[i].Get()).c_str() : "");
    }
  };
  thin(xLabels_, x_, labelSize_[0]);
  thin(yLabels_, y_, labelSize_[1]);
}

void PlotAxes::rebuildLines() {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  auto segment = [&](double x0, double y0, double x1, double y1) {
    const vtkIdType ids[2] = {points->InsertNextPoint(x0, y0, 0.0),
                              points->InsertNextPoint(x1, y1, 0.0)};
    cells->InsertNextCell(2, ids);
  };
  segment(x_.from, y_.from, x_.to, y_.from);
  segment(x_.from, y_.from, x_.from, y_.to);
  const double tick = kTickPixels * worldPerPixel_;
  for (double value : tickValues(x_))
    segment(value, y_.from, value, y_.from - tick);
  for (double value : tickValues(y_))
    segment(x_.from, value, x_.from - tick, value);
  lines_->SetPoints(points);
  lines_->SetLines(cells);
  lines_->Modified();
}

std::vector<vtkTextActor*> PlotAxes::textActors() const {
  std::vector<vtkTextActor*> all;
  for (const auto* labels : {&xLabels_, &yLabels_})
    for (const auto& label : *labels)
      all.push_back(label);
  all.push_back(xTitle_);
  all.push_back(yTitle_);
  return all;
}

} // namespace gaitscope::views::detail
