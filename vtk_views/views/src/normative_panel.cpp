// One panel of the normative chart (normative_panel.h).
#include "normative_panel.h"

#include <algorithm>
#include <cmath>

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include "gaitscope_views/text_layout.h"

using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::views::detail {
namespace {

unsigned char byte(double channel) {
  return static_cast<unsigned char>(std::lround(255.0 * std::clamp(channel, 0.0, 1.0)));
}

void setColour(vtkPlot* plot, const Rgb& rgb) {
  plot->SetColor(byte(rgb[0]), byte(rgb[1]), byte(rgb[2]), 255);
}

int penType(Stroke stroke) {
  switch (stroke) {
  case Stroke::Dashed:
    return vtkPen::DASH_LINE;
  case Stroke::Dotted:
    return vtkPen::DOT_LINE;
  case Stroke::DashDot:
    return vtkPen::DASH_DOT_LINE;
  case Stroke::Solid:
    break;
  }
  return vtkPen::SOLID_LINE;
}

vtkSmartPointer<vtkTable> makeTable(std::initializer_list<const char*> columns, vtkIdType rows) {
  auto table = vtkSmartPointer<vtkTable>::New();
  for (const char* name : columns) {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name);
    table->AddColumn(column);
  }
  table->SetNumberOfRows(rows);
  return table;
}

void styleAxis(vtkAxis* axis, const std::string& title) {
  axis->SetTitle(forDisplay(title));
  applyFont(axis->GetTitleProperties(), Font::Sans);
  applyFont(axis->GetLabelProperties(), Font::Sans);
  axis->GetTitleProperties()->BoldOff();
  axis->SetBehavior(vtkAxis::FIXED);
}

void addLine(vtkChartXY* chart, vtkTable* table, const char* x, const char* y, const Rgb& colour,
             float width, Stroke stroke) {
  vtkPlot* line = chart->AddPlot(vtkChart::LINE);
  line->SetInputData(table, x, y); // the plot keeps the table
  setColour(line, colour);
  line->SetWidth(width);
  line->GetPen()->SetLineType(penType(stroke));
  line->SetLegendVisibility(false);
}

} // namespace

PanelLayout fillNormativePanel(vtkChartXY* chart, const PanelContent& content) {
  PanelLayout layout;
  const CycleCurve& mean = *content.mean;
  const CycleCurve& sd = *content.sd;
  // y range: the curves and the band in whole tens (the legend is outside: no headroom).
  double low = 0.0, high = 0.0;
  for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
    low = std::min(low, mean[k] - sd[k]);
    high = std::max(high, mean[k] + sd[k]);
    for (const PanelCurve& curve : content.curves) {
      low = std::min(low, (*curve.values)[k]);
      high = std::max(high, (*curve.values)[k]);
    }
  }
  const double yMin = 10.0 * std::floor(low / 10.0);
  const double yMax = 10.0 * std::ceil((high + 2.0) / 10.0);
  layout.range = {yMin, yMax};

  auto table = makeTable({"percent", "mean", "low", "high", "right", "left"},
                         static_cast<vtkIdType>(kOutputCycleSamples));
  for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
    const auto row = static_cast<vtkIdType>(k);
    table->SetValue(row, 0, static_cast<double>(k));
    table->SetValue(row, 1, mean[k]);
    table->SetValue(row, 2, mean[k] - sd[k]);
    table->SetValue(row, 3, mean[k] + sd[k]);
    for (std::size_t c = 0; c < content.curves.size() && c < 2; ++c)
      table->SetValue(row, static_cast<vtkIdType>(4 + c), (*content.curves[c].values)[k]);
  }

  chart->SetAutoAxes(false);
  chart->SetAutoSize(false); // placed by the normative chart's layout
  chart->SetShowLegend(false);
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  styleAxis(bottom, content.xTitle);
  bottom->SetRange(0.0, 100.0);
  bottom->SetNumberOfTicks(11);
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  styleAxis(left, content.yTitle);
  left->SetRange(yMin, yMax);

  // The band first, so everything else is drawn over it; one legend row names the mean and
  // the band together, as gait reports do.
  vtkPlot* band = chart->AddPlot(vtkChart::AREA);
  band->SetInputData(table, "percent", "low");
  band->SetInputArray(2, "high");
  setColour(band, kBandColour);
  band->GetPen()->SetLineType(vtkPen::NO_PEN);
  band->SetLegendVisibility(false);

  addLine(chart, table, "percent", "mean", kReferenceColour, 1.5f, Stroke::Dashed);
  for (std::size_t c = 0; c < content.curves.size() && c < 2; ++c) {
    const PanelCurve& curve = content.curves[c];
    addLine(chart, table, "percent", c == 0 ? "right" : "left", curve.colour, curve.width,
            curve.stroke);
    layout.legend.push_back(
        {curve.label, curve.shortLabel, curve.colour, curve.stroke, false, curve.width});
  }
  layout.legend.push_back(
      {content.meanLabel, content.meanShortLabel, kReferenceColour, Stroke::Dashed, true, 1.5f});
  for (const PanelMark& mark : content.marks) {
    if (!std::isfinite(mark.percent))
      continue;
    auto line = makeTable({"x", "y"}, 2);
    line->SetValue(0, 0, mark.percent);
    line->SetValue(0, 1, yMin);
    line->SetValue(1, 0, mark.percent);
    line->SetValue(1, 1, yMax);
    addLine(chart, line, "x", "y", mark.colour, mark.width, mark.stroke);
    if (!mark.label.empty())
      layout.legend.push_back(
          {mark.label, mark.shortLabel, mark.colour, mark.stroke, false, mark.width});
  }
  return layout;
}

void setPanelFonts(vtkChartXY* chart, int labelFont, double chartWidth) {
  chart->GetAxis(vtkAxis::BOTTOM)->SetNumberOfTicks(chartWidth < 36.0 * labelFont ? 6 : 11);
  for (int a : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
    chart->GetAxis(a)->GetLabelProperties()->SetFontSize(labelFont);
    chart->GetAxis(a)->GetTitleProperties()->SetFontSize(labelFont);
  }
}

} // namespace gaitscope::views::detail
