#include "export_skeleton.h"

#include <limits>
#include <string>
#include <variant>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>

#include "gaitscope/solver/frame_columns.h"

using namespace gaitscope::solver;

namespace gaitscope::views::exporting {

namespace {

template <class ArrayType>
ArrayType* namedArray(vtkFieldData* fields, const char* name, int tuples) {
  if (auto* existing = ArrayType::SafeDownCast(fields->GetAbstractArray(name))) {
    return existing;
  }
  vtkNew<ArrayType> created;
  created->SetName(name);
  created->SetNumberOfTuples(tuples);
  fields->AddArray(created);
  return created.Get();
}

// SetValue does not touch the array's modification time, and the XML writer takes each
// array's RangeMin/RangeMax from its range cache, which is only recomputed when that time
// changes: without Modified() every file would carry frame 0's ranges.
void setDouble(vtkFieldData* fields, const char* name, double value) {
  auto* array = namedArray<vtkDoubleArray>(fields, name, 1);
  array->SetValue(0, value);
  array->Modified();
}

void setInt(vtkFieldData* fields, const char* name, int value) {
  auto* array = namedArray<vtkIntArray>(fields, name, 1);
  array->SetValue(0, value);
  array->Modified();
}

} // namespace

bool legOfJoint(Joint joint, Side& side) {
  switch (joint) {
  case Joint::HipR:
  case Joint::KneeR:
  case Joint::FootR:
    side = Side::Right;
    return true;
  case Joint::HipL:
  case Joint::KneeL:
  case Joint::FootL:
    side = Side::Left;
    return true;
  default:
    return false;
  }
}

SkeletonDataset::SkeletonDataset() {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble(); // metres to 1e-9 m need doubles
  points->SetNumberOfPoints(static_cast<vtkIdType>(kJointCount));
  polyData_->SetPoints(points);

  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> boneIds;
  boneIds->SetName(arrays::kBoneId);
  for (std::size_t bone = 0; bone < kBoneCount; ++bone) {
    const vtkIdType ends[2] = {static_cast<vtkIdType>(index(kBones[bone][0])),
                               static_cast<vtkIdType>(index(kBones[bone][1]))};
    lines->InsertNextCell(2, ends);
    boneIds->InsertNextValue(static_cast<int>(bone));
  }
  polyData_->SetLines(lines);
  polyData_->GetCellData()->AddArray(boneIds);

  vtkNew<vtkIntArray> jointIds;
  jointIds->SetName(arrays::kJointId);
  vtkNew<vtkDoubleArray> detJ;
  detJ->SetName(arrays::kDetJ);
  vtkNew<vtkDoubleArray> absSin;
  absSin->SetName(arrays::kAbsSinZeta);
  vtkNew<vtkIntArray> singular;
  singular->SetName(arrays::kSingular);
  for (std::size_t joint = 0; joint < kJointCount; ++joint) {
    jointIds->InsertNextValue(static_cast<int>(joint));
  }
  detJ->SetNumberOfTuples(static_cast<vtkIdType>(kJointCount));
  absSin->SetNumberOfTuples(static_cast<vtkIdType>(kJointCount));
  singular->SetNumberOfTuples(static_cast<vtkIdType>(kJointCount));
  polyData_->GetPointData()->AddArray(jointIds);
  polyData_->GetPointData()->AddArray(detJ);
  polyData_->GetPointData()->AddArray(absSin);
  polyData_->GetPointData()->AddArray(singular);
  polyData_->GetPointData()->SetActiveScalars(arrays::kDetJ);

  vtkNew<vtkStringArray> jointNames;
  jointNames->SetName(arrays::kJointNames);
  for (std::string_view name : kJointNames) {
    jointNames->InsertNextValue(std::string(name));
  }
  vtkNew<vtkStringArray> boneNames;
  boneNames->SetName(arrays::kBoneNames);
  for (std::string_view name : kBoneNames) {
    boneNames->InsertNextValue(std::string(name));
  }
  polyData_->GetFieldData()->AddArray(jointNames);
  polyData_->GetFieldData()->AddArray(boneNames);
}

void SkeletonDataset::update(const FrameData& frame) {
  vtkPoints* points = polyData_->GetPoints();
  auto* detJ = vtkDoubleArray::SafeDownCast(polyData_->GetPointData()->GetArray(arrays::kDetJ));
  auto* absSin =
      vtkDoubleArray::SafeDownCast(polyData_->GetPointData()->GetArray(arrays::kAbsSinZeta));
  auto* singular =
      vtkIntArray::SafeDownCast(polyData_->GetPointData()->GetArray(arrays::kSingular));
  for (std::size_t joint = 0; joint < kJointCount; ++joint) {
    const glm::dvec3& p = frame.joints[joint];
    const auto id = static_cast<vtkIdType>(joint);
    points->SetPoint(id, p.x, p.y, p.z);
    Side side{};
    if (legOfJoint(static_cast<Joint>(joint), side)) {
      const LegFrame& leg = frame.leg(side);
      detJ->SetValue(id, leg.detJ);
      absSin->SetValue(id, leg.absSinKnee);
      singular->SetValue(id, leg.singular ? 1 : 0);
    } else { // no leg, no Jacobian: NaN shows as ParaView's NaN colour
      detJ->SetValue(id, std::numeric_limits<double>::quiet_NaN());
      absSin->SetValue(id, std::numeric_limits<double>::quiet_NaN());
      singular->SetValue(id, 0);
    }
  }
  points->Modified();
  detJ->Modified();
  absSin->Modified();
  singular->Modified();
  setFrameFieldData(polyData_, frame);
  polyData_->Modified();
}

void setFrameFieldData(vtkPolyData* target, const FrameData& frame) {
  vtkFieldData* fields = target->GetFieldData();
  setDouble(fields, arrays::kTimeValue, frame.time); // first: the frame's time for ParaView
  for (const FrameColumn& column : frameColumns()) {
    if (!column.fieldData)
      continue;
    const ColumnValue value = column.fieldValue(frame);
    if (const auto* number = std::get_if<double>(&value))
      setDouble(fields, column.name.c_str(), *number);
    else // the table's field columns are numbers (checked by ExportTables tests)
      setInt(fields, column.name.c_str(), std::get<int>(value));
  }
  fields->Modified();
}

} // namespace gaitscope::views::exporting
