// The Movement Analysis Profile (movement_profile_view.h): rectangles and lines in viewport
// pixels (two polydata with a colour per cell) and text actors, all placed by layout() at
// every size, so nothing overlaps at 640×400 or 3840×2160.
#include "gaitscope_views/movement_profile_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "gaitscope_views/text_layout.h"
#include "pixel_shapes.h"
#include "view_support.h"

using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::views {
namespace {

using detail::PixelShapes;
using detail::Rgb;
using detail::Stroke;

constexpr Rgb kTypicalColour{0.85, 0.85, 0.85};
constexpr Rgb kGpsColour{0.25, 0.25, 0.25};
constexpr Rgb kGridColour{0.88, 0.88, 0.88};
constexpr Rgb kAxisColour{0.10, 0.10, 0.10};
/// Bar centres in slot units: two per variable, a gap between variables, the GPS last.
constexpr std::array<double, 5> kSlots = {0.5, 1.5, 3.1, 4.1, 5.7};
constexpr double kSlotsWidth = 6.2;
constexpr double kBarWidth = 0.62, kTypicalWidth = 0.9;

std::string degrees(double value) {
  if (!std::isfinite(value))
    return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f\xc2\xb0", value);
  return text;
}

/// A round step for about `ticks` intervals over [0, top]: 1, 2 or 5 × 10^k.
double niceStep(double top, int ticks) {
  const double raw = top / ticks;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * power >= raw)
      return m * power;
  return 10.0 * power;
}

} // namespace

struct MovementProfileView::Impl {
  RealismReport report;
  MovementProfile profile;
  vtkNew<vtkRenderer> renderer;
  PixelShapes fills{false};
  PixelShapes strokes{true};
  vtkSmartPointer<vtkTextActor> title, note, yTitle;
  std::vector<vtkSmartPointer<vtkTextActor>> ticks;
  std::array<vtkSmartPointer<vtkTextActor>, 5> values, sides;
  std::array<vtkSmartPointer<vtkTextActor>, 3> variables;
  std::array<vtkSmartPointer<vtkTextActor>, 5> legend;
  std::unique_ptr<ResizeHook> resize;
  std::array<double, 4> plot{}, legendBox{};
  std::array<std::array<double, 4>, 5> bars{};
  double top = 1.0;

  vtkTextActor* text(vtkSmartPointer<vtkTextActor>& actor, bool bold = false) {
    actor = detail::makeText(10, bold);
    renderer->AddActor2D(actor);
    return actor;
  }
  void build();
  void layout(int width, int height);
};

void MovementProfileView::Impl::build() {
  profile = movementProfile(report);
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor2D(fills.actor());
  renderer->AddActor2D(strokes.actor());
  title = detail::makeTitle();
  renderer->AddActor2D(title);
  text(note)->GetTextProperty()->SetVerticalJustificationToTop();
  text(yTitle)->GetTextProperty()->SetOrientation(90.0);
  yTitle->GetTextProperty()->SetJustificationToCentered();
  yTitle->GetTextProperty()->SetVerticalJustificationToCentered();
  yTitle->SetInput("score (deg)");
  for (std::size_t b = 0; b < values.size(); ++b) {
    text(values[b])->GetTextProperty()->SetJustificationToCentered();
    values[b]->SetInput(forDisplay(degrees(profile.bars[b].scoreDeg)).c_str());
    text(sides[b])->GetTextProperty()->SetJustificationToCentered();
    sides[b]->GetTextProperty()->SetVerticalJustificationToTop();
    const ProfileBar& bar = profile.bars[b];
    sides[b]->SetInput(!bar.hasSide ? "both legs" : detail::legName(bar.side));
  }
  const char* names[3] = {"Thigh (\xce\xb8)", "Knee (\xce\xb6)", "GPS"};
  for (std::size_t v = 0; v < variables.size(); ++v) {
    text(variables[v], true)->GetTextProperty()->SetJustificationToCentered();
    variables[v]->GetTextProperty()->SetVerticalJustificationToTop();
    variables[v]->SetInput(forDisplay(names[v]).c_str());
  }
  const char* entries[5] = {"right leg", "left leg", "GPS (both legs)", "typical healthy",
                            "+1.6\xc2\xb0 (MCID)"};
  for (std::size_t e = 0; e < legend.size(); ++e) {
    text(legend[e])->GetTextProperty()->SetVerticalJustificationToCentered();
    legend[e]->SetInput(forDisplay(entries[e]).c_str());
  }
  resize = std::make_unique<ResizeHook>(renderer, [this](int w, int h) { layout(w, h); });
}

void MovementProfileView::Impl::layout(int width, int height) {
  using namespace detail;
  const int titleFont = scaledFontSize(kTitleFont, kTitleFloor, height);
  const int noteFont = scaledFontSize(kNoteFont, kNoteFloor, height);
  const int labelFont = scaledFontSize(kLabelFont, kLabelFloor, height);
  const int textWidth = width - 2 * kPadPixels;
  // Title and note: the class and the GPS first, shortened before they are dropped.
  title->GetTextProperty()->SetFontSize(titleFont);
  const std::string cls = "\"" + report.referenceClass + "\"";
  const std::string gps = degrees(report.scores.gpsDeg);
  const int titleHeight =
      fitText(title,
              {forDisplay("Movement Analysis Profile vs " + cls + ", sagittal GPS " + gps),
               forDisplay("MAP vs " + cls + ", GPS " + gps), forDisplay("MAP, GPS " + gps)},
              textWidth);
  placeText(title, kPadPixels, height - kPadPixels);
  note->GetTextProperty()->SetFontSize(noteFont);
  const int noteHeight = fitText(
      note,
      {forDisplay("Gait Variable Scores (RMS of walk \xe2\x88\x92 reference mean over the cycle) "
                  "and their RMS, the GPS; grey: a typical healthy subject's score"),
       forDisplay("GVS per variable and leg, and the GPS; grey: typical healthy")},
      textWidth);
  placeText(note, kPadPixels, height - kPadPixels - titleHeight - 2);

  // Legend at the right, outside the plot.
  int legendText = 0;
  for (auto& entry : legend) {
    entry->GetTextProperty()->SetFontSize(labelFont);
    legendText = std::max(legendText, measureText(entry->GetTextProperty(), entry->GetInput())[0]);
  }
  const double swatch = 1.6 * labelFont, rowHeight = 1.7 * labelFont;
  const double legendWidth = swatch + 0.6 * labelFont + legendText;
  legendBox = {width - kPadPixels - legendWidth, static_cast<double>(width - kPadPixels), 0.0, 0.0};
  // The plot: left of the legend, below the title and note, above two lines of labels.
  yTitle->GetTextProperty()->SetFontSize(labelFont);
  const double plotTop = height - kPadPixels - titleHeight - noteHeight - 1.8 * labelFont;
  const double plotBottom = kPadPixels + 3.2 * labelFont;
  // Scale: the largest score or typical + MCID, with headroom for the value labels.
  double highest = 1.0;
  for (const ProfileBar& bar : profile.bars) {
    if (std::isfinite(bar.scoreDeg))
      highest = std::max(highest, bar.scoreDeg);
    if (std::isfinite(bar.typicalDeg))
      highest = std::max(highest, bar.typicalDeg + kGpsMcidDeg);
  }
  const int tickCount =
      std::clamp(static_cast<int>((plotTop - plotBottom) / (2.5 * labelFont)), 2, 8);
  const double step = niceStep(highest * 1.12, tickCount);
  top = step * std::ceil(highest * 1.12 / step);
  // Tick labels: as many as there are steps, reused between layouts.
  const int tickLabels = static_cast<int>(std::lround(top / step)) + 1;
  while (static_cast<int>(ticks.size()) < tickLabels) {
    ticks.push_back(detail::makeText(10));
    ticks.back()->GetTextProperty()->SetJustificationToRight();
    ticks.back()->GetTextProperty()->SetVerticalJustificationToCentered();
    renderer->AddActor2D(ticks.back());
  }
  int tickWidth = 0;
  for (int t = 0; t < static_cast<int>(ticks.size()); ++t) {
    ticks[t]->SetVisibility(t < tickLabels);
    char label[32];
    std::snprintf(label, sizeof label, step < 1.0 ? "%.1f" : "%.0f", t * step);
    ticks[t]->SetInput(label);
    ticks[t]->GetTextProperty()->SetFontSize(labelFont);
    tickWidth = std::max(tickWidth, measureText(ticks[t]->GetTextProperty(), label)[0]);
  }
  const double plotLeft = kPadPixels + 1.4 * labelFont + tickWidth + 0.5 * labelFont;
  const double plotRight = legendBox[0] - 1.5 * labelFont;
  plot = {plotLeft, plotRight, plotBottom, plotTop};
  const auto yOf = [&](double deg) { return plotBottom + (plotTop - plotBottom) * deg / top; };
  const double unit = (plotRight - plotLeft) / kSlotsWidth;

  fills.clear();
  strokes.clear();
  for (int t = 0; t < tickLabels; ++t) {
    const double y = yOf(t * step);
    if (t > 0)
      strokes.line(plotLeft, y, plotRight, y, kGridColour);
    placeText(ticks[t], static_cast<int>(plotLeft - 0.4 * labelFont), static_cast<int>(y));
  }
  placeText(yTitle, static_cast<int>(kPadPixels + 0.7 * labelFont),
            static_cast<int>(0.5 * (plotBottom + plotTop)));
  for (std::size_t b = 0; b < profile.bars.size(); ++b) {
    const ProfileBar& bar = profile.bars[b];
    const double centre = plotLeft + kSlots[b] * unit;
    if (std::isfinite(bar.typicalDeg)) {
      fills.rect(centre - kTypicalWidth * unit / 2, centre + kTypicalWidth * unit / 2, plotBottom,
                 yOf(bar.typicalDeg), kTypicalColour);
    }
    const Rgb& colour = !bar.hasSide ? kGpsColour : legColour(bar.side);
    const double height = std::isfinite(bar.scoreDeg) ? yOf(bar.scoreDeg) : plotBottom;
    bars[b] = {centre - kBarWidth * unit / 2, centre + kBarWidth * unit / 2, plotBottom, height};
    fills.rect(bars[b][0], bars[b][1], bars[b][2], bars[b][3], colour);
    if (std::isfinite(bar.typicalDeg))
      strokes.horizontal(centre - kTypicalWidth * unit / 2, centre + kTypicalWidth * unit / 2,
                         yOf(bar.typicalDeg + kGpsMcidDeg), Stroke::Dashed, 0.4 * labelFont,
                         kAxisColour);
    // The value fits its slot: a smaller font where the bars stand close.
    values[b]->GetTextProperty()->SetFontSize(labelFont);
    const int valueWidth = measureText(values[b]->GetTextProperty(), values[b]->GetInput())[0];
    if (valueWidth > 0.95 * unit)
      values[b]->GetTextProperty()->SetFontSize(
          std::max(kLabelFloor - 2, static_cast<int>(labelFont * 0.95 * unit / valueWidth)));
    placeText(values[b], static_cast<int>(centre), static_cast<int>(height + 0.3 * labelFont));
    sides[b]->GetTextProperty()->SetFontSize(labelFont);
    placeText(sides[b], static_cast<int>(centre), static_cast<int>(plotBottom - 0.3 * labelFont));
  }
  const double groups[3] = {(kSlots[0] + kSlots[1]) / 2, (kSlots[2] + kSlots[3]) / 2, kSlots[4]};
  for (std::size_t v = 0; v < variables.size(); ++v) {
    variables[v]->GetTextProperty()->SetFontSize(labelFont);
    placeText(variables[v], static_cast<int>(plotLeft + groups[v] * unit),
              static_cast<int>(plotBottom - 1.7 * labelFont));
  }
  // Axes over the grid and bars' bases.
  strokes.line(plotLeft, plotBottom, plotRight, plotBottom, kAxisColour);
  strokes.line(plotLeft, plotBottom, plotLeft, plotTop, kAxisColour);
  // Legend rows, vertically centred on the plot.
  const double legendHeight = legend.size() * rowHeight;
  const double legendTop = 0.5 * (plotBottom + plotTop) + legendHeight / 2;
  legendBox[2] = legendTop - legendHeight;
  legendBox[3] = legendTop;
  const Rgb swatches[4] = {kRightLegColour, kLeftLegColour, kGpsColour, kTypicalColour};
  for (std::size_t e = 0; e < legend.size(); ++e) {
    const double y = legendTop - (e + 0.5) * rowHeight;
    if (e < 4)
      fills.rect(legendBox[0], legendBox[0] + swatch, y - 0.35 * labelFont, y + 0.35 * labelFont,
                 swatches[e]);
    else
      strokes.horizontal(legendBox[0], legendBox[0] + swatch, y, Stroke::Dashed, 0.4 * labelFont,
                         kAxisColour);
    placeText(legend[e], static_cast<int>(legendBox[0] + swatch + 0.6 * labelFont),
              static_cast<int>(y));
  }
  fills.commit();
  strokes.commit();
}

MovementProfileView::MovementProfileView(const RealismReport& report)
    : impl_(std::make_unique<Impl>()) {
  impl_->report = report;
  impl_->build();
}

MovementProfileView::~MovementProfileView() = default;

vtkRenderer* MovementProfileView::renderer() const {
  return impl_->renderer;
}

const MovementProfile& MovementProfileView::profile() const {
  return impl_->profile;
}

std::array<double, 4> MovementProfileView::plotArea() const {
  return impl_->plot;
}

std::array<double, 4> MovementProfileView::barRect(std::size_t bar) const {
  return impl_->bars.at(bar);
}

std::array<double, 4> MovementProfileView::legendBox() const {
  return impl_->legendBox;
}

double MovementProfileView::scaleTopDeg() const {
  return impl_->top;
}

std::vector<vtkTextActor*> MovementProfileView::textActors() const {
  const Impl& v = *impl_;
  std::vector<vtkTextActor*> out = {v.title, v.note, v.yTitle};
  for (const auto& group : {std::cref(v.values), std::cref(v.sides), std::cref(v.legend)})
    for (const auto& text : group.get())
      out.push_back(text);
  for (const auto& text : v.variables)
    out.push_back(text);
  for (const auto& text : v.ticks)
    if (text->GetVisibility())
      out.push_back(text);
  return out;
}

void MovementProfileView::layoutNow(int width, int height) {
  impl_->layout(width, height);
}

} // namespace gaitscope::views
