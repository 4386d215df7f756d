// The compressed blocks of a VTK XML file's arrays (vti_blocks.h).
#include "vti_blocks.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "gaitscope/io/output_target.h"

namespace gaitscope::views::atlas_detail {

Deflater::Deflater() {
  if (deflateInit(&stream_, kCompressionLevel) != Z_OK)
    throw io::OutputWriteError("zlib cannot start compressing an atlas array");
}

Deflater::~Deflater() {
  deflateEnd(&stream_);
}

std::span<const unsigned char> Deflater::compress(std::span<const unsigned char> bytes) {
  out_.resize(deflateBound(&stream_, bytes.size()));
  stream_.next_in = const_cast<unsigned char*>(bytes.data());
  stream_.avail_in = static_cast<uInt>(bytes.size());
  stream_.next_out = out_.data();
  stream_.avail_out = static_cast<uInt>(out_.size());
  const int status = deflate(&stream_, Z_FINISH);
  const std::size_t size = out_.size() - stream_.avail_out;
  if (status != Z_STREAM_END || deflateReset(&stream_) != Z_OK)
    throw io::OutputWriteError("zlib failed to compress an atlas array");
  return {out_.data(), size};
}

BlockCompressor::BlockCompressor(VtiType type, Deflater& deflater,
                                 std::function<void(const unsigned char*, std::size_t)> out)
    : type_(type), deflater_(deflater), out_(std::move(out)) {
  block_.reserve(kBlockBytes);
}

void BlockCompressor::numbers(std::span<const double> values) {
  for (double value : values)
    if (!std::isnan(value)) {
      minimum_ = std::min(minimum_, value);
      maximum_ = std::max(maximum_, value);
    }
  if (type_ == VtiType::Float64) {
    add(values.data(), values.size() * sizeof(double));
  } else if (type_ == VtiType::Int32) {
    converted_.resize(values.size() * 4);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const auto word = static_cast<std::int32_t>(values[i]);
      std::memcpy(converted_.data() + 4 * i, &word, 4);
    }
    add(converted_.data(), converted_.size());
  } else {
    converted_.resize(values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
      converted_[i] = static_cast<unsigned char>(values[i]);
    add(converted_.data(), converted_.size());
  }
}

void BlockCompressor::string(std::string_view text) {
  add(text.data(), text.size());
  const char end = '\0';
  add(&end, 1);
}

void BlockCompressor::finish() {
  if (!block_.empty())
    compress();
}

void BlockCompressor::add(const void* bytes, std::size_t size) {
  const auto* at = static_cast<const unsigned char*>(bytes);
  total_ += size;
  while (size > 0) {
    const std::size_t take = std::min(size, kBlockBytes - block_.size());
    block_.insert(block_.end(), at, at + take);
    at += take;
    size -= take;
    if (block_.size() == kBlockBytes)
      compress();
  }
}

void BlockCompressor::compress() {
  const std::span<const unsigned char> compressed = deflater_.compress(block_);
  sizes_.push_back(static_cast<std::uint32_t>(compressed.size()));
  out_(compressed.data(), compressed.size());
  block_.clear();
}

std::vector<std::uint32_t> blockHeader(std::uint64_t bytes,
                                       const std::vector<std::uint32_t>& sizes) {
  const std::uint64_t blocks = (bytes + kBlockBytes - 1) / kBlockBytes;
  std::vector<std::uint32_t> header{static_cast<std::uint32_t>(blocks),
                                    static_cast<std::uint32_t>(kBlockBytes),
                                    static_cast<std::uint32_t>(bytes % kBlockBytes)};
  header.resize(3 + blocks, 0);
  std::copy(sizes.begin(), sizes.end(), header.begin() + 3);
  return header;
}

} // namespace gaitscope::views::atlas_detail
