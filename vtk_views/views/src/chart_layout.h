#pragma once
// The gait chart's layout for a viewport size: the title at the top-left (shortened to fit),
// fonts in proportion to the height, the state names and the x title short where the long
// ones do not fit, and the chart (axes, plot, the legend at its right) in the rectangle
// below the title.

class vtkChartXY;
class vtkTextActor;

namespace gaitscope::views::detail {

void layoutGaitChart(vtkChartXY* chart, vtkTextActor* title, int width, int height);

} // namespace gaitscope::views::detail
