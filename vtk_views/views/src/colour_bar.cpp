#include "colour_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkScalarsToColors.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include "gaitscope_views/text_layout.h"
#include "view_support.h"

using namespace gaitscope::solver;

namespace gaitscope::views::detail {
namespace {
constexpr int kCells = 128; // fine enough for the knee map's sharp band edge
constexpr int kGap = 3;
constexpr double kStripFontWidths = 0.9; // strip width, in font sizes
} // namespace

ColourBar::ColourBar(vtkRenderer* renderer, vtkScalarsToColors* colours, double from, double to,
                     std::vector<double> labels, const std::string& title, const char* format)
    : colours_(colours), from_(from), to_(to), values_(std::move(labels)),
      strip_(vtkSmartPointer<vtkPolyData>::New()), stripActor_(vtkSmartPointer<vtkActor2D>::New()) {
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(2 * (kCells + 1));
  vtkNew<vtkCellArray> quads;
  for (vtkIdType i = 0; i < kCells; ++i) {
    const vtkIdType ids[4] = {2 * i, 2 * i + 1, 2 * i + 3, 2 * i + 2};
    quads->InsertNextCell(4, ids);
  }
  strip_->SetPoints(points);
  strip_->SetPolys(quads);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(kCells);
  strip_->GetCellData()->SetScalars(rgb);
  vtkNew<vtkPolyDataMapper2D> mapper; // points in viewport pixels
  mapper->SetInputData(strip_);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  stripActor_->SetMapper(mapper);
  renderer->AddActor2D(stripActor_);
  auto makeLabel = [&](const std::string& text) {
    auto label = vtkSmartPointer<vtkTextActor>::New();
    label->GetPositionCoordinate()->SetCoordinateSystemToViewport();
    applyFont(label->GetTextProperty(), Font::Sans);
    label->GetTextProperty()->SetColor(kTextColour[0], kTextColour[1], kTextColour[2]);
    label->SetInput(forDisplay(text).c_str());
    renderer->AddActor2D(label);
    return label;
  };
  for (double value : values_) {
    char text[32];
    std::snprintf(text, sizeof text, format, std::abs(value) < 1e-12 ? 0.0 : value);
    auto label = makeLabel(text);
    label->GetTextProperty()->SetVerticalJustificationToCentered();
    labels_.push_back(label);
  }
  title_ = makeLabel(title);
  title_->GetTextProperty()->SetJustificationToRight();
  title_->GetTextProperty()->SetVerticalJustificationToTop();
  refresh();
}

ColourBar::~ColourBar() = default;

void ColourBar::refresh() {
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(strip_->GetCellData()->GetScalars());
  for (int i = 0; i < kCells; ++i) {
    const double value = from_ + (to_ - from_) * (i + 0.5) / kCells;
    const unsigned char* colour = colours_->MapValue(value);
    rgb->SetTuple3(i, colour[0], colour[1], colour[2]);
  }
  rgb->Modified();
  strip_->Modified();
}

int ColourBar::layout(int fontSize) {
  fontSize_ = fontSize;
  labelWidth_ = 0;
  for (auto& label : labels_) {
    label->GetTextProperty()->SetFontSize(fontSize);
    labelWidth_ =
        std::max(labelWidth_, measureText(label->GetTextProperty(), label->GetInput())[0]);
  }
  title_->GetTextProperty()->SetFontSize(fontSize);
  const auto title = measureText(title_->GetTextProperty(), title_->GetInput());
  titleWidth_ = title[0];
  titleHeight_ = title[1];
  const int strip = static_cast<int>(std::lround(kStripFontWidths * fontSize));
  return std::max(strip + kGap + labelWidth_, titleWidth_);
}

void ColourBar::place(int right, int bottom, int top) {
  const int strip = static_cast<int>(std::lround(kStripFontWidths * fontSize_));
  const int left = right - std::max(strip + kGap + labelWidth_, titleWidth_);
  const int stripTop = top - titleHeight_ - kGap - fontSize_ / 2; // room for the top label
  const int stripBottom = bottom + fontSize_ / 2;
  vtkPoints* points = strip_->GetPoints();
  for (int i = 0; i <= kCells; ++i) {
    const double y = stripBottom + (stripTop - stripBottom) * static_cast<double>(i) / kCells;
    points->SetPoint(2 * i, left, y, 0.0);
    points->SetPoint(2 * i + 1, left + strip, y, 0.0);
  }
  points->Modified();
  strip_->Modified();
  for (std::size_t i = 0; i < labels_.size(); ++i) {
    const double y = stripBottom + (stripTop - stripBottom) * (values_[i] - from_) / (to_ - from_);
    labels_[i]->SetPosition(left + strip + kGap, y);
  }
  title_->SetPosition(right, top);
}

std::vector<vtkTextActor*> ColourBar::textActors() const {
  std::vector<vtkTextActor*> all(labels_.begin(), labels_.end());
  all.push_back(title_);
  return all;
}

} // namespace gaitscope::views::detail
