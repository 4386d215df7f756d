#include "atlas_dataset.h"

#include <cmath>

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include "gaitscope/params/version.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::views::atlas_detail {
namespace {

// Field data names, shared by the writer and the reader.
constexpr const char* kFormat = "gaitscope_atlas_format";
constexpr int kFormatVersion = 1;
constexpr const char* kVersionField = "gaitscope_version";
constexpr const char* kKeys = "atlas_keys";
constexpr const char* kUnits = "atlas_units";
constexpr const char* kMinimum = "atlas_minimum";
constexpr const char* kMaximum = "atlas_maximum";
constexpr const char* kCount = "atlas_count";
constexpr const char* kInteger = "atlas_integer";
constexpr const char* kBase = "base_configuration";
constexpr const char* kColumns = "value_columns";
constexpr const char* kColumnUnits = "value_units";
constexpr const char* kProblemKey = "problem_key";
constexpr const char* kProblem = "problem";

void addStrings(vtkFieldData* field, const char* name, const std::vector<std::string>& values) {
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
    array->SetValue(static_cast<vtkIdType>(i), values[i]);
  field->AddArray(array);
}

template <typename Array, typename Value>
void addNumbers(vtkFieldData* field, const char* name, const std::vector<Value>& values) {
  vtkNew<Array> array;
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
    array->SetValue(static_cast<vtkIdType>(i), values[i]);
  field->AddArray(array);
}

[[noreturn]] void invalid(const std::string& source, const std::string& what) {
  throw AtlasUsageError(AtlasUsageError::Input::Folder,
                        source + ": not a gaitscope atlas: " + what);
}

vtkStringArray* strings(vtkFieldData* field, const char* name, const std::string& source,
                        vtkIdType size) {
  auto* array = vtkStringArray::SafeDownCast(field->GetAbstractArray(name));
  if (!array || (size >= 0 && array->GetNumberOfValues() != size))
    invalid(source, std::string("the field array '") + name + "' is missing or has the wrong size");
  return array;
}

vtkDataArray* numbers(vtkFieldData* field, const char* name, const std::string& source,
                      vtkIdType size) {
  vtkDataArray* array = field->GetArray(name);
  if (!array || array->GetNumberOfTuples() != size)
    invalid(source, std::string("the field array '") + name + "' is missing or has the wrong size");
  return array;
}

} // namespace

vtkSmartPointer<vtkImageData> makeAtlasImage(const AtlasGrid& grid, const AtlasPiece& piece,
                                             bool withTexts) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  Extent extent = piece.extent;
  image->SetExtent(extent.data());
  double origin[3] = {0.0, 0.0, 0.0}, spacing[3] = {1.0, 1.0, 1.0};
  const auto& axes = grid.axes();
  for (std::size_t a = 0; a < axes.size(); ++a) {
    origin[a] = axes[a].minimum;
    spacing[a] = axes[a].step();
  }
  image->SetOrigin(origin);
  image->SetSpacing(spacing);

  const auto columns = atlasValueColumns();
  const vtkIdType points = static_cast<vtkIdType>(pointCount(piece.extent));
  for (std::size_t c = 0; c < columns.size(); ++c) {
    vtkSmartPointer<vtkDataArray> array;
    if (c < static_cast<std::size_t>(kFirstMetricColumn))
      array = vtkSmartPointer<vtkUnsignedCharArray>::New();
    else
      array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetName(columns[c].name.c_str());
    array->SetNumberOfTuples(points);
    for (vtkIdType p = 0; p < points; ++p)
      array->SetTuple1(p, piece.values[static_cast<std::size_t>(p) * columns.size() + c]);
    image->GetPointData()->AddArray(array);
  }

  vtkFieldData* field = image->GetFieldData();
  addNumbers<vtkIntArray>(field, kFormat, std::vector<int>{kFormatVersion});
  addStrings(field, kVersionField, {std::string(gaitscope::params::kVersion)});
  std::vector<std::string> keys, units;
  std::vector<double> minimum, maximum;
  std::vector<int> count, integer;
  for (const SweepAxis& axis : axes) {
    keys.push_back(axis.key);
    units.push_back(axis.unit);
    minimum.push_back(axis.minimum);
    maximum.push_back(axis.maximum);
    count.push_back(axis.count);
    integer.push_back(axis.integer ? 1 : 0);
  }
  addStrings(field, kKeys, keys);
  addStrings(field, kUnits, units);
  addNumbers<vtkDoubleArray>(field, kMinimum, minimum);
  addNumbers<vtkDoubleArray>(field, kMaximum, maximum);
  addNumbers<vtkIntArray>(field, kCount, count);
  addNumbers<vtkIntArray>(field, kInteger, integer);
  addStrings(field, kBase, configurationLines(grid.base()));
  std::vector<std::string> names, columnUnits;
  for (const AtlasColumn& column : columns) {
    names.push_back(column.name);
    columnUnits.push_back(column.unit);
  }
  addStrings(field, kColumns, names);
  addStrings(field, kColumnUnits, columnUnits);
  if (withTexts) {
    std::vector<std::string> problemKeys, problems;
    for (const AtlasCellText& text : piece.texts) {
      problemKeys.push_back(text.problemKey);
      problems.push_back(text.problem);
    }
    addStrings(field, kProblemKey, problemKeys);
    addStrings(field, kProblem, problems);
  }
  return image;
}

AtlasTable atlasFromImage(vtkImageData* image, const std::string& source) {
  vtkFieldData* field = image->GetFieldData();
  vtkDataArray* format = field->GetArray(kFormat);
  if (!format || format->GetNumberOfTuples() != 1)
    invalid(source, std::string("atlas.vti has no '") + kFormat + "' field array");
  if (format->GetTuple1(0) != kFormatVersion)
    invalid(source, "atlas format " + std::to_string(format->GetTuple1(0)) +
                        " (this gaitscope reads format " + std::to_string(kFormatVersion) + ")");
  vtkStringArray* keys = strings(field, kKeys, source, -1);
  const vtkIdType axesCount = keys->GetNumberOfValues();
  if (axesCount < 1 || axesCount > kMaxSweepAxes)
    invalid(source, "it sweeps " + std::to_string(axesCount) + " keys");
  vtkStringArray* units = strings(field, kUnits, source, axesCount);
  vtkDataArray* minimum = numbers(field, kMinimum, source, axesCount);
  vtkDataArray* maximum = numbers(field, kMaximum, source, axesCount);
  vtkDataArray* count = numbers(field, kCount, source, axesCount);
  vtkDataArray* integer = numbers(field, kInteger, source, axesCount);
  std::vector<SweepAxis> axes;
  for (vtkIdType a = 0; a < axesCount; ++a) {
    SweepAxis axis;
    axis.key = keys->GetValue(a);
    axis.unit = units->GetValue(a);
    axis.minimum = minimum->GetTuple1(a);
    axis.maximum = maximum->GetTuple1(a);
    axis.count = static_cast<int>(count->GetTuple1(a));
    axis.integer = integer->GetTuple1(a) != 0.0;
    axes.push_back(axis);
  }
  vtkStringArray* base = strings(field, kBase, source, -1);
  std::vector<std::string> lines;
  for (vtkIdType i = 0; i < base->GetNumberOfValues(); ++i)
    lines.push_back(base->GetValue(i));
  AtlasTable table{AtlasGrid(parametersFromLines(lines), axes), {}, {}, {}};
  const auto dims = table.grid.dimensions();
  int imageDims[3];
  image->GetDimensions(imageDims);
  if (imageDims[0] != dims[0] || imageDims[1] != dims[1] || imageDims[2] != dims[2])
    invalid(source, "the image's dimensions do not match the swept counts");

  vtkStringArray* columnNames = strings(field, kColumns, source, -1);
  vtkStringArray* columnUnits =
      strings(field, kColumnUnits, source, columnNames->GetNumberOfValues());
  const vtkIdType cells = static_cast<vtkIdType>(table.grid.cellCount());
  std::vector<vtkDataArray*> arrays;
  for (vtkIdType c = 0; c < columnNames->GetNumberOfValues(); ++c) {
    table.columns.push_back({columnNames->GetValue(c), columnUnits->GetValue(c)});
    vtkDataArray* array = image->GetPointData()->GetArray(columnNames->GetValue(c).c_str());
    if (!array || array->GetNumberOfTuples() != cells || array->GetNumberOfComponents() != 1)
      invalid(source, "the point array '" + columnNames->GetValue(c) + "' is missing");
    arrays.push_back(array);
  }
  if (table.columns.size() < static_cast<std::size_t>(kFirstMetricColumn) ||
      table.columns[kFeasibleColumn].name != "feasible" ||
      table.columns[kCompletedColumn].name != "completed" ||
      table.columns[kPassedColumn].name != "passed")
    invalid(source, "its first columns are not feasible, completed, passed");
  table.values.resize(static_cast<std::size_t>(cells) * arrays.size());
  for (vtkIdType p = 0; p < cells; ++p)
    for (std::size_t c = 0; c < arrays.size(); ++c)
      table.values[static_cast<std::size_t>(p) * arrays.size() + c] = arrays[c]->GetTuple1(p);
  vtkStringArray* problemKeys = strings(field, kProblemKey, source, cells);
  vtkStringArray* problems = strings(field, kProblem, source, cells);
  table.texts.resize(static_cast<std::size_t>(cells));
  for (vtkIdType p = 0; p < cells; ++p)
    table.texts[static_cast<std::size_t>(p)] = {problemKeys->GetValue(p), problems->GetValue(p)};
  return table;
}

} // namespace gaitscope::views::atlas_detail
