// The gait chart's normative mode (normative_chart.h): two vtkChartXY panels, one above the
// other, placed by layoutText() below the title with their legends drawn outside the plots
// at the right (text actors and pixel shapes), painted once and then restored from a
// snapshot with the cursor drawn over it, like the gait chart. The ±1 SD bands are opaque
// area plots added first, so the reference mean and the legs' curves are drawn over them (no
// translucency: see docs/performance.md). Fonts are DejaVu, in proportion to the height.
#include "gaitscope_views/normative_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <vtkActor2D.h>
#include <vtkAxis.h>
#include <vtkCellArray.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRect.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkVector.h>

#include "gaitscope/analysis/gait_events.h"
#include "gaitscope_views/text_layout.h"
#include "normative_panel.h"
#include "pixel_shapes.h"
#include "view_support.h"
#include "viewport_snapshot.h"

using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::views {
namespace {

using detail::Stroke;

constexpr detail::Rgb kReferenceMarkColour{0.30, 0.30, 0.30}; // the reference's foot off

std::string degrees(double value) {
  if (!std::isfinite(value))
    return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f\xc2\xb0", value);
  return text;
}

std::string percent(double value) {
  if (!std::isfinite(value))
    return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%.0f %%", value);
  return text;
}

} // namespace

struct NormativeChart::Impl {
  std::span<const FrameData> frames;
  RealismReport report;
  Side leg = Side::Right;
  int current = 0;
  std::optional<double> cursor;
  std::vector<Stride> strides;    ///< the leg's complete strides in the frames, in order
  std::vector<GaitEvent> strikes; ///< the leg's foot strikes in the frames, in order
  std::array<std::pair<double, double>, 2> ranges{};
  std::array<std::vector<detail::LegendEntry>, 2> legends;

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkContextActor> contextActor;
  std::array<vtkNew<vtkChartXY>, 2> charts; // indexed by NormativePanel
  // The legends, outside the plots: swatches, line samples (thick and thin), labels.
  detail::PixelShapes legendFills{false};
  detail::PixelShapes legendHeavy{true, 4.5f};
  detail::PixelShapes legendThick{true, 2.0f};
  detail::PixelShapes legendThin{true, 1.5f};
  std::array<std::vector<vtkSmartPointer<vtkTextActor>>, 2> legendTexts;
  /// Each panel's title above it: what is compared with what, longest first (the last one
  /// wraps where none fits).
  std::array<std::vector<std::string>, 2> panelTitles{
      {{"thigh \xce\xb8 vs hip flexion - pelvic tilt (band: hip flexion SD, a stand-in)",
        "thigh \xce\xb8 vs hip flexion - pelvic tilt (SD: a stand-in)"},
       {"knee \xce\xb6 vs knee flexion"}}};
  std::array<vtkSmartPointer<vtkTextActor>, 2> panelTitleTexts;
  vtkSmartPointer<vtkTextActor> title;
  vtkSmartPointer<vtkTextActor> note;
  std::string headingText, shorterHeadingText, shortHeadingText, noteText;
  std::unique_ptr<ResizeHook> resize;
  std::unique_ptr<detail::ViewportSnapshot> snapshot;
  vtkNew<vtkPolyData> cursorLines;
  vtkNew<vtkActor2D> cursorActor;
  // Plot areas, panel rectangles and legend boxes in viewport pixels: left, right, bottom,
  // top, per panel.
  std::array<std::array<double, 4>, 2> plotAreas{}, panelRects{}, legendBoxes{};

  void build();
  /// The leg's strides and foot strikes in `frames`.
  void findStrides();
  /// The content of a panel: the leg's curve against the reference, with both foot offs.
  detail::PanelContent panelContent(NormativePanel panel) const;
  void readPlotAreas();
  void placeCursor();
  void update();
  void layoutText(int width, int height);
  std::optional<double> inOpenStride(const FrameData& frame) const;
};

detail::PanelContent NormativeChart::Impl::panelContent(NormativePanel panel) const {
  const NormalisedCycle& c = report.cycle;
  const bool thigh = panel == NormativePanel::Thigh;
  const std::string className = "\"" + report.referenceClass + "\"";
  detail::PanelContent content;
  for (const Side side : detail::kSides) {
    if (report.strides(side) == 0)
      continue;
    const auto s = static_cast<std::size_t>(side);
    content.curves.push_back(
        {thigh ? &c.thighDeg[s] : &c.kneeDeg[s], detail::legColour(side),
         std::string(detail::legName(side)) + (thigh ? " \xce\xb8" : " \xce\xb6") + ", GVS " +
             degrees(thigh ? report.scores.gvsThighDeg[s] : report.scores.gvsKneeDeg[s]),
         (side == Side::Right ? "R " : "L ") +
             degrees(thigh ? report.scores.gvsThighDeg[s] : report.scores.gvsKneeDeg[s]),
         side == Side::Right ? Stroke::Solid : Stroke::Dashed, 2.5f});
  }
  content.mean = thigh ? &c.referenceThighMeanDeg : &c.referenceKneeMeanDeg;
  content.sd = thigh ? &c.referenceThighSdDeg : &c.referenceKneeSdDeg;
  content.meanLabel = className + " mean \xc2\xb1" + std::string("1 SD");
  content.meanShortLabel = "ref. \xc2\xb1" + std::string("1 SD");
  // The panel's title says what is compared (and that the thigh's SD is a stand-in).
  content.xTitle = thigh ? "" : "gait cycle (%), foot strike to foot strike";
  content.yTitle = thigh ? "thigh (deg)" : "knee (deg)";
  // Foot off: drawn in both panels, named in the knee panel's legend.
  for (const Side side : detail::kSides) {
    const double own = report.strides(side) > 0 ? report.footOffPercent(side) : kNotAvailable;
    content.marks.push_back(
        {own, detail::legColour(side), side == Side::Right ? Stroke::Dotted : Stroke::Dashed,
         thigh ? "" : std::string(detail::legName(side)) + " foot off " + percent(own),
         thigh ? "" : std::string(side == Side::Right ? "R" : "L") + " off " + percent(own), 1.5f});
  }
  content.marks.push_back(
      {report.referenceFootOffPercent, kReferenceMarkColour, Stroke::DashDot,
       thigh ? "" : className + " foot off " + percent(report.referenceFootOffPercent),
       thigh ? "" : "ref. off " + percent(report.referenceFootOffPercent)});
  return content;
}

void NormativeChart::Impl::findStrides() {
  strides.clear();
  strikes.clear();
  const GaitEventLog log = detectGaitEvents(frames);
  for (const Stride& stride : log.strides)
    if (stride.side == leg)
      strides.push_back(stride);
  for (const GaitEvent& event : log.events)
    if (event.side == leg && event.type == GaitEventType::FootStrike)
      strikes.push_back(event);
}

void NormativeChart::Impl::build() {
  findStrides();

  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(contextActor);
  for (const NormativePanel panel : {NormativePanel::Thigh, NormativePanel::Knee}) {
    const auto p = static_cast<std::size_t>(panel);
    contextActor->GetScene()->AddItem(charts[p]);
    const detail::PanelLayout layout = detail::fillNormativePanel(charts[p], panelContent(panel));
    ranges[p] = layout.range;
    legends[p] = layout.legend;
    for (std::string& candidate : panelTitles[p])
      candidate = forDisplay(candidate);
    panelTitleTexts[p] = detail::makeText(10);
    panelTitleTexts[p]->GetTextProperty()->SetVerticalJustificationToTop();
    renderer->AddActor2D(panelTitleTexts[p]);
    for (std::size_t e = 0; e < legends[p].size(); ++e) {
      legendTexts[p].push_back(detail::makeText(10));
      legendTexts[p].back()->GetTextProperty()->SetVerticalJustificationToCentered();
      legendTexts[p].back()->SetInput(forDisplay(legends[p][e].label).c_str());
      renderer->AddActor2D(legendTexts[p].back());
    }
  }
  for (detail::PixelShapes* shapes : {&legendFills, &legendHeavy, &legendThick, &legendThin})
    renderer->AddActor2D(shapes->actor());

  char heading[200];
  std::snprintf(heading, sizeof heading, "Normative: both legs vs \"%s\", sagittal GPS %s",
                report.referenceClass.c_str(), degrees(report.scores.gpsDeg).c_str());
  headingText = forDisplay(heading);
  std::snprintf(heading, sizeof heading, "Both legs vs \"%s\", GPS %s",
                report.referenceClass.c_str(), degrees(report.scores.gpsDeg).c_str());
  shorterHeadingText = forDisplay(heading);
  std::snprintf(heading, sizeof heading, "vs \"%s\", GPS %s", report.referenceClass.c_str(),
                degrees(report.scores.gpsDeg).c_str());
  shortHeadingText = forDisplay(heading);
  title = detail::makeTitle();
  renderer->AddActor2D(title);
  note = detail::makeText(11);
  note->GetTextProperty()->SetVerticalJustificationToTop(); // placed by its top edge
  const bool right = report.strides(Side::Right) > 0, left = report.strides(Side::Left) > 0;
  if (!right || !left)
    noteText = std::string("no complete stride of ") +
               (!right && !left ? "either leg"
                : !right        ? "the right leg"
                                : "the left leg") +
               " (foot strike to the next of the same foot): walk at least 2 cycles";
  renderer->AddActor2D(note);
  resize = std::make_unique<ResizeHook>(renderer, [this](int w, int h) { layoutText(w, h); });

  snapshot = std::make_unique<detail::ViewportSnapshot>(renderer);
  snapshot->addStaticProp(contextActor);
  snapshot->addStaticProp(title);
  snapshot->addStaticProp(note);
  for (const auto& texts : legendTexts)
    for (const auto& text : texts)
      snapshot->addStaticProp(text);
  for (const auto& text : panelTitleTexts)
    snapshot->addStaticProp(text);
  for (detail::PixelShapes* shapes : {&legendFills, &legendHeavy, &legendThick, &legendThin})
    snapshot->addStaticProp(shapes->actor());
  snapshot->onPaintedLive([this] { readPlotAreas(); });

  // The cursor: one black segment per panel, drawn over the snapshot.
  vtkNew<vtkPoints> ends;
  ends->SetNumberOfPoints(4);
  cursorLines->SetPoints(ends);
  vtkNew<vtkCellArray> segments;
  const vtkIdType first[2] = {0, 1}, second[2] = {2, 3};
  segments->InsertNextCell(2, first);
  segments->InsertNextCell(2, second);
  cursorLines->SetLines(segments);
  vtkNew<vtkPolyDataMapper2D> mapper; // points in viewport pixels
  mapper->SetInputData(cursorLines);
  cursorActor->SetMapper(mapper);
  cursorActor->GetProperty()->SetColor(0.0, 0.0, 0.0);
  cursorActor->GetProperty()->SetLineWidth(1.5);
  renderer->AddActor2D(cursorActor);
}

// Title, note, the two panels below them and their legends at the right, in fonts that
// follow the viewport height (as every view's): nothing overlaps from 640×400 to 3840×2160.
void NormativeChart::Impl::layoutText(int width, int height) {
  using namespace detail;
  const int textWidth = width - 2 * kPadPixels;
  const int labelFont = scaledFontSize(kLabelFont, kLabelFloor, height);
  title->GetTextProperty()->SetFontSize(scaledFontSize(kTitleFont, kTitleFloor, height));
  // Shortened, then wrapped: the class and the GPS are never dropped.
  const int titleHeight =
      fitText(title, {headingText, shorterHeadingText, shortHeadingText}, textWidth);
  placeText(title, kPadPixels, height - kPadPixels);
  note->GetTextProperty()->SetFontSize(scaledFontSize(kNoteFont, kNoteFloor, height));
  const int noteHeight = noteText.empty() ? 0 : fitText(note, {noteText}, textWidth) + 2;
  if (noteText.empty())
    note->SetInput("");
  placeText(note, kPadPixels, height - kPadPixels - titleHeight - 2);

  // The legend column: the widest label of either panel and its sample; the short labels
  // where the full ones would take more than a third of the width.
  const double sample = 2.2 * labelFont, gap = 0.5 * labelFont, row = 1.5 * labelFont;
  int widest = 0;
  for (const bool shortLabels : {false, true}) {
    widest = 0;
    for (std::size_t p = 0; p < 2; ++p)
      for (std::size_t e = 0; e < legends[p].size(); ++e) {
        vtkTextActor* text = legendTexts[p][e];
        text->GetTextProperty()->SetFontSize(labelFont);
        const LegendEntry& entry = legends[p][e];
        text->SetInput(
            forDisplay(shortLabels && !entry.shortLabel.empty() ? entry.shortLabel : entry.label)
                .c_str());
        widest = std::max(widest, measureText(text->GetTextProperty(), text->GetInput())[0]);
      }
    if (widest + gap + sample <= width / 3.0)
      break;
  }
  const double legendLeft = width - kPadPixels - widest - gap - sample;
  const float chartWidth = static_cast<float>(std::max(legendLeft - labelFont, 1.0));
  // The panels share the height below the title and note, the thigh above.
  const double top = height - kPadPixels - titleHeight - noteHeight - 0.3 * labelFont;
  const double panelHeight = std::max((top - kPadPixels) / 2.0, 1.0);
  for (PixelShapes* shapes : {&legendFills, &legendHeavy, &legendThick, &legendThin})
    shapes->clear();
  const int panelFont = scaledFontSize(kNoteFont, kNoteFloor, height);
  for (const NormativePanel panel : {NormativePanel::Thigh, NormativePanel::Knee}) {
    const auto p = static_cast<std::size_t>(panel);
    const double bottom = panel == NormativePanel::Thigh ? kPadPixels + panelHeight : kPadPixels;
    setPanelFonts(charts[p], labelFont, chartWidth);
    // The panel's title at its top, left-aligned with the figure's, the chart below it.
    panelTitleTexts[p]->GetTextProperty()->SetFontSize(panelFont);
    const int titleLines =
        fitText(panelTitleTexts[p], panelTitles[p], static_cast<int>(chartWidth) - kPadPixels);
    placeText(panelTitleTexts[p], kPadPixels, static_cast<int>(bottom + panelHeight));
    const double chartHeight = std::max(panelHeight - titleLines - 0.2 * labelFont, 1.0);
    charts[p]->SetSize(
        vtkRectf(0.0f, static_cast<float>(bottom), chartWidth, static_cast<float>(chartHeight)));
    panelRects[p] = {0.0, chartWidth, bottom, bottom + panelHeight};
    // Rows centred on the panel.
    const double rows = static_cast<double>(legends[p].size());
    const double first = bottom + panelHeight / 2.0 + (rows - 1.0) * row / 2.0;
    legendBoxes[p] = {legendLeft, static_cast<double>(width - kPadPixels),
                      first - (rows - 0.5) * row, first + 0.5 * row};
    for (std::size_t e = 0; e < legends[p].size(); ++e) {
      const LegendEntry& entry = legends[p][e];
      const double y = first - static_cast<double>(e) * row;
      if (entry.band)
        legendFills.rect(legendLeft, legendLeft + sample, y - 0.4 * labelFont, y + 0.4 * labelFont,
                         kBandColour);
      (entry.width > 3.0f   ? legendHeavy
       : entry.width > 1.8f ? legendThick
                            : legendThin)
          .horizontal(legendLeft, legendLeft + sample, y, entry.stroke, 0.45 * labelFont,
                      entry.colour);
      placeText(legendTexts[p][e], static_cast<int>(legendLeft + sample + gap),
                static_cast<int>(y));
    }
  }
  for (PixelShapes* shapes : {&legendFills, &legendHeavy, &legendThick, &legendThin})
    shapes->commit();
}

void NormativeChart::Impl::readPlotAreas() {
  for (std::size_t p = 0; p < 2; ++p) {
    vtkAxis* bottom = charts[p]->GetAxis(vtkAxis::BOTTOM);
    vtkAxis* left = charts[p]->GetAxis(vtkAxis::LEFT);
    plotAreas[p] = {bottom->GetPoint1()[0], bottom->GetPoint2()[0], left->GetPoint1()[1],
                    left->GetPoint2()[1]};
  }
  placeCursor();
}

void NormativeChart::Impl::placeCursor() {
  const bool laidOut = plotAreas[0][1] > plotAreas[0][0];
  cursorActor->SetVisibility(cursor.has_value() && laidOut);
  if (!cursor || !laidOut)
    return;
  vtkPoints* ends = cursorLines->GetPoints();
  for (std::size_t p = 0; p < 2; ++p) {
    const auto& area = plotAreas[p];
    const double x = area[0] + (*cursor / 100.0) * (area[1] - area[0]);
    ends->SetPoint(static_cast<vtkIdType>(2 * p), x, area[2], 0.0);
    ends->SetPoint(static_cast<vtkIdType>(2 * p + 1), x, area[3], 0.0);
  }
  ends->Modified();
}

void NormativeChart::Impl::update() {
  cursor.reset();
  if (!frames.empty()) {
    const FrameData& frame = frames[static_cast<std::size_t>(current)];
    // A foot strike ends one stride and starts the next: it is 0 % of the one it starts,
    // 100 % of one it only ends (the last before a turn or the end of the walk).
    const auto at = [&](const Stride& stride) {
      return 100.0 * (frame.time - stride.strikeTimeSeconds) / stride.durationSeconds();
    };
    for (const Stride& stride : strides)
      if (stride.strikeFrame <= current && current < stride.nextStrikeFrame)
        cursor = at(stride);
    if (!cursor)
      for (const Stride& stride : strides)
        if (current == stride.nextStrikeFrame)
          cursor = at(stride);
    if (!cursor)
      cursor = inOpenStride(frame);
  }
  placeCursor();
}

std::optional<double> NormativeChart::Impl::inOpenStride(const FrameData& frame) const {
  // The frames may end before the stride closes (a render keeps only the frames its
  // picture needs): after the leg's last foot strike, with no stop or turn since, the
  // place is the time since that strike over the walk's mean stride duration.
  const double mean = report.events.legs[static_cast<std::size_t>(leg)].durationSeconds;
  const GaitEvent* last = nullptr;
  for (const GaitEvent& strike : strikes)
    if (strike.frame <= current)
      last = &strike;
  if (!last || !(mean > 0.0))
    return std::nullopt;
  for (int k = last->frame; k <= current; ++k)
    if (!frames[static_cast<std::size_t>(k)].walking())
      return std::nullopt;
  const double percent = 100.0 * (frame.time - last->timeSeconds) / mean;
  return percent <= 100.0 ? std::optional(percent) : std::nullopt;
}

NormativeChart::NormativeChart(std::span<const FrameData> frames, const RealismReport& report,
                               Side leg)
    : impl_(std::make_unique<Impl>()) {
  impl_->frames = frames;
  impl_->report = report;
  impl_->leg = leg;
  impl_->build();
  impl_->update();
}

NormativeChart::~NormativeChart() = default;

vtkRenderer* NormativeChart::renderer() const {
  return impl_->renderer;
}

void NormativeChart::setFrames(std::span<const FrameData> frames) {
  impl_->frames = frames;
  impl_->findStrides();
  setFrame(impl_->current);
}

void NormativeChart::setFrame(int index) {
  impl_->current = detail::clampFrame(index, impl_->frames.size());
  impl_->update();
}

int NormativeChart::frame() const {
  return impl_->current;
}

Side NormativeChart::leg() const {
  return impl_->leg;
}

const RealismReport& NormativeChart::report() const {
  return impl_->report;
}

std::optional<double> NormativeChart::cursorPercent() const {
  return impl_->cursor;
}

std::string NormativeChart::panelTitle(NormativePanel panel) const {
  return impl_->panelTitles[static_cast<std::size_t>(panel)].front();
}

std::vector<std::string> NormativeChart::legendLabels(NormativePanel panel) const {
  std::vector<std::string> labels;
  for (const detail::LegendEntry& entry : impl_->legends[static_cast<std::size_t>(panel)])
    labels.push_back(entry.label);
  return labels;
}

std::pair<double, double> NormativeChart::angleRangeDeg(NormativePanel panel) const {
  return impl_->ranges[static_cast<std::size_t>(panel)];
}

std::array<double, 4> NormativeChart::panelRectPixels(NormativePanel panel) const {
  return impl_->panelRects[static_cast<std::size_t>(panel)];
}

std::array<double, 4> NormativeChart::plotAreaPixels(NormativePanel panel) const {
  return impl_->plotAreas[static_cast<std::size_t>(panel)];
}

std::array<double, 4> NormativeChart::legendAreaPixels(NormativePanel panel) const {
  return impl_->legendBoxes[static_cast<std::size_t>(panel)];
}

std::vector<vtkTextActor*> NormativeChart::textActors() const {
  std::vector<vtkTextActor*> out = {impl_->title, impl_->note, impl_->panelTitleTexts[0],
                                    impl_->panelTitleTexts[1]};
  for (const auto& texts : impl_->legendTexts)
    for (const auto& text : texts)
      out.push_back(text);
  return out;
}

std::array<double, 3> NormativeChart::footOffMarksPercent() const {
  const RealismReport& r = impl_->report;
  const auto own = [&](Side side) {
    return r.strides(side) > 0 ? r.footOffPercent(side) : kNotAvailable;
  };
  return {own(Side::Right), own(Side::Left), r.referenceFootOffPercent};
}

} // namespace gaitscope::views
