#include "gaitscope_views/gait_chart.h"

#include "gaitscope_views/frame_choice.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include <vtkActor2D.h>
#include <vtkAxis.h>
#include <vtkCellArray.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContext2D.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotArea.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRect.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "chart_layout.h"
#include "gaitscope_views/text_layout.h"
#include "view_support.h"
#include "viewport_snapshot.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace gaitscope::views {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

vtkSmartPointer<vtkTable> makeTable(std::initializer_list<const char*> columns) {
  auto table = vtkSmartPointer<vtkTable>::New();
  for (const char* name : columns) {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name);
    table->AddColumn(column);
  }
  return table;
}

void styleAxis(vtkAxis* axis, const std::string& title) {
  axis->SetTitle(forDisplay(title));
  applyFont(axis->GetTitleProperties(), Font::Sans);
  applyFont(axis->GetLabelProperties(), Font::Sans);
  axis->SetBehavior(vtkAxis::FIXED);
}

} // namespace

struct GaitChart::Impl {
  std::span<const FrameData> frames;
  double threshold = 0.0;
  double halfFramePercent = 0.0;
  double yMin = -45.0, yMax = 90.0;
  int current = 0;
  int cycle = -1;
  std::optional<double> cursor;
  std::array<std::vector<PercentInterval>, 2> shaded;
  std::vector<GaitPhase> phases; ///< the model's, for the bands' labels

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkContextActor> contextActor;
  vtkNew<vtkChartXY> chart;
  vtkSmartPointer<vtkTable> angles =
      makeTable({"percent", "theta_r", "zeta_r", "theta_l", "zeta_l"});
  std::array<vtkSmartPointer<vtkTable>, 2> shading = {makeTable({"percent", "low", "high"}),
                                                      makeTable({"percent", "low", "high"})};

  // vtkChartXY lays out and paints everything (axes, labels measured by FreeType, legend,
  // curves, shading) on every render, which was most of a dashboard frame under software
  // GL. Only the cursor moves from frame to frame, so the chart is painted once per content
  // or size change and then copied back from a snapshot (viewport_snapshot.h); the cursor
  // is a 2D line actor over it.
  vtkSmartPointer<vtkTextActor> title;
  std::unique_ptr<ResizeHook> resize;
  std::unique_ptr<detail::ViewportSnapshot> snapshot;
  vtkNew<vtkPolyData> cursorLine;
  vtkNew<vtkActor2D> cursorActor;
  std::array<double, 4> plotArea{0, 0, 0, 0};   // left, right, bottom, top: viewport pixels
  std::array<double, 4> legendArea{0, 0, 0, 0}; // the same for the legend box

  void build(const GaitModel& model);
  void fitRange();
  void readPlotArea();
  void placeCursor();
  int cycleToShow(int index) const;
  void fillCycle(int showCycle);
  void fillShading();
  void update();
};

void GaitChart::Impl::fitRange() {
  // Fixed y range from the whole walk, so the axes do not jump between cycles.
  double low = 0.0, high = 0.0;
  for (const FrameData& f : frames)
    for (const LegFrame& leg : f.legs) {
      low = std::min({low, leg.hipAngle * kDegPerRad, leg.kneeFlexion * kDegPerRad});
      high = std::max({high, leg.hipAngle * kDegPerRad, leg.kneeFlexion * kDegPerRad});
    }
  yMin = 10.0 * std::floor(low / 10.0 - 0.5);
  yMax = 10.0 * std::ceil(high / 10.0 + 0.5); // the legend is outside the plot: no headroom
  chart->GetAxis(vtkAxis::LEFT)->SetRange(yMin, yMax);
}

void GaitChart::Impl::build(const GaitModel& model) {
  threshold = model.singularThreshold();
  halfFramePercent = 0.5 * 100.0 / model.framesPerCycle();

  renderer->SetBackground(1.0, 1.0, 1.0);
  contextActor->GetScene()->AddItem(chart);
  renderer->AddActor(contextActor);
  title = detail::makeTitle();
  renderer->AddActor2D(title);

  chart->SetAutoAxes(false);
  chart->SetAutoSize(false); // laid out in the rectangle below the title (layout())
  chart->SetShowLegend(true);
  // Outside the plot, at its right: it covers no curve and no band.
  chart->GetLegend()->SetInline(false);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::CENTER);
  applyFont(chart->GetLegend()->GetLabelProperties(), Font::Sans);

  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  styleAxis(bottom, "cycle (%)");
  bottom->SetRange(0.0, 100.0);
  vtkNew<vtkDoubleArray> boundaries;
  vtkNew<vtkStringArray> boundaryLabels;
  for (const double percent : model.cycle().boundaryPercents()) {
    boundaries->InsertNextValue(percent);
    boundaryLabels->InsertNextValue(std::to_string(static_cast<int>(std::lround(percent))));
  }
  bottom->SetCustomTickPositions(boundaries, boundaryLabels);

  vtkAxis* top = chart->GetAxis(vtkAxis::TOP);
  styleAxis(top, "");
  top->SetRange(0.0, 100.0);
  top->SetGridVisible(false);
  top->SetVisible(true); // the phases' labels: layoutGaitChart(), which knows the width

  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  styleAxis(left, "angle (deg)");
  fitRange();
  chart->GetAxis(vtkAxis::RIGHT)->SetVisible(false);

  // Shading first so the curves are drawn over it.
  for (Side side : detail::kSides) {
    const auto s = static_cast<std::size_t>(side);
    vtkPlot* area = chart->AddPlot(vtkChart::AREA);
    area->SetInputData(shading[s], "percent", "low");
    area->SetInputArray(2, "high");
    const auto& rgb = detail::legColour(side);
    area->SetColor(static_cast<unsigned char>(255 * rgb[0]),
                   static_cast<unsigned char>(255 * rgb[1]),
                   static_cast<unsigned char>(255 * rgb[2]), 45);
    area->GetPen()->SetLineType(vtkPen::NO_PEN);
    area->SetLabel(std::string(detail::legName(side)) + " knee singular");
  }

  struct Curve {
    const char* column;
    const char* label;
    Side side;
    double shade; // ζ drawn lighter than θ
  };
  const Curve curves[] = {{"theta_r", "\xce\xb8 right", Side::Right, 0.0},
                          {"zeta_r", "\xce\xb6 right", Side::Right, 0.45},
                          {"theta_l", "\xce\xb8 left", Side::Left, 0.0},
                          {"zeta_l", "\xce\xb6 left", Side::Left, 0.45}};
  for (const Curve& curve : curves) {
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(angles, "percent", curve.column);
    const auto& rgb = detail::legColour(curve.side);
    auto channel = [&](double c) {
      return static_cast<unsigned char>(255 * (c + (1.0 - c) * curve.shade));
    };
    line->SetColor(channel(rgb[0]), channel(rgb[1]), channel(rgb[2]), 255);
    line->SetWidth(2.0);
    // Right solid, left dashed: legible in grey print too.
    line->GetPen()->SetLineType(curve.side == Side::Right ? vtkPen::SOLID_LINE : vtkPen::DASH_LINE);
    line->SetLabel(forDisplay(curve.label));
  }

  phases.assign(model.cycle().phases().begin(), model.cycle().phases().end());
  resize = std::make_unique<ResizeHook>(
      renderer, [this](int w, int h) { detail::layoutGaitChart(chart, title, phases, w, h); });
  snapshot = std::make_unique<detail::ViewportSnapshot>(renderer);
  snapshot->addStaticProp(contextActor);
  snapshot->addStaticProp(title);
  snapshot->onPaintedLive([this] { readPlotArea(); });

  // The cursor: a black line over the plot area, drawn over the snapshot.
  vtkNew<vtkPoints> ends;
  ends->SetNumberOfPoints(2);
  cursorLine->SetPoints(ends);
  vtkNew<vtkCellArray> segment;
  const vtkIdType ids[2] = {0, 1};
  segment->InsertNextCell(2, ids);
  cursorLine->SetLines(segment);
  vtkNew<vtkPolyDataMapper2D> cursorMapper; // points in viewport pixels
  cursorMapper->SetInputData(cursorLine);
  cursorActor->SetMapper(cursorMapper);
  cursorActor->GetProperty()->SetColor(0.0, 0.0, 0.0);
  cursorActor->GetProperty()->SetLineWidth(1.5);
  renderer->AddActor2D(cursorActor);
}

int GaitChart::Impl::cycleToShow(int index) const {
  return chartCycleAt(frames, index); // shared with framesForPicture
}

void GaitChart::Impl::fillCycle(int showCycle) {
  cycle = showCycle;
  std::vector<const FrameData*> rows;
  for (const FrameData& f : frames)
    if (f.walking() && f.cycle == showCycle)
      rows.push_back(&f);
  angles->SetNumberOfRows(static_cast<vtkIdType>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto row = static_cast<vtkIdType>(r);
    const FrameData& f = *rows[r];
    angles->SetValue(row, 0, f.cyclePercent);
    angles->SetValue(row, 1, f.leg(Side::Right).hipAngle * kDegPerRad);
    angles->SetValue(row, 2, f.leg(Side::Right).kneeFlexion * kDegPerRad);
    angles->SetValue(row, 3, f.leg(Side::Left).hipAngle * kDegPerRad);
    angles->SetValue(row, 4, f.leg(Side::Left).kneeFlexion * kDegPerRad);
  }
  angles->Modified();
  fillShading();
}

void GaitChart::Impl::readPlotArea() {
  // The chart was just laid out and painted: its axes give the plot area in viewport pixels.
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  plotArea = {bottom->GetPoint1()[0], bottom->GetPoint2()[0], left->GetPoint1()[1],
              left->GetPoint2()[1]};
  if (vtkContext2D* painter = contextActor->GetScene()->GetLastPainter()) {
    const vtkRectf box = chart->GetLegend()->GetBoundingRect(painter);
    const vtkVector2f corner = chart->GetLegend()->GetPointVector();
    legendArea = {corner.GetX(), corner.GetX() + box.GetWidth(), corner.GetY(),
                  corner.GetY() + box.GetHeight()};
  }
  placeCursor();
}

void GaitChart::Impl::placeCursor() {
  cursorActor->SetVisibility(cursor.has_value() && plotArea[1] > plotArea[0]);
  if (!cursor)
    return;
  const double x = plotArea[0] + (*cursor / 100.0) * (plotArea[1] - plotArea[0]);
  vtkPoints* ends = cursorLine->GetPoints();
  ends->SetPoint(0, x, plotArea[2], 0.0);
  ends->SetPoint(1, x, plotArea[3], 0.0);
  ends->Modified();
}

void GaitChart::Impl::fillShading() {
  if (snapshot)
    snapshot->invalidate();
  for (Side side : detail::kSides) {
    const auto s = static_cast<std::size_t>(side);
    auto& intervals = shaded[s];
    intervals.clear();
    std::optional<PercentInterval> run;
    for (const FrameData& f : frames) {
      if (!f.walking() || f.cycle != cycle)
        continue;
      if (detail::isSingular(f, side, threshold)) {
        if (!run)
          run = PercentInterval{f.cyclePercent, f.cyclePercent};
        run->to = f.cyclePercent;
      } else if (run) {
        intervals.push_back(*run);
        run.reset();
      }
    }
    if (run)
      intervals.push_back(*run);
    for (auto& interval : intervals) {
      interval.from = std::max(0.0, interval.from - halfFramePercent);
      interval.to = std::min(100.0, interval.to + halfFramePercent);
    }
    // Zero-height rows between intervals: vtkPlotArea fills only where low < high.
    vtkTable* table = shading[s];
    table->SetNumberOfRows(static_cast<vtkIdType>(4 * intervals.size() + 2));
    vtkIdType row = 0;
    auto put = [&](double x, double high) {
      table->SetValue(row, 0, x);
      table->SetValue(row, 1, yMin);
      table->SetValue(row, 2, high);
      ++row;
    };
    put(0.0, yMin);
    for (const auto& interval : intervals) {
      put(interval.from, yMin);
      put(interval.from, yMax);
      put(interval.to, yMax);
      put(interval.to, yMin);
    }
    put(100.0, yMin);
    table->Modified();
  }
}

void GaitChart::Impl::update() {
  if (frames.empty())
    return;
  const int show = cycleToShow(current);
  if (show != cycle)
    fillCycle(show);
  const FrameData& frame = frames[static_cast<std::size_t>(current)];
  cursor.reset();
  if (frame.walking())
    cursor = frame.cyclePercent;
  placeCursor();
}

GaitChart::GaitChart(std::span<const FrameData> frames, const GaitModel& model)
    : impl_(std::make_unique<Impl>()) {
  impl_->frames = frames;
  impl_->build(model);
  impl_->update();
}

GaitChart::~GaitChart() = default;

vtkRenderer* GaitChart::renderer() const {
  return impl_->renderer;
}

void GaitChart::setFrame(int index) {
  impl_->current = detail::clampFrame(index, impl_->frames.size());
  impl_->update();
}

int GaitChart::frame() const {
  return impl_->current;
}

void GaitChart::setSingularThreshold(double threshold) {
  impl_->threshold = threshold;
  impl_->fillShading();
}

int GaitChart::displayedCycle() const {
  return impl_->cycle;
}

int GaitChart::plottedSampleCount() const {
  return static_cast<int>(impl_->angles->GetNumberOfRows());
}

std::optional<double> GaitChart::cursorPercent() const {
  return impl_->cursor;
}

std::vector<PercentInterval> GaitChart::shadedIntervals(Side side) const {
  return impl_->shaded[static_cast<std::size_t>(side)];
}

std::pair<double, double> GaitChart::angleRangeDeg() const {
  return {impl_->yMin, impl_->yMax};
}

void GaitChart::setFrames(std::span<const FrameData> frames) {
  Impl& d = *impl_;
  d.frames = frames;
  d.fitRange();
  d.cycle = -1; // fill the displayed cycle again (and repaint)
  d.current = detail::clampFrame(d.current, frames.size());
  d.update();
}

std::vector<PhaseBand> GaitChart::phaseBands() const {
  // Read back from the axes: the grid lines of the bottom one, the labels of the top one.
  vtkDoubleArray* boundaries = impl_->chart->GetAxis(vtkAxis::BOTTOM)->GetTickPositions();
  vtkDoubleArray* middles = impl_->chart->GetAxis(vtkAxis::TOP)->GetTickPositions();
  vtkStringArray* labels = impl_->chart->GetAxis(vtkAxis::TOP)->GetTickLabels();
  std::vector<PhaseBand> bands;
  for (vtkIdType b = 0; b + 1 < boundaries->GetNumberOfTuples(); ++b) {
    PhaseBand band{boundaries->GetValue(b), boundaries->GetValue(b + 1), {}};
    for (vtkIdType m = 0; m < middles->GetNumberOfTuples() && m < labels->GetNumberOfValues(); ++m)
      if (middles->GetValue(m) > band.fromPercent && middles->GetValue(m) < band.toPercent)
        band.label = labels->GetValue(m);
    bands.push_back(band);
  }
  return bands;
}

std::array<double, 4> GaitChart::plotAreaPixels() const {
  return impl_->plotArea;
}

std::array<double, 4> GaitChart::legendAreaPixels() const {
  return impl_->legendArea;
}

std::vector<vtkTextActor*> GaitChart::textActors() const {
  return {impl_->title};
}

} // namespace gaitscope::views
