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

std::string withUnit(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + " (" + unit + ")";
}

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
  vtkSmartPointer<vtkTextActor> title, note, verticalTitle;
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
  if (!(low <= high))
    low = 0.0, high = 1.0;
  if (high == low) // one value everywhere: centre it on the map
    low -= 0.5 * std::max(1.0, std::abs(low)), high += 0.5 * std::max(1.0, std::abs(high));
  renderer->SetBackground(detail::kBackground[0], detail::kBackground[1], detail::kBackground[2]);
  paintCells();
  drawMarks();
  addAxes();
  addMarker();
  resize = std::make_unique<ResizeHook>(renderer, [this](int w, int h) { layout(w, h); });
}

// Fonts follow the viewport height; the cells take what the title, notes, axis labels and
// colour bar leave (measured, so nothing overlaps at any size).
void AtlasView::Impl::layout(int width, int viewportHeight) {
  using namespace detail;
  const int titleFont = scaledFontSize(kTitleFont, kTitleFloor, viewportHeight);
  const int noteFont = scaledFontSize(kNoteFont, kNoteFloor, viewportHeight);
  const int labelFont = scaledFontSize(kLabelFont, kLabelFloor, viewportHeight);
  const int textWidth = width - 2 * kPadPixels;
  title->GetTextProperty()->SetFontSize(titleFont);
  const int titleHeight = fitText(title, {titleText, metric.name}, textWidth);
  placeText(title, kPadPixels, viewportHeight - kPadPixels);
  note->GetTextProperty()->SetFontSize(noteFont);
  const int noteHeight = fitText(note, {noteText}, textWidth);
  placeText(note, kPadPixels, viewportHeight - kPadPixels - titleHeight - 2);
  const int barWidth = bar->layout(labelFont);
  int left = kPadPixels + 5 * labelFont; // the value labels of the vertical axis
  if (verticalTitle) {
    verticalTitle->GetTextProperty()->SetFontSize(labelFont);
    left += labelFont + kPadPixels;
  }
  const int bottom = kPadPixels + 4 * labelFont; // value labels and the key under the axis
  const int top = kPadPixels + titleHeight + 2 + noteHeight + 2 * kPadPixels;
  const int right = 2 * kPadPixels + barWidth + kPadPixels;
  frameRectangle(renderer, 0.0, kWidth, 0.0, height, width, viewportHeight, left, right, bottom,
                 top);
  if (verticalTitle)
    verticalTitle->SetPosition(kPadPixels + 0.6 * labelFont, 0.5 * (bottom + viewportHeight - top));
  bar->place(width - kPadPixels, bottom, viewportHeight - top);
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

  std::vector<double> labels;
  for (int i = 0; i <= 4; ++i)
    labels.push_back(low + (high - low) * i / 4.0);
  // Atlas ranges can be narrow: one more digit than the views.
  bar = std::make_unique<detail::ColourBar>(renderer, colours, low, high, labels,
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
  const auto& axes = atlas.grid.axes();
  const auto labels = [](const SweepAxis& axis) { return std::clamp(axis.count, 2, 5); };
  const double w = cellWidth(), h = cellHeight();
  renderer->AddActor2D(detail::makeHorizontalValueAxis(
      0.0, 0.5 * w, kWidth - 0.5 * w, axes[0].minimum, axes[0].maximum, labels(axes[0]),
      withUnit(axes[0].key, axes[0].unit)));
  if (axes.size() > 1) {
    renderer->AddActor2D(detail::makeVerticalValueAxis(
        0.0, 0.5 * h, height - 0.5 * h, axes[1].minimum, axes[1].maximum, labels(axes[1]), ""));
    // The key names the axis along it (a horizontal title would not fit left of the labels).
    verticalTitle = detail::makeText(13);
    verticalTitle->GetTextProperty()->SetOrientation(90.0);
    verticalTitle->GetTextProperty()->SetJustificationToCentered();
    verticalTitle->GetTextProperty()->SetVerticalJustificationToCentered();
    verticalTitle->SetInput(forDisplay(withUnit(axes[1].key, axes[1].unit)).c_str());
    renderer->AddActor2D(verticalTitle);
  }
  titleText = forDisplay(withUnit(metric.name, metric.unit));
  title = detail::makeTitle();
  renderer->AddActor2D(title);
  std::string note;
  for (std::size_t a = 2; a < axes.size(); ++a)
    note += std::string(a == 2 ? "slice " : ", ") + axes[a].key + " = " +
            formatAtlasNumber(axes[a].value(slice[a - 2])) +
            (axes[a].unit.empty() ? "" : " " + axes[a].unit) + " (" +
            std::to_string(slice[a - 2] + 1) + " of " + std::to_string(axes[a].count) + ")" +
            (a + 1 == axes.size() ? "\n" : "");
  note += "grey: infeasible, X: walk stopped, line: feasibility boundary";
  noteText = forDisplay(note);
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

} // namespace gaitscope::views
