#pragma once
// One panel of the normative chart (normative_chart.h): a vtkChartXY with a model curve over
// the gait cycle, the reference mean and its ±1 SD band behind it, and vertical marks.

#include <string>
#include <utility>
#include <vector>

#include "gaitscope/analysis/realism.h"
#include "view_support.h"

class vtkChartXY;

namespace gaitscope::views::detail {

/// A vertical line across the panel (a foot off), % of the cycle.
struct PanelMark {
  double percent = 0.0; ///< NaN: not drawn
  Rgb colour{};
  int lineType = 0;  ///< vtkPen line type
  std::string label; ///< legend entry; empty: none
};

/// What one panel shows.
struct PanelContent {
  const analysis::CycleCurve* model = nullptr; ///< nullptr: no complete stride, the reference only
  const analysis::CycleCurve* mean = nullptr;
  const analysis::CycleCurve* sd = nullptr;
  Rgb modelColour{};
  std::string modelLabel; ///< legend entry of the model's curve (its GVS)
  std::string meanLabel;  ///< legend entry of the mean (and its band)
  std::string title;      ///< what is compared with what
  std::string xTitle;     ///< empty: none (the upper panel)
  std::string yTitle;
  int legendAlignment = 0; ///< vtkChartLegend horizontal alignment (where the curves leave room)
  std::vector<PanelMark> marks;
};

/// What a filled panel holds: its fixed y range, degrees, and its legend entries in order.
struct PanelLayout {
  std::pair<double, double> range;
  std::vector<std::string> legend;
};

/// Fills `chart` with `content`: the band first (opaque, so the mean, the model and the marks
/// are drawn over it), then the mean (dashed), the model (solid) and the marks.
PanelLayout fillNormativePanel(vtkChartXY* chart, const PanelContent& content);

} // namespace gaitscope::views::detail
