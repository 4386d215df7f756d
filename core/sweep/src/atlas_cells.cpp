// The atlas's record files: one checksummed record per finished chunk (atlas_cells.h).
#include "gaitscope/sweep/atlas_cells.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>

namespace fs = std::filesystem;

namespace gaitscope::sweep {
namespace {

// Record layout, little-endian (the machines MPI runs on): the header, the values
// column-major, the texts (per cell: problem key, NUL, problem, NUL), then the FNV-1a
// checksum of everything before it.
constexpr std::uint32_t kMagic = 0x4b434753; // "GSCK"
constexpr std::uint32_t kRecordVersion = 1;
constexpr std::size_t kHeaderBytes = 32;
constexpr std::uint64_t kMaxTextBytes = std::uint64_t(1) << 34; // sanity bound of a record
constexpr const char* kRecordSuffix = ".cells";

struct RecordHeader {
  std::uint32_t magic = kMagic, version = kRecordVersion;
  std::uint64_t chunk = 0;
  std::uint32_t cells = 0, columns = 0;
  std::uint64_t textBytes = 0;
};
static_assert(sizeof(RecordHeader) == kHeaderBytes);

std::uint64_t fnv1a(const unsigned char* bytes, std::size_t size,
                    std::uint64_t hash = 1469598103934665603ull) {
  for (std::size_t i = 0; i < size; ++i)
    hash = (hash ^ bytes[i]) * 1099511628211ull;
  return hash;
}

[[noreturn]] void failed(const std::string& what, const fs::path& path, int error) {
  throw AtlasWriteError(what + " " + path.string() + ": " +
                        (error ? std::strerror(error) : "unexpected end of file"));
}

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

AtlasCellStore::AtlasCellStore(fs::path folder, AtlasChunking chunking,
                               std::vector<std::string> files,
                               std::vector<ChunkLocation> locations)
    : folder_(std::move(folder)), chunking_(chunking), files_(std::move(files)),
      locations_(std::move(locations)) {
  for (const std::string& name : files_) {
    const int descriptor = ::open((folder_ / name).c_str(), O_RDONLY | O_CLOEXEC);
    if (descriptor < 0)
      failed("cannot read", folder_ / name, errno);
    descriptors_.push_back(descriptor);
  }
}

AtlasCellStore::~AtlasCellStore() {
  for (int descriptor : descriptors_)
    ::close(descriptor);
}

AtlasCellStore::AtlasCellStore(AtlasCellStore&& other) noexcept
    : folder_(std::move(other.folder_)), chunking_(other.chunking_),
      files_(std::move(other.files_)), locations_(std::move(other.locations_)),
      descriptors_(std::move(other.descriptors_)) {
  other.descriptors_.clear();
}

AtlasCellStore& AtlasCellStore::operator=(AtlasCellStore&& other) noexcept {
  std::swap(folder_, other.folder_);
  std::swap(chunking_, other.chunking_);
  std::swap(files_, other.files_);
  std::swap(locations_, other.locations_);
  std::swap(descriptors_, other.descriptors_);
  return *this;
}

std::int64_t AtlasCellStore::cellsPresent() const {
  std::int64_t cells = 0;
  for (std::size_t chunk = 0; chunk < locations_.size(); ++chunk)
    if (locations_[chunk].present())
      cells += chunking_.count(static_cast<std::int64_t>(chunk));
  return cells;
}

void AtlasCellStore::read(std::uint32_t file, std::uint64_t offset, void* into,
                          std::size_t size) const {
  auto* bytes = static_cast<unsigned char*>(into);
  std::size_t got = 0;
  while (got < size) {
    const ssize_t n =
        ::pread(descriptors_.at(file), bytes + got, size - got, static_cast<off_t>(offset + got));
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      failed("cannot read", folder_ / files_.at(file), n < 0 ? errno : 0);
    got += static_cast<std::size_t>(n);
  }
}

struct AtlasCellReader::Header {
  RecordHeader record;
  ChunkLocation location;
};

AtlasCellReader::AtlasCellReader(const AtlasCellStore& store)
    : store_(store), columns_(atlasValueColumns().size()), header_(std::make_unique<Header>()),
      cellValues_(columns_) {}

AtlasCellReader::~AtlasCellReader() = default;

const AtlasCellReader::Header& AtlasCellReader::header(std::int64_t chunk) {
  if (headerChunk_ != chunk) {
    const ChunkLocation location = store_.locations().at(static_cast<std::size_t>(chunk));
    if (!location.present())
      throw AtlasWriteError("the atlas's cells of chunk " + std::to_string(chunk) +
                            " are missing from " + store_.folder().string());
    header_->location = location;
    store_.read(location.file, location.offset, &header_->record, kHeaderBytes);
    headerChunk_ = chunk;
  }
  return *header_;
}

void AtlasCellReader::column(std::size_t column, std::int64_t first, std::int64_t count,
                             double* out) {
  const AtlasChunking& chunking = store_.chunking();
  while (count > 0) {
    const std::int64_t chunk = chunking.chunkOf(first);
    const std::int64_t cells = chunking.count(chunk);
    if (columnChunk_ != chunk || columnIndex_ != column) {
      // The values' place follows from the chunking: no need to read the header.
      const ChunkLocation location = store_.locations().at(static_cast<std::size_t>(chunk));
      if (!location.present())
        throw AtlasWriteError("the atlas's cells of chunk " + std::to_string(chunk) +
                              " are missing from " + store_.folder().string());
      columnValues_.resize(static_cast<std::size_t>(cells));
      store_.read(location.file,
                  location.offset + kHeaderBytes + column * cells * sizeof(double),
                  columnValues_.data(), columnValues_.size() * sizeof(double));
      columnChunk_ = chunk;
      columnIndex_ = column;
    }
    const std::int64_t at = first - chunking.first(chunk);
    const std::int64_t take = std::min(count, cells - at);
    std::copy_n(columnValues_.data() + at, take, out);
    out += take;
    first += take;
    count -= take;
  }
}

void AtlasCellReader::loadTexts(std::int64_t chunk) {
  if (textChunk_ == chunk)
    return;
  const Header& h = header(chunk);
  const std::int64_t cells = store_.chunking().count(chunk);
  const std::size_t valueCount = static_cast<std::size_t>(cells) * columns_;
  std::vector<char> texts(h.record.textBytes);
  store_.read(h.location.file, h.location.offset + kHeaderBytes + valueCount * sizeof(double),
              texts.data(), texts.size());
  rowTexts_.resize(static_cast<std::size_t>(cells));
  const char* cursor = texts.data();
  const char* end = texts.data() + texts.size();
  const auto take = [&] {
    const char* stop = std::find(cursor, end, '\0');
    std::string field(cursor, stop);
    cursor = stop == end ? end : stop + 1;
    return field;
  };
  for (AtlasCellText& text : rowTexts_) {
    text.problemKey = take();
    text.problem = take();
  }
  textChunk_ = chunk;
}

void AtlasCellReader::rows(std::int64_t first, std::int64_t count,
                           const std::function<void(std::int64_t, std::span<const double>,
                                                    const AtlasCellText&)>& each) {
  const AtlasChunking& chunking = store_.chunking();
  while (count > 0) {
    const std::int64_t chunk = chunking.chunkOf(first);
    const std::int64_t cells = chunking.count(chunk);
    if (rowChunk_ != chunk) {
      const Header& h = header(chunk);
      rowValues_.resize(static_cast<std::size_t>(cells) * columns_);
      store_.read(h.location.file, h.location.offset + kHeaderBytes, rowValues_.data(),
                  rowValues_.size() * sizeof(double));
      rowChunk_ = chunk;
    }
    loadTexts(chunk);
    const std::int64_t at = first - chunking.first(chunk);
    const std::int64_t take = std::min(count, cells - at);
    for (std::int64_t i = at; i < at + take; ++i) {
      for (std::size_t c = 0; c < columns_; ++c)
        cellValues_[c] =
            rowValues_[c * static_cast<std::size_t>(cells) + static_cast<std::size_t>(i)];
      each(chunking.first(chunk) + i, cellValues_, rowTexts_[static_cast<std::size_t>(i)]);
    }
    first += take;
    count -= take;
  }
}

void AtlasCellReader::texts(std::int64_t first, std::int64_t count,
                            const std::function<void(const AtlasCellText&)>& each) {
  const AtlasChunking& chunking = store_.chunking();
  while (count > 0) {
    const std::int64_t chunk = chunking.chunkOf(first);
    loadTexts(chunk);
    const std::int64_t at = first - chunking.first(chunk);
    const std::int64_t take = std::min(count, chunking.count(chunk) - at);
    for (std::int64_t i = at; i < at + take; ++i)
      each(rowTexts_[static_cast<std::size_t>(i)]);
    first += take;
    count -= take;
  }
}

AtlasCounts countAtlasCells(const AtlasCellStore& store) {
  AtlasCounts counts;
  counts.cells = store.chunking().cells;
  AtlasCellReader reader(store);
  std::vector<double> values;
  const AtlasChunking& chunking = store.chunking();
  for (std::int64_t chunk = 0; chunk < chunking.chunks(); ++chunk) {
    values.resize(static_cast<std::size_t>(chunking.count(chunk)));
    for (int column : {kFeasibleColumn, kCompletedColumn, kPassedColumn}) {
      reader.column(static_cast<std::size_t>(column), chunking.first(chunk),
                    chunking.count(chunk), values.data());
      const auto n = std::count_if(values.begin(), values.end(), [](double v) { return v != 0; });
      (column == kFeasibleColumn    ? counts.feasible
       : column == kCompletedColumn ? counts.completed
                                    : counts.passed) += n;
    }
  }
  return counts;
}

} // namespace gaitscope::sweep
