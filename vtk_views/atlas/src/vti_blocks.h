#pragma once
// The compressed blocks of a VTK XML file's appended arrays, as vtkXMLWriter writes them:
// 32 KiB blocks, each one zlib stream, and the UInt32 block header (vti_stream.cpp).

#include <cstdint>
#include <functional>
#include <span>
#include <string_view>
#include <vector>

#include <vtk_zlib.h>

#include "vti_stream.h"

namespace gaitscope::views::atlas_detail {

constexpr std::size_t kBlockBytes = 32768; ///< vtkXMLWriter's block size
constexpr int kCompressionLevel = 1;       ///< zlib level 1: see docs/performance.md
constexpr double kEmptyRangeMin = 1e299;   ///< VTK's range of an array without numbers

/// zlib's deflate, kept for every block of a file: the bytes of compress2 (what
/// vtkZLibDataCompressor calls for each block) without its allocation of zlib's state per
/// block, whose heap growing and shrinking cost more than the compression.
class Deflater {
public:
  Deflater(); ///< throws io::OutputWriteError
  ~Deflater();
  Deflater(const Deflater&) = delete;
  Deflater& operator=(const Deflater&) = delete;
  /// `bytes` as one zlib stream (compress2's output), in a buffer valid until the next call.
  /// Throws io::OutputWriteError.
  std::span<const unsigned char> compress(std::span<const unsigned char> bytes);

private:
  z_stream stream_{};
  std::vector<unsigned char> out_;
};

/// Cuts an array's bytes into blocks, compresses each and hands it on; tracks the range.
class BlockCompressor : public VtiSink {
public:
  BlockCompressor(VtiType type, Deflater& deflater,
                  std::function<void(const unsigned char*, std::size_t)> out);
  void numbers(std::span<const double> values) override;
  void string(std::string_view text) override;
  /// Compresses what is left: call once, after the last value.
  void finish();
  const std::vector<std::uint32_t>& compressedSizes() const { return sizes_; }
  std::uint64_t bytes() const { return total_; }
  double minimum() const { return minimum_; }
  double maximum() const { return maximum_; }

private:
  void add(const void* bytes, std::size_t size);
  void compress();
  VtiType type_;
  Deflater& deflater_;
  std::function<void(const unsigned char*, std::size_t)> out_;
  std::vector<unsigned char> block_;
  std::vector<unsigned char> converted_; ///< UInt8 and Int32 values of one numbers() call
  std::vector<std::uint32_t> sizes_;
  std::uint64_t total_ = 0;
  double minimum_ = kEmptyRangeMin, maximum_ = -kEmptyRangeMin;
};

/// The UInt32 header of an array of `bytes` bytes compressed into blocks of `sizes`
/// (zeros for the sizes not known yet).
std::vector<std::uint32_t> blockHeader(std::uint64_t bytes,
                                       const std::vector<std::uint32_t>& sizes);

} // namespace gaitscope::views::atlas_detail
