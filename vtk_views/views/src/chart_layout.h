#pragma once
// The gait chart's layout for a viewport size: the title at the top-left (shortened to fit),
// fonts in proportion to the height, the phases' labels over their bands (abbreviated where
// the labels do not fit) and the x title short where the long one does not fit, and the chart
// (axes, plot, the legend at its right) in the rectangle below the title.

#include <span>

#include "gaitscope/solver/cycle_phases.h"

class vtkChartXY;
class vtkTextActor;

namespace gaitscope::views::detail {

void layoutGaitChart(vtkChartXY* chart, vtkTextActor* title,
                     std::span<const solver::GaitPhase> phases, int width, int height);

} // namespace gaitscope::views::detail
