// VTK XML image files as a stream (vti_stream.h). The layout copies vtkXMLWriter 9.1: the
// header is written with reserved space for each array's range and offset (` NAME=""` and
// 20 spaces; 66 for a piece's extent), the arrays follow in order, then the reserved space
// is overwritten with ` NAME="value"`.
#include "vti_stream.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>

#include <vtkBase64Utilities.h>
#include <vtkNumberToString.h>

#include "gaitscope/io/output_target.h"
#include "vti_blocks.h"

namespace fs = std::filesystem;

namespace gaitscope::views::atlas_detail {
namespace {

constexpr int kReservedNumber = 20; // vtkXMLWriter reserves 20 characters ...
constexpr int kReservedExtent = 66; // ... and 66 for a piece's extent
constexpr std::size_t kWriteBuffer = 1 << 20;

[[noreturn]] void writeFailed(const fs::path& path, int error) {
  throw io::OutputWriteError("cannot write " + path.string() + ": " +
                             (error ? std::strerror(error) : "write error"));
}

const char* typeName(VtiType type) {
  switch (type) {
  case VtiType::UInt8:
    return "UInt8";
  case VtiType::Int32:
    return "Int32";
  case VtiType::Float64:
    return "Float64";
  case VtiType::String:
    return "String";
  }
  return "";
}

std::string rangeText(double value) { // ostream precision 11, as vtkXMLWriter writes ranges
  char text[40];
  std::snprintf(text, sizeof text, "%.11g", value);
  return text;
}

std::string shortestText(double value) { // vtkNumberToString, as the .pvti's ranges
  std::ostringstream text;
  text << vtkNumberToString()(value);
  return text.str();
}

std::string vectorText(const std::array<double, 3>& values) {
  std::ostringstream text;
  vtkNumberToString convert;
  text << convert(values[0]) << " " << convert(values[1]) << " " << convert(values[2]);
  return text.str();
}

std::string extentText(const Extent& e) {
  return std::to_string(e[0]) + " " + std::to_string(e[1]) + " " + std::to_string(e[2]) + " " +
         std::to_string(e[3]) + " " + std::to_string(e[4]) + " " + std::to_string(e[5]);
}

/// A file written front to back through a buffer, with patches of bytes already written.
class OutFile {
public:
  explicit OutFile(const fs::path& path) : path_(path) {
    descriptor_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (descriptor_ < 0)
      writeFailed(path, errno);
    buffer_.reserve(kWriteBuffer);
  }
  ~OutFile() {
    if (descriptor_ >= 0)
      ::close(descriptor_);
  }
  std::uint64_t position() const { return flushed_ + buffer_.size(); }
  void append(const void* bytes, std::size_t size) {
    const auto* at = static_cast<const char*>(bytes);
    if (buffer_.size() + size > kWriteBuffer)
      flush();
    if (size >= kWriteBuffer) {
      writeAt(flushed_, at, size);
      flushed_ += size;
      return;
    }
    buffer_.append(at, size);
  }
  void append(std::string_view text) { append(text.data(), text.size()); }
  void patch(std::uint64_t offset, const void* bytes, std::size_t size) {
    flush();
    writeAt(offset, static_cast<const char*>(bytes), size);
  }
  void close() {
    flush();
    if (::close(descriptor_) != 0) {
      descriptor_ = -1;
      writeFailed(path_, errno);
    }
    descriptor_ = -1;
  }

private:
  void flush() {
    writeAt(flushed_, buffer_.data(), buffer_.size());
    flushed_ += buffer_.size();
    buffer_.clear();
  }
  void writeAt(std::uint64_t offset, const char* bytes, std::size_t size) {
    std::size_t done = 0;
    while (done < size) {
      const ssize_t n =
          ::pwrite(descriptor_, bytes + done, size - done, static_cast<off_t>(offset + done));
      if (n < 0 && errno == EINTR)
        continue;
      if (n <= 0)
        writeFailed(path_, n < 0 ? errno : ENOSPC);
      done += static_cast<std::size_t>(n);
    }
  }
  fs::path path_;
  int descriptor_ = -1;
  std::string buffer_;
  std::uint64_t flushed_ = 0;
};

/// Bytes a produced array has (String arrays: counted by producing it once).
std::uint64_t arrayBytes(const VtiArray& array) {
  switch (array.type) {
  case VtiType::UInt8:
    return static_cast<std::uint64_t>(array.tuples);
  case VtiType::Int32:
    return static_cast<std::uint64_t>(array.tuples) * 4;
  case VtiType::Float64:
    return static_cast<std::uint64_t>(array.tuples) * 8;
  case VtiType::String:
    break;
  }
  struct Counter : VtiSink {
    std::uint64_t bytes = 0;
    void numbers(std::span<const double>) override {}
    void string(std::string_view text) override { bytes += text.size() + 1; }
  } counter;
  array.produce(counter);
  return counter.bytes;
}

/// ` NAME=""` and `width` spaces, remembered for the patch.
struct Reserved {
  std::uint64_t position = 0;
  std::string name;
};

} // namespace

std::int64_t pointCount(const Extent& e) {
  if (e[1] < e[0] || e[3] < e[2] || e[5] < e[4])
    return 0;
  return std::int64_t(e[1] - e[0] + 1) * (e[3] - e[2] + 1) * (e[5] - e[4] + 1);
}

VtiArray fieldNumbers(VtiType type, std::string name, std::vector<double> values) {
  VtiArray array;
  array.type = type;
  array.name = std::move(name);
  array.tuples = static_cast<std::int64_t>(values.size());
  array.produce = [values = std::move(values)](VtiSink& sink) { sink.numbers(values); };
  return array;
}

VtiArray fieldStrings(std::string name, std::vector<std::string> values) {
  VtiArray array;
  array.type = VtiType::String;
  array.name = std::move(name);
  array.tuples = static_cast<std::int64_t>(values.size());
  array.produce = [values = std::move(values)](VtiSink& sink) {
    for (const std::string& value : values)
      sink.string(value);
  };
  return array;
}

void writeVti(const fs::path& path, const VtiImage& image) {
  OutFile file(path);
  std::vector<Reserved> reserved;
  const auto reserve = [&](const std::string& name, int width) {
    reserved.push_back({file.position(), name});
    file.append(" " + name + "=\"\"" + std::string(static_cast<std::size_t>(width), ' '));
  };
  file.append("<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\" "
              "header_type=\"UInt32\" compressor=\"vtkZLibDataCompressor\">\n");
  file.append("  <ImageData WholeExtent=\"" + extentText(image.extent) + "\" Origin=\"" +
              vectorText(image.origin) + "\" Spacing=\"" + vectorText(image.spacing) +
              "\" Direction=\"1 0 0 0 1 0 0 0 1\">\n");
  // Per array: the index of its first reserved attribute (RangeMin, RangeMax, offset or
  // just offset).
  std::vector<std::size_t> firstReserved;
  const auto arrayElement = [&](const VtiArray& array, bool field, const char* indent) {
    const bool numeric = array.type != VtiType::String;
    file.append(std::string(indent) + (numeric ? "<DataArray" : "<Array") + " type=\"" +
                typeName(array.type) + "\" Name=\"" + array.name + "\"");
    if (field)
      file.append(" NumberOfTuples=\"" + std::to_string(array.tuples) + "\"");
    file.append(" format=\"appended\"");
    firstReserved.push_back(reserved.size());
    if (numeric) {
      reserve("RangeMin", kReservedNumber);
      reserve("RangeMax", kReservedNumber);
    }
    reserve("offset", kReservedNumber);
    file.append("/>\n");
  };
  if (!image.fieldData.empty()) {
    file.append("    <FieldData>\n");
    for (const VtiArray& array : image.fieldData)
      arrayElement(array, true, "      ");
    file.append("    </FieldData>\n");
  }
  file.append("    <Piece");
  const std::size_t extentSlot = reserved.size();
  reserve("Extent", kReservedExtent);
  file.append(">\n      <PointData>\n");
  for (const VtiArray& array : image.pointData)
    arrayElement(array, false, "        ");
  file.append("      </PointData>\n      <CellData>\n      </CellData>\n    </Piece>\n"
              "  </ImageData>\n  <AppendedData encoding=\"raw\">\n   _");
  const std::uint64_t appended = file.position();

  struct Written {
    std::uint64_t offset;
    double minimum, maximum;
  };
  std::vector<Written> written;
  Deflater deflater;
  const auto writeArray = [&](const VtiArray& array) {
    const std::uint64_t bytes = arrayBytes(array);
    const std::uint64_t start = file.position();
    const std::vector<std::uint32_t> placeholder = blockHeader(bytes, {});
    file.append(placeholder.data(), placeholder.size() * 4);
    BlockCompressor compressor(
        array.type, deflater,
        [&](const unsigned char* data, std::size_t size) { file.append(data, size); });
    array.produce(compressor);
    compressor.finish();
    if (compressor.bytes() != bytes)
      throw io::OutputWriteError("cannot write " + path.string() + ": the array " + array.name +
                                 " changed while it was written");
    const std::vector<std::uint32_t> header = blockHeader(bytes, compressor.compressedSizes());
    file.patch(start, header.data(), header.size() * 4);
    written.push_back({start - appended, compressor.minimum(), compressor.maximum()});
  };
  for (const VtiArray& array : image.fieldData)
    writeArray(array);
  for (const VtiArray& array : image.pointData)
    writeArray(array);
  file.append("\n  </AppendedData>\n</VTKFile>\n");

  const auto fill = [&](const Reserved& slot, const std::string& value) {
    const std::string text = " " + slot.name + "=\"" + value + "\"";
    file.patch(slot.position, text.data(), text.size());
  };
  std::size_t index = 0;
  const auto fillArray = [&](const VtiArray& array) {
    std::size_t slot = firstReserved[index];
    const Written& w = written[index++];
    if (array.type != VtiType::String) {
      fill(reserved[slot++], rangeText(w.minimum));
      fill(reserved[slot++], rangeText(w.maximum));
    }
    fill(reserved[slot], std::to_string(w.offset));
  };
  for (const VtiArray& array : image.fieldData)
    fillArray(array);
  fill(reserved[extentSlot], extentText(image.extent));
  for (const VtiArray& array : image.pointData)
    fillArray(array);
  file.close();
}

void writePvti(const fs::path& path, const Extent& whole, const VtiImage& layout,
               const std::vector<PvtiPiece>& pieces) {
  OutFile file(path);
  file.append("<VTKFile type=\"PImageData\" version=\"0.1\" byte_order=\"LittleEndian\" "
              "header_type=\"UInt32\" compressor=\"vtkZLibDataCompressor\">\n");
  file.append("  <PImageData WholeExtent=\"" + extentText(whole) + "\" GhostLevel=\"0\" Origin=\"" +
              vectorText(layout.origin) + "\" Spacing=\"" + vectorText(layout.spacing) + "\">\n");
  const auto base64 = [](const std::vector<unsigned char>& bytes) {
    std::string text(bytes.size() * 4 / 3 + 8, '\0');
    const auto size = vtkBase64Utilities::Encode(bytes.data(), bytes.size(),
                                                 reinterpret_cast<unsigned char*>(text.data()), 0);
    text.resize(size);
    return text;
  };
  if (!layout.fieldData.empty()) {
    file.append("    <FieldData>\n");
    Deflater deflater;
    for (const VtiArray& array : layout.fieldData) {
      std::vector<unsigned char> compressed;
      BlockCompressor compressor(array.type, deflater,
                                 [&](const unsigned char* data, std::size_t size) {
                                   compressed.insert(compressed.end(), data, data + size);
                                 });
      array.produce(compressor);
      compressor.finish();
      const auto header = blockHeader(compressor.bytes(), compressor.compressedSizes());
      std::vector<unsigned char> headerBytes(header.size() * 4);
      std::memcpy(headerBytes.data(), header.data(), headerBytes.size());
      const bool numeric = array.type != VtiType::String;
      file.append(std::string("      <") + (numeric ? "DataArray" : "Array") + " type=\"" +
                  typeName(array.type) + "\" Name=\"" + array.name + "\" NumberOfTuples=\"" +
                  std::to_string(array.tuples) + "\" format=\"binary\"");
      if (numeric)
        file.append(" RangeMin=\"" + shortestText(compressor.minimum()) + "\" RangeMax=\"" +
                    shortestText(compressor.maximum()) + "\"");
      file.append(">\n        " + base64(headerBytes) + base64(compressed) + "\n      </" +
                  (numeric ? "DataArray" : "Array") + ">\n");
    }
    file.append("    </FieldData>\n");
  }
  file.append("    <PPointData>\n");
  for (const VtiArray& array : layout.pointData)
    file.append(std::string("      <PDataArray type=\"") + typeName(array.type) + "\" Name=\"" +
                array.name + "\"/>\n");
  file.append("    </PPointData>\n");
  for (const PvtiPiece& piece : pieces)
    file.append("    <Piece Extent=\"" + extentText(piece.extent) + "\" Source=\"" + piece.source +
                "\"/>\n");
  file.append("  </PImageData>\n</VTKFile>\n");
  file.close();
}

} // namespace gaitscope::views::atlas_detail
