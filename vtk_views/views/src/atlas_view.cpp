#include "gaitscope_views/atlas_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataSetMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include "atlas_axes.h"
#include "colour_bar.h"
#include "gaitscope_views/text_layout.h"
#include "view_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::views {
namespace {

// World layout: the slice fills [0, kWidth] x [0, height]; a 1-D atlas is a strip.
constexpr double kWidth = 1.0, kSquareHeight = 1.0, kStripHeight = 0.2;
// Depths (world z) in front of the cells under the −z camera.
constexpr double kLinesZ = 0.3, kMarkerZ = 0.6;
constexpr detail::Rgb kInfeasibleColour{0.80, 0.80, 0.80};
constexpr detail::Rgb kIncompleteColour{0.55, 0.55, 0.58};
constexpr detail::Rgb kLineColour{0.05, 0.05, 0.05};
/// Fonts follow the viewport's height, but at most this share of its width: a tall, narrow
/// panel (the viewer's) keeps the fonts of the views beside it and the room for the map.
constexpr double kFontBasisPerWidth = 0.6;

/// A sequential map (viridis) on [low, high].
vtkSmartPointer<vtkColorTransferFunction> makeSequentialMap(double low, double high) {
  static constexpr detail::Rgb kViridis[] = {{0.267, 0.005, 0.329},
                                             {0.229, 0.322, 0.546},
                                             {0.128, 0.567, 0.551},
                                             {0.369, 0.789, 0.383},
                                             {0.993, 0.906, 0.144}};
  auto map = vtkSmartPointer<vtkColorTransferFunction>::New();
  for (int i = 0; i < 5; ++i)
    map->AddRGBPoint(low + (high - low) * i / 4.0, kViridis[i][0], kViridis[i][1], kViridis[i][2]);
  return map;
}

vtkSmartPointer<vtkActor> makeLines(vtkPolyData* lines, double width, double z) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(lines);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->SetPosition(0.0, 0.0, z);
  actor->GetProperty()->SetColor(kLineColour[0], kLineColour[1], kLineColour[2]);
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->LightingOff();
  return actor;
}

void addSegment(vtkPoints* points, vtkCellArray* cells, double x0, double y0, double x1,
                double y1) {
  const vtkIdType ids[2] = {points->InsertNextPoint(x0, y0, 0.0),
                            points->InsertNextPoint(x1, y1, 0.0)};
  cells->InsertNextCell(2, ids);
}

} // namespace

struct AtlasView::Impl {
  const AtlasTable& atlas;
  AtlasMetric metric;
  AtlasSlice slice{};
  int nx = 1, ny = 1;
  double height = kSquareHeight;
  double low = 0.0, high = 1.0;
  bool markerShown = false;
  glm::dvec2 marker{0.0, 0.0};

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkImageData> cells;
  vtkNew<vtkPolyData> boundary;
  vtkNew<vtkPolyData> incomplete;
  vtkSmartPointer<vtkActor> markerOuter, markerInner;
  int boundarySegments = 0, incompleteMarks = 0;
  std::unique_ptr<detail::ColourBar> bar;
  std::vector<double> barLabels;
  std::unique_ptr<detail::AtlasAxes> axes;
  vtkSmartPointer<vtkTextActor> title, note;
  std::string titleText, noteText;
  std::unique_ptr<ResizeHook> resize;

  Impl(const AtlasTable& table, std::string_view name)
      : atlas(table), metric(findAtlasMetric(table, name)) {}
  double cellWidth() const { return kWidth / nx; }
  double cellHeight() const { return height / ny; }
  std::int64_t cellOf(int i, int j) const {
    return atlas.grid.cellAt({i, j, slice[0], slice[1], slice[2], slice[3]});
  }
  void build();
  void paintCells();
  void drawMarks();
  void addAxes();
  void addMarker();
  void layout(int width, int height);
};

void AtlasView::Impl::build() {
  const auto dimensions = atlas.grid.dimensions();
  nx = dimensions[0];
  ny = dimensions[1];
  for (std::size_t a = 0; a < slice.size(); ++a)
    slice[a] = std::clamp(slice[a], 0, dimensions[a + 2] - 1);
  height = atlas.grid.axes().size() > 1 ? kSquareHeight : kStripHeight;
  // One range over the whole atlas, so that the slices of a 3-D atlas compare.
  low = std::numeric_limits<double>::infinity();
  high = -low;
  for (std::int64_t cell = 0; cell < atlas.grid.cellCount(); ++cell) {
    const double v = metric.value(atlas, cell);
    if (std::isfinite(v)) {
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  // One value everywhere: that value is the bar's one label, in the middle of its colours.
  barLabels.clear();
  if (low == high)
    barLabels = {low};
  const bool anyValue = low <= high;
  const auto range = atlasColourRange(low, high);
  low = range[0], high = range[1];
  if (anyValue && barLabels.empty())
    for (int i = 0; i <= 4; ++i)
      barLabels.push_back(low + (high - low) * i / 4.0);
  renderer->SetBackground(detail::kBackground[0], detail::kBackground[1], detail::kBackground[2]);
  paintCells();
  drawMarks();
  addAxes();
  addMarker();
  resize = std::make_unique<ResizeHook>(renderer, [this](int w, int h) { layout(w, h); });
}

// Fonts follow the viewport height (at most kFontBasisPerWidth of its width); the cells take
// what the title, notes, axis labels and colour bar leave (measured, so nothing overlaps or
// leaves the viewport at any size).
void AtlasView::Impl::layout(int width, int viewportHeight) {
  using namespace detail;
  const int basis =
      std::min(viewportHeight, static_cast<int>(std::lround(kFontBasisPerWidth * width)));
  const int titleFont = scaledFontSize(kTitleFont, kTitleFloor, basis);
  const int noteFont = scaledFontSize(kNoteFont, kNoteFloor, basis);
  const int labelFont = scaledFontSize(kLabelFont, kLabelFloor, basis);
  const int textWidth = width - 2 * kPadPixels;
  title->GetTextProperty()->SetFontSize(titleFont);
  const int titleHeight = fitText(title, {titleText}, textWidth); // wrapped when too wide
  placeText(title, kPadPixels, viewportHeight - kPadPixels);
  note->GetTextProperty()->SetFontSize(noteFont);
  const int noteHeight = fitText(note, {noteText}, textWidth);
  placeText(note, kPadPixels, viewportHeight - kPadPixels - titleHeight - 2);
  const int barWidth = bar->layout(labelFont);
  const AtlasAxes::Margins margins = axes->layout(labelFont, labelFont);
  const int left = kPadPixels + margins.left;
  const int bottom = kPadPixels + margins.bottom;
  const int textTop = kPadPixels + titleHeight + 2 + noteHeight + 2 * kPadPixels;
  const int top = textTop + margins.top;
  const int right = 2 * kPadPixels + barWidth + kPadPixels + margins.right;
  const double worldPerPixel = frameRectangle(renderer, 0.0, kWidth, 0.0, height, width,
                                              viewportHeight, left, right, bottom, top);
  axes->setWorldPerPixel(worldPerPixel);
  bar->place(width - kPadPixels, bottom, viewportHeight - textTop);
}

void AtlasView::Impl::paintCells() {
  // The cells as the cells of an image one point larger (each a flat quad of its colour):
  // an image actor would centre its pixels on the grid points and halve the edge cells.
  cells->SetDimensions(nx + 1, ny + 1, 1);
  cells->SetSpacing(cellWidth(), cellHeight(), 1.0);
  cells->SetOrigin(0.0, 0.0, 0.0);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("colour");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(nx) * ny);
  auto colours = makeSequentialMap(low, high);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::int64_t cell = cellOf(i, j);
      double colour[3];
      const double value = metric.value(atlas, cell);
      if (!atlas.feasible(cell))
        std::copy(kInfeasibleColour.begin(), kInfeasibleColour.end(), colour);
      else if (!std::isfinite(value))
        std::copy(kIncompleteColour.begin(), kIncompleteColour.end(), colour);
      else
        colours->GetColor(value, colour);
      for (int c = 0; c < 3; ++c)
        rgb->SetValue(
            3 * (static_cast<vtkIdType>(j) * nx + i) + c,
            static_cast<unsigned char>(std::lround(255.0 * std::clamp(colour[c], 0.0, 1.0))));
    }
  cells->GetCellData()->SetScalars(rgb);
  vtkNew<vtkDataSetMapper> mapper;
  mapper->SetInputData(cells);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  renderer->AddActor(actor);

  // Atlas ranges can be narrow: one more digit than the views.
  bar = std::make_unique<detail::ColourBar>(renderer, colours, low, high, barLabels,
                                            metric.unit.empty() ? "value" : metric.unit, "%.3g");
}

void AtlasView::Impl::drawMarks() {
  const double w = cellWidth(), h = cellHeight();
  vtkNew<vtkPoints> edgePoints;
  vtkNew<vtkCellArray> edges;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const bool here = atlas.feasible(cellOf(i, j));
      if (i + 1 < nx && here != atlas.feasible(cellOf(i + 1, j))) {
        addSegment(edgePoints, edges, (i + 1) * w, j * h, (i + 1) * w, (j + 1) * h);
        ++boundarySegments;
      }
      if (j + 1 < ny && here != atlas.feasible(cellOf(i, j + 1))) {
        addSegment(edgePoints, edges, i * w, (j + 1) * h, (i + 1) * w, (j + 1) * h);
        ++boundarySegments;
      }
    }
  boundary->SetPoints(edgePoints);
  boundary->SetLines(edges);
  renderer->AddActor(makeLines(boundary, 2.0, kLinesZ));

  vtkNew<vtkPoints> crossPoints;
  vtkNew<vtkCellArray> crosses;
  constexpr double kInset = 0.22;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::int64_t cell = cellOf(i, j);
      if (!atlas.feasible(cell) || atlas.completed(cell))
        continue;
      const double x0 = (i + kInset) * w, x1 = (i + 1 - kInset) * w;
      const double y0 = (j + kInset) * h, y1 = (j + 1 - kInset) * h;
      addSegment(crossPoints, crosses, x0, y0, x1, y1);
      addSegment(crossPoints, crosses, x0, y1, x1, y0);
      ++incompleteMarks;
    }
  incomplete->SetPoints(crossPoints);
  incomplete->SetLines(crosses);
  renderer->AddActor(makeLines(incomplete, 1.5, kLinesZ));
}

void AtlasView::Impl::addAxes() {
  const auto& keys = atlas.grid.axes();
  axes = std::make_unique<detail::AtlasAxes>(renderer, keys[0],
                                             keys.size() > 1 ? &keys[1] : nullptr, kWidth, height);
  titleText = atlasMetricTitle(metric);
  title = detail::makeTitle();
  renderer->AddActor2D(title);
  std::string note;
  for (std::size_t a = 2; a < keys.size(); ++a)
    note += std::string(a == 2 ? "slice " : ", ") + keys[a].key + " = " +
            formatAtlasNumber(keys[a].value(slice[a - 2])) +
            (keys[a].unit.empty() ? "" : " " + keys[a].unit) + " (" +
            std::to_string(slice[a - 2] + 1) + " of " + std::to_string(keys[a].count) + ")" +
            (a + 1 == keys.size() ? "\n" : "");
  note += "grey: infeasible, X: walk stopped, line: feasibility boundary\n--metric " + metric.name;
  noteText = note;
  this->note = detail::makeText(11);
  this->note->GetTextProperty()->SetVerticalJustificationToTop(); // placed by its top edge
  renderer->AddActor2D(this->note);
}

void AtlasView::Impl::addMarker() {
  const double radius = std::clamp(0.45 * std::min(cellWidth(), cellHeight()), 0.012, 0.035);
  const auto ring = [&](double r, double width, const detail::Rgb& colour) {
    vtkNew<vtkRegularPolygonSource> circle;
    circle->SetNumberOfSides(40);
    circle->SetRadius(r);
    circle->GeneratePolygonOff();
    circle->Update();
    vtkNew<vtkPolyData> shape;
    shape->DeepCopy(circle->GetOutput());
    auto actor = makeLines(shape, width, kMarkerZ);
    actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    actor->VisibilityOff();
    renderer->AddActor(actor);
    return actor;
  };
  markerOuter = ring(radius, 4.0, kLineColour);
  markerInner = ring(radius, 1.5, {1.0, 1.0, 1.0});
}

AtlasView::AtlasView(const AtlasTable& atlas, std::string_view metric, AtlasSlice slice)
    : impl_(std::make_unique<Impl>(atlas, metric)) {
  impl_->slice = slice;
  impl_->build();
}

AtlasView::~AtlasView() = default;

AtlasSlice AtlasView::sliceOf(const AtlasTable& atlas, const GaitParameters& parameters) {
  return atlasSliceOf(atlas.grid, parameters);
}

vtkRenderer* AtlasView::renderer() const {
  return impl_->renderer;
}
const AtlasTable& AtlasView::atlas() const {
  return impl_->atlas;
}
const AtlasMetric& AtlasView::metric() const {
  return impl_->metric;
}
AtlasSlice AtlasView::slice() const {
  return impl_->slice;
}

void AtlasView::setCurrentParameters(const GaitParameters& parameters) {
  Impl& d = *impl_;
  const auto position = gridPositionOf(d.atlas.grid, parameters);
  const auto inside = [](double p, int count) { return p >= -0.5 && p <= count - 0.5; };
  const auto dimensions = d.atlas.grid.dimensions();
  d.markerShown = inside(position[0], dimensions[0]) && inside(position[1], dimensions[1]);
  for (std::size_t a = 2; a < d.atlas.grid.axes().size(); ++a)
    d.markerShown = d.markerShown && std::abs(position[a] - d.slice[a - 2]) <= 0.5;
  d.marker = {(position[0] + 0.5) * d.cellWidth(), (position[1] + 0.5) * d.cellHeight()};
  for (vtkActor* ring : {d.markerOuter.Get(), d.markerInner.Get()}) {
    ring->SetPosition(d.marker.x, d.marker.y, kMarkerZ);
    ring->SetVisibility(d.markerShown);
  }
}

bool AtlasView::markerVisible() const {
  return impl_->markerShown;
}
glm::dvec2 AtlasView::markerPosition() const {
  return impl_->marker;
}

std::optional<std::int64_t> AtlasView::cellAt(double x, double y) const {
  const Impl& d = *impl_;
  if (!(x >= 0.0 && x < kWidth && y >= 0.0 && y < d.height))
    return std::nullopt;
  const int i = std::min(d.nx - 1, static_cast<int>(x / d.cellWidth()));
  const int j = std::min(d.ny - 1, static_cast<int>(y / d.cellHeight()));
  return d.cellOf(i, j);
}

glm::dvec2 AtlasView::cellCentre(std::int64_t cell) const {
  const auto indices = impl_->atlas.grid.indicesOf(cell);
  return {(indices[0] + 0.5) * impl_->cellWidth(), (indices[1] + 0.5) * impl_->cellHeight()};
}

std::array<unsigned char, 3> AtlasView::cellColour(std::int64_t cell) const {
  const auto indices = impl_->atlas.grid.indicesOf(cell);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(impl_->cells->GetCellData()->GetScalars());
  const vtkIdType id = static_cast<vtkIdType>(indices[1]) * impl_->nx + indices[0];
  return {rgb->GetValue(3 * id), rgb->GetValue(3 * id + 1), rgb->GetValue(3 * id + 2)};
}

int AtlasView::boundarySegmentCount() const {
  return impl_->boundarySegments;
}
int AtlasView::incompleteMarkCount() const {
  return impl_->incompleteMarks;
}
std::array<double, 2> AtlasView::colourRange() const {
  return {impl_->low, impl_->high};
}

std::vector<std::string> AtlasView::colourBarLabels() const {
  std::vector<std::string> texts;
  const auto actors = impl_->bar->textActors();
  for (std::size_t i = 0; i + 1 < actors.size(); ++i) // the last one is the title
    texts.emplace_back(actors[i]->GetInput());
  return texts;
}

std::vector<AtlasView::AxisLabel> AtlasView::axisLabels() const {
  std::vector<AxisLabel> labels;
  for (const auto& label : impl_->axes->labels())
    labels.push_back({label.xAxis, {label.worldX, label.worldY}, label.text});
  return labels;
}

std::vector<vtkTextActor*> AtlasView::textActors() const {
  const Impl& d = *impl_;
  std::vector<vtkTextActor*> all = {d.title, d.note};
  for (vtkTextActor* text : d.axes->textActors())
    all.push_back(text);
  for (vtkTextActor* text : d.bar->textActors())
    all.push_back(text);
  return all;
}

} // namespace gaitscope::views
