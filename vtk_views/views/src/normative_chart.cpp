// The gait chart's normative mode (normative_chart.h): two vtkChartXY panels in a
// vtkChartMatrix, painted once and then restored from a snapshot with the cursor drawn over
// it, like the gait chart. The ±1 SD bands are opaque area plots added first, so the
// reference mean and the model's curve are drawn over them (no translucency: see
// docs/performance.md).
#include "gaitscope_views/normative_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <vtkActor2D.h>
#include <vtkAxis.h>
#include <vtkCellArray.h>
#include <vtkChartLegend.h>
#include <vtkChartMatrix.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkVector.h>

#include "gaitscope/analysis/gait_events.h"
#include "gaitscope_views/text_layout.h"
#include "normative_panel.h"
#include "view_support.h"
#include "viewport_snapshot.h"

using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::views {
namespace {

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
  std::array<std::vector<std::string>, 2> legends;

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkContextActor> contextActor;
  vtkNew<vtkChartMatrix> matrix;
  std::array<vtkChartXY*, 2> charts{}; // indexed by NormativePanel
  vtkSmartPointer<vtkTextActor> title;
  vtkSmartPointer<vtkTextActor> note;
  std::string headingText, noteText;
  std::unique_ptr<ResizeHook> resize;
  std::unique_ptr<detail::ViewportSnapshot> snapshot;
  vtkNew<vtkPolyData> cursorLines;
  vtkNew<vtkActor2D> cursorActor;
  // Plot areas in viewport pixels: left, right, bottom, top, per panel.
  std::array<std::array<double, 4>, 2> plotAreas{};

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
  const auto s = static_cast<std::size_t>(leg);
  const NormalisedCycle& c = report.cycle;
  const bool thigh = panel == NormativePanel::Thigh;
  const std::string className = "\"" + report.referenceClass + "\"";
  const std::string quantity = thigh ? "thigh theta" : "knee zeta";
  detail::PanelContent content;
  if (report.strides(leg) > 0)
    content.model = thigh ? &c.thighDeg[s] : &c.kneeDeg[s];
  content.mean = thigh ? &c.referenceThighMeanDeg : &c.referenceKneeMeanDeg;
  content.sd = thigh ? &c.referenceThighSdDeg : &c.referenceKneeSdDeg;
  content.modelColour = detail::legColour(leg);
  content.modelLabel = std::string(detail::legName(leg)) + " " + quantity + ", GVS " +
                       degrees(thigh ? report.scores.gvsThighDeg[s] : report.scores.gvsKneeDeg[s]);
  content.meanLabel = className + " mean \xc2\xb1" + std::string("1 SD");
  // The panel's title says what is compared (and that the thigh's SD is a stand-in).
  content.title = thigh ? quantity + " vs hip flexion - pelvic tilt (band: hip flexion SD, a "
                                     "stand-in)"
                        : quantity + " vs knee flexion";
  content.xTitle = thigh ? "" : "gait cycle (%), foot strike to foot strike";
  content.yTitle = thigh ? "thigh (deg)" : "knee (deg)";
  // Where the curves leave room: the thigh is low mid-cycle, the knee early in stance.
  content.legendAlignment = thigh ? vtkChartLegend::CENTER : vtkChartLegend::LEFT;
  // Foot off: drawn in both panels, named in the knee panel's legend.
  const double own = report.footOffPercent(leg);
  content.marks.push_back(
      {own, detail::legColour(leg), vtkPen::DOT_LINE,
       thigh ? "" : std::string(detail::legName(leg)) + " foot off " + percent(own)});
  content.marks.push_back(
      {report.referenceFootOffPercent, kReferenceMarkColour, vtkPen::DASH_DOT_LINE,
       thigh ? "" : className + " foot off " + percent(report.referenceFootOffPercent)});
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
  contextActor->GetScene()->AddItem(matrix);
  renderer->AddActor(contextActor);
  matrix->SetSize(vtkVector2i(1, 2));
  matrix->SetBorders(56, 40, 14, 44);
  matrix->SetGutter(vtkVector2f(0.0f, 40.0f));
  // Row 0 is the bottom of the matrix: the knee below, the thigh above.
  charts[static_cast<std::size_t>(NormativePanel::Knee)] =
      vtkChartXY::SafeDownCast(matrix->GetChart(vtkVector2i(0, 0)));
  charts[static_cast<std::size_t>(NormativePanel::Thigh)] =
      vtkChartXY::SafeDownCast(matrix->GetChart(vtkVector2i(0, 1)));

  for (const NormativePanel panel : {NormativePanel::Thigh, NormativePanel::Knee}) {
    const auto p = static_cast<std::size_t>(panel);
    const detail::PanelLayout layout = detail::fillNormativePanel(charts[p], panelContent(panel));
    ranges[p] = layout.range;
    legends[p] = layout.legend;
  }

  char heading[200];
  std::snprintf(heading, sizeof heading, "Normative: %s leg vs \"%s\", sagittal GPS %s",
                detail::legName(leg), report.referenceClass.c_str(),
                degrees(report.scores.gpsDeg).c_str());
  headingText = forDisplay(heading);
  title = detail::makeTitle();
  renderer->AddActor2D(title);
  note = detail::makeText(11);
  note->GetTextProperty()->SetVerticalJustificationToTop(); // placed by its top edge
  if (report.strides(leg) == 0)
    noteText = std::string("no complete stride of the ") + detail::legName(leg) +
               " leg: walk at least 2 cycles";
  renderer->AddActor2D(note);
  resize = std::make_unique<ResizeHook>(renderer, [this](int w, int h) { layoutText(w, h); });

  snapshot = std::make_unique<detail::ViewportSnapshot>(renderer);
  snapshot->addStaticProp(contextActor);
  snapshot->addStaticProp(title);
  snapshot->addStaticProp(note);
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

// Title and note in fonts that follow the viewport height, shortened to fit its width.
void NormativeChart::Impl::layoutText(int width, int height) {
  using namespace detail;
  const int textWidth = width - 2 * kPadPixels;
  title->GetTextProperty()->SetFontSize(scaledFontSize(kTitleFont, kTitleFloor, height));
  const std::string shorter = headingText.substr(0, headingText.find(','));
  const int titleHeight = fitText(title, {headingText, shorter}, textWidth);
  placeText(title, kPadPixels, height - kPadPixels);
  note->GetTextProperty()->SetFontSize(scaledFontSize(kNoteFont, kNoteFloor, height));
  fitText(note, {noteText}, textWidth);
  placeText(note, kPadPixels, height - kPadPixels - titleHeight - 2);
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
  return impl_->charts[static_cast<std::size_t>(panel)]->GetTitle();
}

std::vector<std::string> NormativeChart::legendLabels(NormativePanel panel) const {
  return impl_->legends[static_cast<std::size_t>(panel)];
}

std::pair<double, double> NormativeChart::angleRangeDeg(NormativePanel panel) const {
  return impl_->ranges[static_cast<std::size_t>(panel)];
}

std::array<double, 2> NormativeChart::footOffMarksPercent() const {
  return {impl_->report.footOffPercent(impl_->leg), impl_->report.referenceFootOffPercent};
}

std::vector<vtkTextActor*> NormativeChart::textActors() const {
  return {impl_->title, impl_->note};
}

} // namespace gaitscope::views
