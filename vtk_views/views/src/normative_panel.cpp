// One panel of the normative chart (normative_panel.h).
#include "normative_panel.h"

#include <algorithm>
#include <cmath>

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::views::detail {
namespace {

constexpr Rgb kBandColour{0.84, 0.84, 0.84};      // ±1 SD, opaque light grey
constexpr Rgb kReferenceColour{0.30, 0.30, 0.30}; // the reference mean

unsigned char byte(double channel) {
  return static_cast<unsigned char>(std::lround(255.0 * std::clamp(channel, 0.0, 1.0)));
}

void setColour(vtkPlot* plot, const Rgb& rgb) {
  plot->SetColor(byte(rgb[0]), byte(rgb[1]), byte(rgb[2]), 255);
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
  axis->SetTitle(title);
  axis->GetTitleProperties()->SetFontFamilyToArial();
  axis->GetTitleProperties()->SetFontSize(11);
  axis->GetTitleProperties()->BoldOff();
  axis->GetLabelProperties()->SetFontFamilyToArial();
  axis->GetLabelProperties()->SetFontSize(10);
  axis->SetBehavior(vtkAxis::FIXED);
}

void addLine(vtkChartXY* chart, vtkTable* table, const char* x, const char* y, const Rgb& colour,
             float width, int lineType, const std::string& label, PanelLayout& layout) {
  vtkPlot* line = chart->AddPlot(vtkChart::LINE);
  line->SetInputData(table, x, y); // the plot keeps the table
  setColour(line, colour);
  line->SetWidth(width);
  line->GetPen()->SetLineType(lineType);
  line->SetLabel(label);
  line->SetLegendVisibility(!label.empty());
  if (!label.empty())
    layout.legend.push_back(label);
}

} // namespace

PanelLayout fillNormativePanel(vtkChartXY* chart, const PanelContent& content) {
  PanelLayout layout;
  const CycleCurve& mean = *content.mean;
  const CycleCurve& sd = *content.sd;
  // y range: the curve and the band, with headroom above for the legend.
  double low = 0.0, high = 0.0;
  for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
    low = std::min(low, mean[k] - sd[k]);
    high = std::max(high, mean[k] + sd[k]);
    if (content.model) {
      low = std::min(low, (*content.model)[k]);
      high = std::max(high, (*content.model)[k]);
    }
  }
  const double yMin = 10.0 * std::floor(low / 10.0);
  const double yMax = 10.0 * std::ceil((high + 0.7 * (high - yMin)) / 10.0);
  layout.range = {yMin, yMax};

  auto table = makeTable({"percent", "model", "mean", "low", "high"},
                         static_cast<vtkIdType>(kOutputCycleSamples));
  for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
    const auto row = static_cast<vtkIdType>(k);
    table->SetValue(row, 0, static_cast<double>(k));
    table->SetValue(row, 1, content.model ? (*content.model)[k] : 0.0);
    table->SetValue(row, 2, mean[k]);
    table->SetValue(row, 3, mean[k] - sd[k]);
    table->SetValue(row, 4, mean[k] + sd[k]);
  }

  chart->SetAutoAxes(false);
  chart->SetShowLegend(true);
  vtkChartLegend* legend = chart->GetLegend();
  legend->SetHorizontalAlignment(content.legendAlignment);
  legend->SetVerticalAlignment(vtkChartLegend::TOP);
  legend->GetLabelProperties()->SetFontFamilyToArial();
  legend->GetLabelProperties()->SetFontSize(10);
  legend->SetInline(true);
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  styleAxis(bottom, content.xTitle);
  bottom->SetRange(0.0, 100.0);
  bottom->SetNumberOfTicks(11);
  chart->SetTitle(content.title);
  chart->GetTitleProperties()->SetFontFamilyToArial();
  chart->GetTitleProperties()->SetFontSize(10);
  chart->GetTitleProperties()->BoldOff();
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  styleAxis(left, content.yTitle);
  left->SetRange(yMin, yMax);

  // The band first, so everything else is drawn over it; it is named with the mean (one
  // legend row for both, as gait reports do).
  vtkPlot* band = chart->AddPlot(vtkChart::AREA);
  band->SetInputData(table, "percent", "low");
  band->SetInputArray(2, "high");
  setColour(band, kBandColour);
  band->GetPen()->SetLineType(vtkPen::NO_PEN);
  band->SetLegendVisibility(false);

  addLine(chart, table, "percent", "mean", kReferenceColour, 1.5f, vtkPen::DASH_LINE,
          content.meanLabel, layout);
  if (content.model)
    addLine(chart, table, "percent", "model", content.modelColour, 2.5f, vtkPen::SOLID_LINE,
            content.modelLabel, layout);
  for (const PanelMark& mark : content.marks) {
    if (!std::isfinite(mark.percent))
      continue;
    auto line = makeTable({"x", "y"}, 2);
    line->SetValue(0, 0, mark.percent);
    line->SetValue(0, 1, yMin);
    line->SetValue(1, 0, mark.percent);
    line->SetValue(1, 1, yMax);
    addLine(chart, line, "x", "y", mark.colour, 1.5f, mark.lineType, mark.label, layout);
  }
  return layout;
}

} // namespace gaitscope::views::detail
