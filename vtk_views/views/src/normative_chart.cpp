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
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkVector.h>

#include "gaitscope/gait_events.h"
#include "view_support.h"
#include "viewport_snapshot.h"

namespace gaitscope::views {
namespace {

using detail::Rgb;

constexpr Rgb kBandColour{0.84, 0.84, 0.84};      // ±1 SD, opaque light grey
constexpr Rgb kReferenceColour{0.30, 0.30, 0.30}; // mean and foot off of the reference

unsigned char byte(double channel) {
  return static_cast<unsigned char>(std::lround(255.0 * std::clamp(channel, 0.0, 1.0)));
}

void setColour(vtkPlot* plot, const Rgb& rgb) {
  plot->SetColor(byte(rgb[0]), byte(rgb[1]), byte(rgb[2]), 255);
}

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

/// One panel's content: the model's curve, the reference mean and SD, and its labels.
struct PanelData {
  const CycleCurve* model;
  const CycleCurve* mean;
  const CycleCurve* sd;
  std::string quantity;  ///< "thigh theta"
  std::string reference; ///< what the reference curve is
  std::string sdNote;    ///< what its SD is
  double gvs;
  std::string axisTitle;
};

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
  std::vector<vtkSmartPointer<vtkTable>> tables;
  vtkSmartPointer<vtkTextActor> title;
  vtkSmartPointer<vtkTextActor> note;
  std::unique_ptr<detail::ViewportSnapshot> snapshot;
  vtkNew<vtkPolyData> cursorLines;
  vtkNew<vtkActor2D> cursorActor;
  // Plot areas in viewport pixels: left, right, bottom, top, per panel.
  std::array<std::array<double, 4>, 2> plotAreas{};

  void build();
  void buildPanel(NormativePanel panel, const PanelData& data);
  vtkPlot* addLine(vtkChartXY* chart, vtkTable* table, const char* x, const char* y,
                   const Rgb& colour, float width, int lineType, const std::string& label,
                   NormativePanel panel);
  void addFootOffMark(NormativePanel panel, double at, const Rgb& colour, int lineType,
                      const std::string& label);
  void readPlotAreas();
  void placeCursor();
  void update();
  std::optional<double> inOpenStride(const FrameData& frame) const;
};

vtkPlot* NormativeChart::Impl::addLine(vtkChartXY* chart, vtkTable* table, const char* x,
                                       const char* y, const Rgb& colour, float width, int lineType,
                                       const std::string& label, NormativePanel panel) {
  vtkPlot* line = chart->AddPlot(vtkChart::LINE);
  line->SetInputData(table, x, y);
  setColour(line, colour);
  line->SetWidth(width);
  line->GetPen()->SetLineType(lineType);
  line->SetLabel(label);
  line->SetLegendVisibility(!label.empty());
  if (!label.empty())
    legends[static_cast<std::size_t>(panel)].push_back(label);
  return line;
}

void NormativeChart::Impl::addFootOffMark(NormativePanel panel, double at, const Rgb& colour,
                                          int lineType, const std::string& label) {
  if (!std::isfinite(at))
    return;
  const auto p = static_cast<std::size_t>(panel);
  auto table = makeTable({"x", "y"}, 2);
  table->SetValue(0, 0, at);
  table->SetValue(0, 1, ranges[p].first);
  table->SetValue(1, 0, at);
  table->SetValue(1, 1, ranges[p].second);
  tables.push_back(table);
  addLine(charts[p], table, "x", "y", colour, 1.5f, lineType, label, panel);
}

void NormativeChart::Impl::buildPanel(NormativePanel panel, const PanelData& data) {
  const auto p = static_cast<std::size_t>(panel);
  vtkChartXY* chart = charts[p];
  const bool haveModel = report.strides(leg) > 0;

  // y range: the curve and the band, with headroom above for the legend.
  double low = 0.0, high = 0.0;
  for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
    low = std::min(low, (*data.mean)[k] - (*data.sd)[k]);
    high = std::max(high, (*data.mean)[k] + (*data.sd)[k]);
    if (haveModel) {
      low = std::min(low, (*data.model)[k]);
      high = std::max(high, (*data.model)[k]);
    }
  }
  const double yMin = 10.0 * std::floor(low / 10.0);
  const double yMax = 10.0 * std::ceil((high + 0.7 * (high - yMin)) / 10.0);
  ranges[p] = {yMin, yMax};

  auto table = makeTable({"percent", "model", "mean", "low", "high"},
                         static_cast<vtkIdType>(kOutputCycleSamples));
  for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
    const auto row = static_cast<vtkIdType>(k);
    table->SetValue(row, 0, static_cast<double>(k));
    table->SetValue(row, 1, (*data.model)[k]);
    table->SetValue(row, 2, (*data.mean)[k]);
    table->SetValue(row, 3, (*data.mean)[k] - (*data.sd)[k]);
    table->SetValue(row, 4, (*data.mean)[k] + (*data.sd)[k]);
  }
  tables.push_back(table);

  chart->SetAutoAxes(false);
  chart->SetShowLegend(true);
  vtkChartLegend* legend = chart->GetLegend();
  // Where the curves leave room: the thigh is low mid-cycle, the knee early in stance.
  legend->SetHorizontalAlignment(panel == NormativePanel::Thigh ? vtkChartLegend::CENTER
                                                                : vtkChartLegend::LEFT);
  legend->SetVerticalAlignment(vtkChartLegend::TOP);
  legend->GetLabelProperties()->SetFontFamilyToArial();
  legend->GetLabelProperties()->SetFontSize(10);
  legend->SetInline(true);
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  styleAxis(bottom,
            panel == NormativePanel::Knee ? "gait cycle (%), foot strike to foot strike" : "");
  bottom->SetRange(0.0, 100.0);
  bottom->SetNumberOfTicks(11);
  // The panel's title says what is compared (and that the thigh's SD is a stand-in).
  chart->SetTitle(data.quantity + " vs " + data.reference + data.sdNote);
  chart->GetTitleProperties()->SetFontFamilyToArial();
  chart->GetTitleProperties()->SetFontSize(10);
  chart->GetTitleProperties()->BoldOff();
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  styleAxis(left, data.axisTitle);
  left->SetRange(yMin, yMax);

  // The band first, so everything else is drawn over it.
  vtkPlot* band = chart->AddPlot(vtkChart::AREA);
  band->SetInputData(table, "percent", "low");
  band->SetInputArray(2, "high");
  setColour(band, kBandColour);
  band->GetPen()->SetLineType(vtkPen::NO_PEN);
  // The band is named with the mean (one legend row for both, as gait reports do).
  band->SetLegendVisibility(false);

  const std::string className = "\"" + report.referenceClass + "\"";
  addLine(chart, table, "percent", "mean", kReferenceColour, 1.5f, vtkPen::DASH_LINE,
          className + " mean \xc2\xb1" + std::string("1 SD"), panel);
  if (haveModel)
    addLine(chart, table, "percent", "model", detail::legColour(leg), 2.5f, vtkPen::SOLID_LINE,
            std::string(detail::legName(leg)) + " " + data.quantity + ", GVS " + degrees(data.gvs),
            panel);
  // Foot off: named in the knee panel's legend, drawn in both.
  const bool named = panel == NormativePanel::Knee;
  addFootOffMark(panel, report.footOffPercent(leg), detail::legColour(leg), vtkPen::DOT_LINE,
                 named ? std::string(detail::legName(leg)) + " foot off " +
                             percent(report.footOffPercent(leg))
                       : "");
  addFootOffMark(panel, report.referenceFootOffPercent, kReferenceColour, vtkPen::DASH_DOT_LINE,
                 named ? className + " foot off " + percent(report.referenceFootOffPercent) : "");
}

void NormativeChart::Impl::build() {
  const auto s = static_cast<std::size_t>(leg);
  const GaitEventLog log = detectGaitEvents(frames);
  for (const Stride& stride : log.strides)
    if (stride.side == leg)
      strides.push_back(stride);
  for (const GaitEvent& event : log.events)
    if (event.side == leg && event.type == GaitEventType::FootStrike)
      strikes.push_back(event);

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

  const NormalisedCycle& c = report.cycle;
  buildPanel(NormativePanel::Thigh,
             {&c.thighDeg[s], &c.referenceThighMeanDeg, &c.referenceThighSdDeg, "thigh theta",
              "hip flexion - pelvic tilt", " (band: hip flexion SD, a stand-in)",
              report.scores.gvsThighDeg[s], "thigh (deg)"});
  buildPanel(NormativePanel::Knee,
             {&c.kneeDeg[s], &c.referenceKneeMeanDeg, &c.referenceKneeSdDeg, "knee zeta",
              "knee flexion", "", report.scores.gvsKneeDeg[s], "knee (deg)"});

  char heading[200];
  std::snprintf(heading, sizeof heading, "Normative: %s leg vs \"%s\", sagittal GPS %s",
                detail::legName(leg), report.referenceClass.c_str(),
                degrees(report.scores.gpsDeg).c_str());
  title = detail::makeTitle(heading);
  renderer->AddActor2D(title);
  note = detail::makeSubtitle();
  if (report.strides(leg) == 0)
    note->SetInput((std::string("no complete stride of the ") + detail::legName(leg) +
                    " leg: walk at least 2 cycles")
                       .c_str());
  renderer->AddActor2D(note);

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
    if (frames[static_cast<std::size_t>(k)].state == 0)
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

} // namespace gaitscope::views
