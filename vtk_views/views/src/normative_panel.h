#pragma once
// One panel of the normative chart (normative_chart.h): a vtkChartXY with both legs' curves
// over the gait cycle, the reference mean and its ±1 SD band behind them, and vertical marks
// (foot off). The chart draws no legend of its own: the panel's entries are returned for the
// legend the normative chart draws outside the plot.

#include <string>
#include <utility>
#include <vector>

#include "gaitscope/analysis/realism.h"
#include "pixel_shapes.h"
#include "view_support.h"

class vtkChartXY;

namespace gaitscope::views::detail {

/// A vertical line across the panel (a foot off), % of the cycle.
struct PanelMark {
  double percent = 0.0; ///< NaN: not drawn
  Rgb colour{};
  Stroke stroke = Stroke::Dotted;
  std::string label;      ///< legend entry; empty: none
  std::string shortLabel; ///< the entry where the full one would crowd the plot
  float width = 1.5f;
};

/// A curve of the walk (one leg).
struct PanelCurve {
  const analysis::CycleCurve* values = nullptr;
  Rgb colour{};
  std::string label; ///< legend entry (its GVS)
  std::string shortLabel;
  /// The right leg solid, the left dashed over it: where a symmetric walk's two curves
  /// coincide both colours still show (wide lines are not drawn wider here: no use).
  Stroke stroke = Stroke::Solid;
  float width = 2.5f;
};

/// What one panel shows.
struct PanelContent {
  std::vector<PanelCurve> curves; ///< the legs with a complete stride (none: the reference only)
  const analysis::CycleCurve* mean = nullptr;
  const analysis::CycleCurve* sd = nullptr;
  std::string meanLabel; ///< legend entry of the mean (and its band)
  std::string meanShortLabel;
  std::string xTitle; ///< empty: none (the upper panel)
  std::string yTitle;
  std::vector<PanelMark> marks;
};

/// One legend row: a line sample (over a band swatch for the reference) and its label.
struct LegendEntry {
  std::string label;
  std::string shortLabel; ///< for a narrow viewport
  Rgb colour{};
  Stroke stroke = Stroke::Solid;
  bool band = false; ///< drawn over the ±1 SD band's colour
  float width = 2.0f;
};

/// What a filled panel holds: its fixed y range, degrees, and its legend entries in order.
struct PanelLayout {
  std::pair<double, double> range;
  std::vector<LegendEntry> legend;
};

/// The ±1 SD band's colour (opaque light grey) and the reference's line colour.
inline constexpr Rgb kBandColour{0.84, 0.84, 0.84};
inline constexpr Rgb kReferenceColour{0.30, 0.30, 0.30};

/// Fills `chart` with `content`: the band first (opaque, so the mean, the curves and the
/// marks are drawn over it), then the mean (dashed), the curves (solid) and the marks.
PanelLayout fillNormativePanel(vtkChartXY* chart, const PanelContent& content);

/// The panel's fonts (DejaVu, pixels): tick labels and axis titles; x ticks every 10 %, or
/// every 20 % when the plot is narrow for its font.
void setPanelFonts(vtkChartXY* chart, int labelFont, double chartWidth);

} // namespace gaitscope::views::detail
