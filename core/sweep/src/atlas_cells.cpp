// The atlas's record files: one checksummed record per finished chunk, written and scanned
// (atlas_cells.h; read back by atlas_cell_store.cpp).
#include "gaitscope/sweep/atlas_cells.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>

#include "atlas_records.h"

namespace fs = std::filesystem;

namespace gaitscope::sweep {

using namespace atlas_records;

namespace {

/// run<S>-rank<R>.cells → S, or 0 for other names.
int runOf(const std::string& name) {
  if (!name.starts_with("run") || !name.ends_with(kRecordSuffix))
    return 0;
  int run = 0;
  const char* begin = name.data() + 3;
  const auto [end, error] = std::from_chars(begin, name.data() + name.size(), run);
  return error == std::errc() && end != begin && *end == '-' ? run : 0;
}

/// Reads a file front to back through a buffer.
class SequentialReader {
public:
  explicit SequentialReader(const fs::path& path) : path_(path) {
    descriptor_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (descriptor_ < 0)
      failed("cannot read", path, errno);
  }
  ~SequentialReader() { ::close(descriptor_); }
  /// Appends exactly `size` bytes to `out`, or returns false at the end of the file.
  bool read(std::size_t size, std::vector<unsigned char>& out) {
    const std::size_t start = out.size();
    out.resize(start + size);
    std::size_t got = 0;
    while (got < size) {
      const ssize_t n = ::read(descriptor_, out.data() + start + got, size - got);
      if (n < 0 && errno == EINTR)
        continue;
      if (n < 0)
        failed("cannot read", path_, errno);
      if (n == 0)
        return false;
      got += static_cast<std::size_t>(n);
    }
    return true;
  }

private:
  fs::path path_;
  int descriptor_ = -1;
};

} // namespace

AtlasChunking chunkingFor(std::int64_t cells) {
  AtlasChunking chunking;
  chunking.cells = cells;
  chunking.chunkCells = std::clamp<std::int64_t>((cells + 4095) / 4096, 16, 4096);
  return chunking;
}

CellRecordWriter::CellRecordWriter(fs::path path) : path_(std::move(path)) {
  descriptor_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (descriptor_ < 0)
    failed("cannot create", path_, errno);
}

CellRecordWriter::~CellRecordWriter() {
  if (descriptor_ >= 0)
    ::close(descriptor_);
}

std::uint64_t CellRecordWriter::append(std::int64_t chunk, std::span<const double> values,
                                       std::span<const AtlasCellText> texts) {
  RecordHeader header;
  header.chunk = static_cast<std::uint64_t>(chunk);
  header.cells = static_cast<std::uint32_t>(texts.size());
  header.columns = static_cast<std::uint32_t>(texts.empty() ? 0 : values.size() / texts.size());
  std::string textBytes;
  for (const AtlasCellText& text : texts) {
    textBytes.append(text.problemKey).push_back('\0');
    textBytes.append(text.problem).push_back('\0');
  }
  header.textBytes = textBytes.size();
  std::vector<unsigned char> record(kHeaderBytes + values.size_bytes() + textBytes.size() + 8);
  unsigned char* at = record.data();
  std::memcpy(at, &header, kHeaderBytes);
  std::memcpy(at + kHeaderBytes, values.data(), values.size_bytes());
  std::memcpy(at + kHeaderBytes + values.size_bytes(), textBytes.data(), textBytes.size());
  const std::uint64_t checksum = fnv1a(at, record.size() - 8);
  std::memcpy(at + record.size() - 8, &checksum, 8);

  std::lock_guard lock(mutex_);
  const std::uint64_t offset = end_;
  std::size_t written = 0;
  while (written < record.size()) {
    const ssize_t n = ::pwrite(descriptor_, record.data() + written, record.size() - written,
                               static_cast<off_t>(offset + written));
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      failed("cannot write", path_, n < 0 ? errno : ENOSPC);
    written += static_cast<std::size_t>(n);
  }
  end_ += record.size();
  return offset;
}

CellScan scanCellRecords(const fs::path& folder, const AtlasChunking& chunking) {
  CellScan scan;
  scan.locations.assign(static_cast<std::size_t>(chunking.chunks()), ChunkLocation{});
  std::error_code error;
  if (!fs::is_directory(folder, error))
    return scan;
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder, error))
    if (entry.path().extension() == kRecordSuffix)
      names.push_back(entry.path().filename().string());
  if (error)
    failed("cannot list", folder, error.value());
  std::sort(names.begin(), names.end());
  const std::size_t columns = atlasValueColumns().size();
  std::vector<unsigned char> bytes;
  for (const std::string& name : names) {
    scan.lastRun = std::max(scan.lastRun, runOf(name));
    const auto file = static_cast<std::uint32_t>(scan.files.size());
    scan.files.push_back(name);
    SequentialReader reader(folder / name);
    std::uint64_t offset = 0;
    for (;;) {
      bytes.clear();
      if (!reader.read(kHeaderBytes, bytes))
        break;
      RecordHeader header;
      std::memcpy(&header, bytes.data(), kHeaderBytes);
      const auto chunk = static_cast<std::int64_t>(header.chunk);
      if (header.magic != kMagic || header.version != kRecordVersion ||
          header.chunk >= scan.locations.size() || header.columns != columns ||
          header.cells != static_cast<std::uint64_t>(chunking.count(chunk)) ||
          header.textBytes > kMaxTextBytes)
        break;
      const std::size_t rest =
          std::size_t(header.cells) * columns * sizeof(double) + header.textBytes + 8;
      if (!reader.read(rest, bytes))
        break;
      std::uint64_t checksum = 0;
      std::memcpy(&checksum, bytes.data() + bytes.size() - 8, 8);
      if (checksum != fnv1a(bytes.data(), bytes.size() - 8))
        break;
      ChunkLocation& location = scan.locations[header.chunk];
      if (!location.present())
        location = {file, offset};
      offset += bytes.size();
    }
  }
  return scan;
}

} // namespace gaitscope::sweep
