#include "chart_layout.h"

#include <algorithm>
#include <string>

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPlot.h>
#include <vtkRect.h>
#include <vtkStringArray.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "gaitscope/solver/cycle_phases.h"
#include "gaitscope_views/text_layout.h"
#include "view_support.h"

using namespace gaitscope::solver;

namespace gaitscope::views::detail {

void layoutGaitChart(vtkChartXY* chart, vtkTextActor* title,
                     std::span<const solver::GaitPhase> phases, int width, int height) {
  const int titleFont = scaledFontSize(kTitleFont, kTitleFloor, height);
  const int labelFont = scaledFontSize(kLabelFont, kLabelFloor, height);
  const int noteFont = scaledFontSize(kNoteFont, kNoteFloor, height);
  title->GetTextProperty()->SetFontSize(titleFont);
  const int titleHeight = fitText(title,
                                  {"Gait cycle: hip \xce\xb8 and knee \xce\xb6",
                                   "Gait cycle: \xce\xb8, \xce\xb6", "\xce\xb8, \xce\xb6"},
                                  width - 2 * kPadPixels);
  placeText(title, kPadPixels, height - kPadPixels);
  for (int a : {vtkAxis::BOTTOM, vtkAxis::TOP, vtkAxis::LEFT}) {
    chart->GetAxis(a)->GetLabelProperties()->SetFontSize(labelFont);
    chart->GetAxis(a)->GetTitleProperties()->SetFontSize(noteFont);
  }
  chart->GetLegend()->GetLabelProperties()->SetFontSize(labelFont);
  chart->GetLegend()->SetSymbolWidth(2 * labelFont);
  // The plot's width, roughly: the chart less the legend (its widest label and symbol) and
  // the left axis. The phases' long labels and the long x title only where they fit.
  int legendLabel = 0;
  for (vtkIdType i = 0; i < chart->GetNumberOfPlots(); ++i)
    legendLabel = std::max(legendLabel, measureText(chart->GetLegend()->GetLabelProperties(),
                                                    chart->GetPlot(i)->GetLabel())[0]);
  const double plotWidth = width - legendLabel - 4 * labelFont - 6 * labelFont;
  vtkTextProperty* labels = chart->GetAxis(vtkAxis::TOP)->GetLabelProperties();
  const bool longLabels = std::all_of(phases.begin(), phases.end(), [&](const GaitPhase& phase) {
    return measureText(labels, phase.label)[0] <
           0.8 * plotWidth * (phase.endFraction - phase.startFraction);
  });
  vtkNew<vtkDoubleArray> middles;
  vtkNew<vtkStringArray> phaseLabels;
  for (const GaitPhase& phase : phases) {
    middles->InsertNextValue(0.5 * (phase.startPercent + phase.endPercent));
    phaseLabels->InsertNextValue(longLabels ? phase.label : phase.abbreviation);
  }
  chart->GetAxis(vtkAxis::TOP)->SetCustomTickPositions(middles, phaseLabels);
  const std::string longTitle = "cycle (%), grid lines at the state boundaries";
  chart->GetAxis(vtkAxis::BOTTOM)
      ->SetTitle(measureText(chart->GetAxis(vtkAxis::BOTTOM)->GetTitleProperties(), longTitle)[0] <
                         plotWidth
                     ? longTitle
                     : "cycle (%)");
  // The chart fills the viewport below the title.
  chart->SetSize(vtkRectf(0.0f, 0.0f, static_cast<float>(width),
                          static_cast<float>(height - titleHeight - kPadPixels)));
}

} // namespace gaitscope::views::detail
