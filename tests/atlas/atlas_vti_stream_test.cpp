// The streamed VTK image files (vti_stream.h) against VTK's own writers, byte for byte:
// numbers with NaN, infinities and empty ranges, arrays of exactly one block and of many,
// string arrays longer than a block with strings across block boundaries, large extents.
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPImageDataWriter.h>

#include "atlas_test_support.h"
#include "vti_stream.h"

using namespace gaitscope::views::atlas_detail;
namespace fs = std::filesystem;

namespace {

struct Column {
  VtiType type;
  std::string name;
  std::vector<double> numbers;
  std::vector<std::string> strings;
};

struct Case {
  Extent extent;
  std::array<double, 3> origin, spacing;
  std::vector<Column> field, points;
};

std::string bytesOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

vtkSmartPointer<vtkAbstractArray> vtkArrayOf(const Column& c) {
  vtkSmartPointer<vtkAbstractArray> array;
  if (c.type == VtiType::String) {
    auto strings = vtkSmartPointer<vtkStringArray>::New();
    strings->SetNumberOfValues(static_cast<vtkIdType>(c.strings.size()));
    for (std::size_t i = 0; i < c.strings.size(); ++i)
      strings->SetValue(static_cast<vtkIdType>(i), c.strings[i]);
    array = strings;
  } else {
    vtkSmartPointer<vtkDataArray> numbers;
    if (c.type == VtiType::UInt8)
      numbers = vtkSmartPointer<vtkUnsignedCharArray>::New();
    else if (c.type == VtiType::Int32)
      numbers = vtkSmartPointer<vtkIntArray>::New();
    else
      numbers = vtkSmartPointer<vtkDoubleArray>::New();
    numbers->SetNumberOfTuples(static_cast<vtkIdType>(c.numbers.size()));
    for (std::size_t i = 0; i < c.numbers.size(); ++i)
      numbers->SetTuple1(static_cast<vtkIdType>(i), c.numbers[i]);
    array = numbers;
  }
  array->SetName(c.name.c_str());
  return array;
}

vtkSmartPointer<vtkImageData> vtkImageOf(const Case& c) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  Extent extent = c.extent;
  image->SetExtent(extent.data());
  image->SetOrigin(c.origin.data());
  image->SetSpacing(c.spacing.data());
  for (const Column& column : c.field)
    image->GetFieldData()->AddArray(vtkArrayOf(column));
  for (const Column& column : c.points)
    image->GetPointData()->AddArray(vtkArrayOf(column));
  return image;
}

VtiArray streamed(const Column& c, bool field) {
  if (field && c.type == VtiType::String)
    return fieldStrings(c.name, c.strings);
  if (field)
    return fieldNumbers(c.type, c.name, c.numbers);
  VtiArray array;
  array.type = c.type;
  array.name = c.name;
  array.tuples = static_cast<std::int64_t>(c.numbers.size());
  array.produce = [&c](VtiSink& sink) { // in uneven slices, as rows of a piece come
    for (std::size_t at = 0; at < c.numbers.size(); at += 7)
      sink.numbers(std::span<const double>(c.numbers).subspan(
          at, std::min<std::size_t>(7, c.numbers.size() - at)));
  };
  return array;
}

VtiImage streamedImage(const Case& c) {
  VtiImage image;
  image.extent = c.extent;
  image.origin = c.origin;
  image.spacing = c.spacing;
  for (const Column& column : c.field)
    image.fieldData.push_back(streamed(column, true));
  for (const Column& column : c.points)
    image.pointData.push_back(streamed(column, false));
  return image;
}

Case makeCase(const Extent& extent, std::uint32_t seed, bool longStrings) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1e3, 1e3);
  const auto points = static_cast<std::size_t>(pointCount(extent));
  Case c{extent, {0.4, 20.123456789012345, -60}, {0.1, 6.666666666666667, 1e-7}, {}, {}};
  c.field.push_back({VtiType::Int32, "format", {1}, {}});
  c.field.push_back({VtiType::String, "version", {}, {"0.1.0"}});
  c.field.push_back({VtiType::Float64, "minimum", {0.4, 20.123456789012345, -1e-300}, {}});
  std::vector<std::string> texts;
  for (std::size_t i = 0; i < points; ++i)
    texts.push_back(longStrings && i % 3 == 0 ? std::string(1 + random() % 900, 'a' + i % 26)
                                              : (i % 2 ? "" : "step_length"));
  c.field.push_back({VtiType::String, "problem", {}, texts});
  std::vector<double> flags, metric, sparse, empty(points, std::nan("")), infinite;
  for (std::size_t i = 0; i < points; ++i) {
    flags.push_back(random() % 2);
    metric.push_back(uniform(random));
    sparse.push_back(i % 5 ? std::nan("") : uniform(random) * 1e-9);
    infinite.push_back(i == points / 2 ? std::numeric_limits<double>::infinity() : 1.0 / (i + 1));
  }
  c.points.push_back({VtiType::UInt8, "feasible", flags, {}});
  c.points.push_back({VtiType::Float64, "metric", metric, {}});
  c.points.push_back({VtiType::Float64, "sparse", sparse, {}});
  c.points.push_back({VtiType::Float64, "none", empty, {}});
  c.points.push_back({VtiType::Float64, "with_inf", infinite, {}});
  return c;
}

class AtlasVtiStream : public ::testing::Test {
protected:
  void SetUp() override { folder_ = gaitscope::atlastest::makeScratchFolder("vti"); }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(folder_, ignored);
  }
  fs::path folder_;
};

} // namespace

TEST_F(AtlasVtiStream, ImageFilesAreByteForByteWhatVtksWriterWrites) {
  const Case cases[] = {
      makeCase({0, 2, 0, 1, 0, 0}, 1, false),
      makeCase({0, 4095, 0, 0, 0, 0}, 2, false),    // a Float64 array of exactly one block
      makeCase({0, 99, 0, 99, 0, 2}, 3, true),      // many blocks, strings across blocks
      makeCase({1, 250, 1000, 1001, 7, 9}, 4, true), // an extent that is a piece of a larger one
  };
  int index = 0;
  for (const Case& c : cases) {
    const fs::path vtk = folder_ / ("vtk" + std::to_string(index) + ".vti");
    const fs::path ours = folder_ / ("ours" + std::to_string(index) + ".vti");
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(vtkImageOf(c));
    writer->SetFileName(vtk.c_str());
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    writer->SetCompressionLevel(1);
    ASSERT_EQ(writer->Write(), 1);
    writeVti(ours, streamedImage(c));
    const std::string expected = bytesOf(vtk), actual = bytesOf(ours);
    EXPECT_GT(expected.size(), 1000u);
    EXPECT_TRUE(expected == actual) << "case " << index << ": " << expected.size() << " vs "
                                    << actual.size() << " bytes";
    ++index;
  }
}

TEST_F(AtlasVtiStream, TheParallelSummaryIsByteForByteWhatVtksWriterWrites) {
  Case c = makeCase({0, 9, 0, 4, 0, 0}, 5, false);
  c.field.erase(c.field.begin() + 3); // the summary holds no per-cell texts in the atlas
  vtkNew<vtkXMLPImageDataWriter> writer;
  writer->SetInputData(vtkImageOf(c));
  writer->SetFileName((folder_ / "vtk.pvti").c_str());
  writer->SetNumberOfPieces(1);
  writer->SetStartPiece(0);
  writer->SetEndPiece(0);
  writer->SetUseSubdirectory(true);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  writer->SetCompressionLevel(1);
  ASSERT_EQ(writer->Write(), 1);
  writePvti(folder_ / "ours.pvti", c.extent, streamedImage(c), {{c.extent, "vtk/vtk_0.vti"}});
  EXPECT_EQ(bytesOf(folder_ / "vtk.pvti"), bytesOf(folder_ / "ours.pvti"));
}
