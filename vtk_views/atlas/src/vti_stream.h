#pragma once
// VTK XML image files written as a stream, byte for byte what vtkXMLImageDataWriter writes
// (appended raw binary, zlib, UInt32 headers, 32 KiB blocks) and vtkXMLPImageDataWriter's
// summary (.pvti), without holding the arrays: each array's values are produced in order
// by a callback, compressed a block at a time, and the ranges and offsets VTK writes in the
// XML header are filled in at the end, as VTK itself does. tests/atlas checks the bytes
// against VTK's writers.

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gaitscope::views::atlas_detail {

/// A box of grid points: {x0, x1, y0, y1, z0, z1}, inclusive.
using Extent = std::array<int, 6>;

std::int64_t pointCount(const Extent& extent);

enum class VtiType { UInt8, Int32, Float64, String };

/// Receives an array's values in order.
class VtiSink {
public:
  virtual ~VtiSink() = default;
  virtual void numbers(std::span<const double> values) = 0; ///< UInt8, Int32, Float64 arrays
  virtual void string(std::string_view text) = 0;           ///< String arrays: one value
};

/// One array: field data (with NumberOfTuples) or point data; `produce` gives its values.
struct VtiArray {
  VtiType type = VtiType::Float64;
  std::string name;
  std::int64_t tuples = 0;
  std::function<void(VtiSink&)> produce;
};

/// A small field array of numbers or strings, produced from memory.
VtiArray fieldNumbers(VtiType type, std::string name, std::vector<double> values);
VtiArray fieldStrings(std::string name, std::vector<std::string> values);

struct VtiImage {
  Extent extent{};                  ///< the piece's extent (also written as WholeExtent)
  std::array<double, 3> origin{};   ///< written as VTK writes doubles (shortest form)
  std::array<double, 3> spacing{};
  std::vector<VtiArray> fieldData;  ///< in file order
  std::vector<VtiArray> pointData;  ///< in file order, one value per point (x fastest)
};

/// Writes `image` as a .vti. Throws io::OutputWriteError naming `path`.
void writeVti(const std::filesystem::path& path, const VtiImage& image);

/// The .pvti summary of pieces written with writeVti: the field data inline (binary),
/// the point arrays' names and types, the pieces with their files (relative to `path`).
struct PvtiPiece {
  Extent extent{};
  std::string source;
};
void writePvti(const std::filesystem::path& path, const Extent& whole, const VtiImage& layout,
               const std::vector<PvtiPiece>& pieces);

} // namespace gaitscope::views::atlas_detail
