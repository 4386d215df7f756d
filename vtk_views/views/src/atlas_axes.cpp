#include "atlas_axes.h"

#include <algorithm>
#include <cmath>

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "gaitscope/sweep/atlas_table.h"
#include "gaitscope_views/text_layout.h"
#include "view_support.h"
#include "world_overlay.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::views::detail {
namespace {

constexpr int kTickPixels = 4, kGapPixels = 3;
/// Labels measured for the margins: at most this many of an axis's values (its widest
/// label among them stands for all).
constexpr int kMeasuredLabels = 40;

std::string withUnit(const SweepAxis& axis) {
  return axis.unit.empty() ? axis.key : axis.key + " (" + axis.unit + ")";
}

/// A text actor whose anchor is an offset in pixels from a world point.
vtkSmartPointer<vtkTextActor> makeAnchoredText() {
  auto text = vtkSmartPointer<vtkTextActor>::New();
  vtkNew<vtkCoordinate> anchor;
  anchor->SetCoordinateSystemToWorld();
  text->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  text->GetPositionCoordinate()->SetReferenceCoordinate(anchor);
  text->GetPositionCoordinate()->SetValue(0.0, 0.0);
  applyFont(text->GetTextProperty(), Font::Sans);
  text->GetTextProperty()->SetColor(kTextColour[0], kTextColour[1], kTextColour[2]);
  return text;
}

void anchorAt(vtkTextActor* text, double worldX, double worldY) {
  text->GetPositionCoordinate()->GetReferenceCoordinate()->SetValue(worldX, worldY, 0.0);
}

} // namespace

struct AtlasAxes::Axis {
  const SweepAxis* key = nullptr;
  bool x = true;
  double cellSize = 1.0;                             ///< world
  std::vector<vtkSmartPointer<vtkTextActor>> labels; ///< a pool; unused ones are empty
  std::vector<int> shown;                            ///< indices of the labelled values
  vtkSmartPointer<vtkTextActor> title;
  int widest = 0;      ///< widest label, pixels
  int labelHeight = 0; ///< pixels
  int decimals = 0;    ///< atlasAxisDecimals
  std::string text(int index) const { return forDisplay(atlasAxisLabel(*key, index, decimals)); }
  /// World anchor of the label of value `index`: its cell's centre on the map's edge.
  std::array<double, 2> anchor(int index) const {
    const double centre = (index + 0.5) * cellSize;
    return x ? std::array{centre, 0.0} : std::array{0.0, centre};
  }
};

AtlasAxes::AtlasAxes(vtkRenderer* renderer, const SweepAxis& x, const SweepAxis* y, double width,
                     double height)
    : renderer_(renderer), ticks_(vtkSmartPointer<vtkPolyData>::New()) {
  tickActor_ = makeWorldOverlay(ticks_);
  tickActor_->GetProperty()->SetColor(kTextColour[0], kTextColour[1], kTextColour[2]);
  tickActor_->GetProperty()->SetLineWidth(1.0);
  renderer->AddActor2D(tickActor_);
  const auto addAxis = [&](const SweepAxis& key, bool along, double length) {
    Axis axis;
    axis.key = &key;
    axis.decimals = atlasAxisDecimals(key);
    axis.x = along;
    axis.cellSize = length / key.count;
    axis.title = makeAnchoredText();
    axis.title->SetInput(forDisplay(withUnit(key)).c_str());
    vtkTextProperty* title = axis.title->GetTextProperty();
    title->SetJustificationToCentered();
    if (along) {
      title->SetVerticalJustificationToTop();
      anchorAt(axis.title, 0.5 * width, 0.0);
    } else {
      // Turned 90° counter-clockwise: the text's bottom faces right, towards the labels.
      title->SetOrientation(90.0);
      title->SetVerticalJustificationToBottom();
      anchorAt(axis.title, 0.0, 0.5 * height);
    }
    renderer->AddActor2D(axis.title);
    axes_.push_back(std::move(axis));
  };
  addAxis(x, true, width);
  if (y)
    addAxis(*y, false, height);
}

AtlasAxes::~AtlasAxes() = default;

AtlasAxes::Margins AtlasAxes::layout(int labelFont, int titleFont) {
  labelFont_ = labelFont;
  Margins margins;
  for (Axis& axis : axes_) {
    // Measured with a probe in the labels' font: the widest of a spread of the values.
    vtkNew<vtkTextProperty> probe;
    applyFont(probe, Font::Sans);
    probe->SetFontSize(labelFont);
    axis.widest = axis.labelHeight = 0;
    for (int index : atlasLabelIndices(axis.key->count, kMeasuredLabels)) {
      const auto size = measureText(probe, axis.text(index));
      axis.widest = std::max(axis.widest, size[0]);
      axis.labelHeight = std::max(axis.labelHeight, size[1]);
    }
    for (auto& label : axis.labels)
      label->GetTextProperty()->SetFontSize(labelFont);
    axis.title->GetTextProperty()->SetFontSize(titleFont);
    const int titleHeight = measureText(axis.title->GetTextProperty(), "Mg")[1];
    if (axis.x) {
      const int below = kTickPixels + kGapPixels + axis.labelHeight + kGapPixels;
      axis.title->GetPositionCoordinate()->SetValue(0.0, -below);
      margins.bottom = below + titleHeight + kGapPixels;
      margins.right = std::max(margins.right, (axis.widest + 1) / 2);
    } else {
      const int beside = kTickPixels + kGapPixels + axis.widest + kGapPixels;
      axis.title->GetPositionCoordinate()->SetValue(-beside, 0.0);
      margins.left = beside + titleHeight + kGapPixels;
      margins.top = std::max(margins.top, (axis.labelHeight + 1) / 2);
    }
  }
  if (axes_.size() == 1) // a strip: the end labels may reach past its sides
    margins.left = std::max(margins.left, (axes_[0].widest + 1) / 2);
  return margins;
}

void AtlasAxes::setWorldPerPixel(double worldPerPixel) {
  worldPerPixel_ = worldPerPixel;
  for (Axis& axis : axes_) {
    // Neighbouring labels k cells apart need their extent and two gaps between centres.
    const double cellPixels = axis.cellSize / std::max(worldPerPixel, 1e-12);
    const int extent = (axis.x ? axis.widest : axis.labelHeight) + 2 * kGapPixels;
    const int every = std::max(1, static_cast<int>(std::ceil(extent / std::max(cellPixels, 1e-9))));
    const int fit = (axis.key->count - 1) / every + 1;
    place(axis, atlasLabelIndices(axis.key->count, fit));
  }
  rebuildTicks();
}

void AtlasAxes::place(Axis& axis, const std::vector<int>& indices) {
  axis.shown = indices;
  while (axis.labels.size() < indices.size()) {
    auto label = makeAnchoredText();
    vtkTextProperty* property = label->GetTextProperty();
    property->SetFontSize(labelFont_);
    if (axis.x) {
      property->SetJustificationToCentered();
      property->SetVerticalJustificationToTop();
      label->GetPositionCoordinate()->SetValue(0.0, -(kTickPixels + kGapPixels));
    } else {
      property->SetJustificationToRight();
      property->SetVerticalJustificationToCentered();
      label->GetPositionCoordinate()->SetValue(-(kTickPixels + kGapPixels), 0.0);
    }
    renderer_->AddActor2D(label);
    axis.labels.push_back(label);
  }
  for (std::size_t i = 0; i < axis.labels.size(); ++i) {
    vtkTextActor* label = axis.labels[i];
    if (i < indices.size()) {
      const auto at = axis.anchor(indices[i]);
      anchorAt(label, at[0], at[1]);
      label->SetInput(axis.text(indices[i]).c_str());
    } else {
      label->SetInput(""); // not visibility: the text is the state
    }
  }
}

void AtlasAxes::rebuildTicks() {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  const double tick = kTickPixels * worldPerPixel_;
  for (const Axis& axis : axes_)
    for (int index : axis.shown) {
      const auto at = axis.anchor(index);
      const vtkIdType ids[2] = {points->InsertNextPoint(at[0], at[1], 0.0),
                                points->InsertNextPoint(at[0] - (axis.x ? 0.0 : tick),
                                                        at[1] - (axis.x ? tick : 0.0), 0.0)};
      cells->InsertNextCell(2, ids);
    }
  ticks_->SetPoints(points);
  ticks_->SetLines(cells);
  ticks_->Modified();
}

std::vector<AtlasAxes::Label> AtlasAxes::labels() const {
  std::vector<Label> all;
  for (const Axis& axis : axes_)
    for (std::size_t i = 0; i < axis.shown.size(); ++i) {
      const auto at = axis.anchor(axis.shown[i]);
      all.push_back({axis.x, at[0], at[1], axis.labels[i]->GetInput()});
    }
  return all;
}

std::vector<vtkTextActor*> AtlasAxes::textActors() const {
  std::vector<vtkTextActor*> all;
  for (const Axis& axis : axes_) {
    for (const auto& label : axis.labels)
      if (label->GetInput() && *label->GetInput())
        all.push_back(label);
    all.push_back(axis.title);
  }
  return all;
}

} // namespace gaitscope::views::detail
