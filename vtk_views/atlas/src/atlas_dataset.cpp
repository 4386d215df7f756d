#include "atlas_dataset.h"

#include <cmath>
#include <memory>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>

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
constexpr const char* kBlock = "atlas_block";
constexpr const char* kBase = "base_configuration";
constexpr const char* kColumns = "value_columns";
constexpr const char* kColumnUnits = "value_units";
constexpr const char* kProblemKey = "problem_key";
constexpr const char* kProblem = "problem";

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

/// Calls `row(first, count)` for each x-row of `extent` in block `block`, in point order.
template <typename Row>
void forEachRow(const AtlasGrid& grid, const Extent& e, std::int64_t block, Row&& row) {
  const auto outer = blockIndices(grid, block);
  for (int z = e[4]; z <= e[5]; ++z)
    for (int y = e[2]; y <= e[3]; ++y)
      row(grid.cellAt({e[0], y, z, outer[0], outer[1], outer[2]}),
          static_cast<std::int64_t>(e[1] - e[0] + 1));
}

} // namespace

Extent wholeExtent(const AtlasGrid& grid) {
  const auto d = grid.dimensions();
  return {0, d[0] - 1, 0, d[1] - 1, 0, d[2] - 1};
}

std::int64_t blockCount(const AtlasGrid& grid) {
  const auto d = grid.dimensions();
  return std::int64_t(d[3]) * d[4] * d[5];
}

std::array<int, 3> blockIndices(const AtlasGrid& grid, std::int64_t block) {
  const auto d = grid.dimensions();
  return {static_cast<int>(block % d[3]), static_cast<int>(block / d[3] % d[4]),
          static_cast<int>(block / (std::int64_t(d[3]) * d[4]))};
}

VtiImage atlasImage(const AtlasGrid& grid, const AtlasCellStore& store, const Extent& extent,
                    std::int64_t block, bool withTexts) {
  VtiImage image;
  image.extent = extent;
  image.origin = {0.0, 0.0, 0.0};
  image.spacing = {1.0, 1.0, 1.0};
  const auto& axes = grid.axes();
  for (std::size_t a = 0; a < axes.size() && a < 3; ++a) {
    image.origin[a] = axes[a].minimum;
    image.spacing[a] = axes[a].step();
  }
  const auto columns = atlasValueColumns();
  const std::int64_t points = pointCount(extent);
  // One reader for every array (the file writes them one after another): each pass over the
  // cells finds the chunks the first pass kept.
  const auto reader = std::make_shared<AtlasCellReader>(store);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    VtiArray array;
    array.type =
        c < static_cast<std::size_t>(kFirstMetricColumn) ? VtiType::UInt8 : VtiType::Float64;
    array.name = columns[c].name;
    array.tuples = points;
    array.produce = [&grid, reader, extent, block, c](VtiSink& sink) {
      std::vector<double> row(static_cast<std::size_t>(extent[1] - extent[0] + 1));
      forEachRow(grid, extent, block, [&](std::int64_t first, std::int64_t count) {
        reader->column(c, first, count, row.data());
        sink.numbers(row);
      });
    };
    image.pointData.push_back(std::move(array));
  }

  auto& field = image.fieldData;
  field.push_back(fieldNumbers(VtiType::Int32, kFormat, {double(kFormatVersion)}));
  field.push_back(fieldStrings(kVersionField, {std::string(gaitscope::params::kVersion)}));
  std::vector<std::string> keys, units;
  std::vector<double> minimum, maximum, count, integer;
  for (const SweepAxis& axis : axes) {
    keys.push_back(axis.key);
    units.push_back(axis.unit);
    minimum.push_back(axis.minimum);
    maximum.push_back(axis.maximum);
    count.push_back(axis.count);
    integer.push_back(axis.integer ? 1 : 0);
  }
  field.push_back(fieldStrings(kKeys, keys));
  field.push_back(fieldStrings(kUnits, units));
  field.push_back(fieldNumbers(VtiType::Float64, kMinimum, minimum));
  field.push_back(fieldNumbers(VtiType::Float64, kMaximum, maximum));
  field.push_back(fieldNumbers(VtiType::Int32, kCount, count));
  field.push_back(fieldNumbers(VtiType::Int32, kInteger, integer));
  if (axes.size() > static_cast<std::size_t>(kMaxImageAxes)) {
    const auto outer = blockIndices(grid, block);
    field.push_back(fieldNumbers(VtiType::Int32, kBlock,
                                 {double(outer[0]), double(outer[1]), double(outer[2])}));
  }
  field.push_back(fieldStrings(kBase, configurationLines(grid.base())));
  std::vector<std::string> names, columnUnits;
  for (const AtlasColumn& column : columns) {
    names.push_back(column.name);
    columnUnits.push_back(column.unit);
  }
  field.push_back(fieldStrings(kColumns, names));
  field.push_back(fieldStrings(kColumnUnits, columnUnits));
  if (withTexts)
    for (const bool key : {true, false}) {
      VtiArray array;
      array.type = VtiType::String;
      array.name = key ? kProblemKey : kProblem;
      array.tuples = points;
      array.produce = [&grid, reader, extent, block, key](VtiSink& sink) {
        forEachRow(grid, extent, block, [&](std::int64_t first, std::int64_t count) {
          reader->texts(first, count, [&](const AtlasCellText& text) {
            sink.string(key ? text.problemKey : text.problem);
          });
        });
      };
      field.push_back(std::move(array));
    }
  return image;
}

void atlasFromImage(vtkImageData* image, const std::string& source,
                    std::optional<AtlasTable>& table) {
  vtkFieldData* field = image->GetFieldData();
  vtkDataArray* format = field->GetArray(kFormat);
  if (!format || format->GetNumberOfTuples() != 1)
    invalid(source, std::string("it has no '") + kFormat + "' field array");
  if (format->GetTuple1(0) != kFormatVersion)
    invalid(source, "atlas format " + std::to_string(format->GetTuple1(0)) +
                        " (this gaitscope reads format " + std::to_string(kFormatVersion) + ")");
  vtkStringArray* keys = strings(field, kKeys, source, -1);
  const vtkIdType axesCount = keys->GetNumberOfValues();
  if (axesCount < 1 || axesCount > kMaxSweepAxes)
    invalid(source, "it sweeps " + std::to_string(axesCount) + " keys");
  std::array<int, 3> outer{0, 0, 0};
  if (axesCount > kMaxImageAxes) {
    vtkDataArray* block = numbers(field, kBlock, source, 3);
    for (int i = 0; i < 3; ++i)
      outer[i] = static_cast<int>(block->GetTuple1(i));
  }
  if (!table) {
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
    table.emplace(AtlasTable{AtlasGrid(parametersFromLines(lines), axes), {}, {}, {}});
    vtkStringArray* columnNames = strings(field, kColumns, source, -1);
    vtkStringArray* columnUnits =
        strings(field, kColumnUnits, source, columnNames->GetNumberOfValues());
    for (vtkIdType c = 0; c < columnNames->GetNumberOfValues(); ++c)
      table->columns.push_back({columnNames->GetValue(c), columnUnits->GetValue(c)});
    if (table->columns.size() < static_cast<std::size_t>(kFirstMetricColumn) ||
        table->columns[kFeasibleColumn].name != "feasible" ||
        table->columns[kCompletedColumn].name != "completed" ||
        table->columns[kPassedColumn].name != "passed")
      invalid(source, "its first columns are not feasible, completed, passed");
    table->values.assign(static_cast<std::size_t>(table->grid.cellCount()) * table->columns.size(),
                         std::nan(""));
    table->texts.resize(static_cast<std::size_t>(table->grid.cellCount()));
  }
  const AtlasGrid& grid = table->grid;
  if (static_cast<std::size_t>(axesCount) != grid.axes().size())
    invalid(source, "its blocks sweep different keys");
  const auto dims = grid.dimensions();
  int imageDims[3];
  image->GetDimensions(imageDims);
  if (imageDims[0] != dims[0] || imageDims[1] != dims[1] || imageDims[2] != dims[2])
    invalid(source, "the image's dimensions do not match the swept counts");
  for (int i = 0; i < 3; ++i)
    if (outer[i] < 0 || outer[i] >= dims[3 + i])
      invalid(source, "a block lies outside the swept counts");

  const vtkIdType points = static_cast<vtkIdType>(imageDims[0]) * imageDims[1] * imageDims[2];
  const std::size_t columnCount = table->columns.size();
  const std::int64_t first = grid.cellAt({0, 0, 0, outer[0], outer[1], outer[2]});
  for (std::size_t c = 0; c < columnCount; ++c) {
    const std::string& name = table->columns[c].name;
    vtkDataArray* array = image->GetPointData()->GetArray(name.c_str());
    if (!array || array->GetNumberOfTuples() != points || array->GetNumberOfComponents() != 1)
      invalid(source, "the point array '" + name + "' is missing");
    for (vtkIdType p = 0; p < points; ++p)
      table->values[static_cast<std::size_t>(first + p) * columnCount + c] = array->GetTuple1(p);
  }
  vtkStringArray* problemKeys = strings(field, kProblemKey, source, points);
  vtkStringArray* problems = strings(field, kProblem, source, points);
  for (vtkIdType p = 0; p < points; ++p)
    table->texts[static_cast<std::size_t>(first + p)] = {problemKeys->GetValue(p),
                                                         problems->GetValue(p)};
}

} // namespace gaitscope::views::atlas_detail
