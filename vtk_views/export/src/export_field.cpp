#include "export_field.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "gaitscope/solver/kinematics.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace gaitscope::views::exporting {

namespace {
constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
constexpr double kRangeStepDeg = 10.0;
} // namespace

vtkSmartPointer<vtkImageData> makeDetJField(const GaitModel& model, const AngleRange& range) {
  const LegGeometry leg{model.upperLeg(), model.lowerLeg()};
  const int thetaPoints =
      static_cast<int>(std::lround((range.thetaMaxDeg - range.thetaMinDeg) / kFieldSpacingDeg)) + 1;
  const int zetaPoints =
      static_cast<int>(std::lround((range.zetaMaxDeg - range.zetaMinDeg) / kFieldSpacingDeg)) + 1;

  auto field = vtkSmartPointer<vtkImageData>::New();
  field->SetOrigin(range.thetaMinDeg, range.zetaMinDeg, 0.0);
  field->SetSpacing(kFieldSpacingDeg, kFieldSpacingDeg, 1.0);
  field->SetDimensions(thetaPoints, zetaPoints, 1);

  const vtkIdType count = field->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> detJ;
  detJ->SetName("detJ");
  detJ->SetNumberOfTuples(count);
  vtkNew<vtkDoubleArray> absSin;
  absSin->SetName("abs_sin_zeta");
  absSin->SetNumberOfTuples(count);
  vtkNew<vtkIntArray> singular;
  singular->SetName("singular");
  singular->SetNumberOfTuples(count);
  for (int j = 0; j < zetaPoints; ++j) {
    for (int i = 0; i < thetaPoints; ++i) {
      const vtkIdType id = static_cast<vtkIdType>(j) * thetaPoints + i;
      double point[3];
      field->GetPoint(id, point);
      const LegAngles angles{point[0] / kDegreesPerRadian, point[1] / kDegreesPerRadian};
      const LegFrame readout = describeLeg(leg, angles, model.singularThreshold());
      detJ->SetValue(id, readout.detJ);
      absSin->SetValue(id, readout.absSinKnee);
      singular->SetValue(id, readout.singular ? 1 : 0);
    }
  }
  field->GetPointData()->AddArray(detJ);
  field->GetPointData()->AddArray(absSin);
  field->GetPointData()->AddArray(singular);
  field->GetPointData()->SetActiveScalars("detJ");
  return field;
}

void TrajectoryRecorder::add(const FrameData& frame) {
  Sample sample{};
  for (int side = 0; side < 2; ++side) {
    sample.thetaDeg[side] = frame.legs[side].hipAngle * kDegreesPerRadian;
    sample.zetaDeg[side] = frame.legs[side].kneeFlexion * kDegreesPerRadian;
    sample.singular[side] = frame.legs[side].singular;
  }
  sample.time = frame.time;
  sample.frame = frame.frame;
  samples_.push_back(sample);
}

AngleRange TrajectoryRecorder::coveringRange() const {
  AngleRange range;
  for (const Sample& sample : samples_) {
    for (int side = 0; side < 2; ++side) {
      range.thetaMinDeg = std::min(
          range.thetaMinDeg, kRangeStepDeg * std::floor(sample.thetaDeg[side] / kRangeStepDeg));
      range.thetaMaxDeg = std::max(
          range.thetaMaxDeg, kRangeStepDeg * std::ceil(sample.thetaDeg[side] / kRangeStepDeg));
      range.zetaMinDeg = std::min(range.zetaMinDeg,
                                  kRangeStepDeg * std::floor(sample.zetaDeg[side] / kRangeStepDeg));
      range.zetaMaxDeg = std::max(range.zetaMaxDeg,
                                  kRangeStepDeg * std::ceil(sample.zetaDeg[side] / kRangeStepDeg));
    }
  }
  return range;
}

vtkSmartPointer<vtkPolyData> TrajectoryRecorder::build() const {
  const auto frames = static_cast<vtkIdType>(samples_.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(2 * frames);
  vtkNew<vtkIntArray> frameIds;
  frameIds->SetName("frame");
  frameIds->SetNumberOfTuples(2 * frames);
  vtkNew<vtkDoubleArray> times;
  times->SetName("time");
  times->SetNumberOfTuples(2 * frames);
  vtkNew<vtkIntArray> singular;
  singular->SetName("singular");
  singular->SetNumberOfTuples(2 * frames);
  vtkNew<vtkIntArray> sides;
  sides->SetName("side");
  sides->SetNumberOfTuples(2 * frames);
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> cellSides;
  cellSides->SetName("side");

  for (int side = 0; side < 2; ++side) {
    const vtkIdType first = side * frames;
    lines->InsertNextCell(frames);
    for (vtkIdType i = 0; i < frames; ++i) {
      const Sample& sample = samples_[static_cast<std::size_t>(i)];
      points->SetPoint(first + i, sample.thetaDeg[side], sample.zetaDeg[side], 0.0);
      frameIds->SetValue(first + i, sample.frame);
      times->SetValue(first + i, sample.time);
      singular->SetValue(first + i, sample.singular[side] ? 1 : 0);
      sides->SetValue(first + i, side);
      lines->InsertCellPoint(first + i);
    }
    cellSides->InsertNextValue(side);
  }

  auto trajectory = vtkSmartPointer<vtkPolyData>::New();
  trajectory->SetPoints(points);
  trajectory->SetLines(lines);
  trajectory->GetPointData()->AddArray(frameIds);
  trajectory->GetPointData()->AddArray(times);
  trajectory->GetPointData()->AddArray(singular);
  trajectory->GetPointData()->AddArray(sides);
  trajectory->GetCellData()->AddArray(cellSides);
  return trajectory;
}

} // namespace gaitscope::views::exporting
