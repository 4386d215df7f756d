// An atlas's computed cells read back from its record files: the store, the chunks it keeps
// in memory, and the readers in cell order (atlas_cells.h).
#include "gaitscope/sweep/atlas_cells.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <mutex>

#include "atlas_records.h"

namespace fs = std::filesystem;

namespace gaitscope::sweep {

using namespace atlas_records;

namespace {

constexpr std::size_t kReadAheadBytes = std::size_t(1) << 20; // of AtlasCellStore::kept

} // namespace

struct AtlasCellStore::Kept {
  std::mutex mutex;
  std::vector<std::unique_ptr<const KeptChunk>> chunks; ///< per chunk; null: not read whole
  std::int64_t bytes = 0;
  std::int64_t limit = 0;
  bool full = false; ///< the limit reached: no more chunks are kept
};

AtlasCellStore::AtlasCellStore(fs::path folder, AtlasChunking chunking,
                               std::vector<std::string> files, std::vector<ChunkLocation> locations,
                               std::int64_t keptBytes)
    : folder_(std::move(folder)), chunking_(chunking), files_(std::move(files)),
      locations_(std::move(locations)), kept_(std::make_unique<Kept>()) {
  kept_->chunks.resize(locations_.size());
  kept_->limit = keptBytes;
  // Keeping part of a larger atlas would save few reads for the memory: keep none when its
  // values alone pass the limit.
  kept_->full = static_cast<double>(chunking_.cells) *
                    static_cast<double>(atlasValueColumns().size()) * sizeof(double) >
                static_cast<double>(keptBytes);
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
      descriptors_(std::move(other.descriptors_)), kept_(std::move(other.kept_)) {
  other.descriptors_.clear();
}

AtlasCellStore& AtlasCellStore::operator=(AtlasCellStore&& other) noexcept {
  std::swap(folder_, other.folder_);
  std::swap(chunking_, other.chunking_);
  std::swap(files_, other.files_);
  std::swap(locations_, other.locations_);
  std::swap(descriptors_, other.descriptors_);
  std::swap(kept_, other.kept_);
  return *this;
}

const AtlasCellStore::KeptChunk* AtlasCellStore::kept(std::int64_t chunk) const {
  {
    std::lock_guard lock(kept_->mutex);
    if (const auto& known = kept_->chunks.at(static_cast<std::size_t>(chunk)))
      return known.get();
    if (kept_->full)
      return nullptr;
  }
  const ChunkLocation location = locations_.at(static_cast<std::size_t>(chunk));
  if (!location.present())
    throw AtlasWriteError("the atlas's cells of chunk " + std::to_string(chunk) +
                          " are missing from " + folder_.string());
  // Read ahead: a process appends the chunks it computes one after another, so the records
  // that follow this one are mostly the next chunks; one read keeps them all.
  const std::size_t columns = atlasValueColumns().size();
  RecordHeader header;
  read(location.file, location.offset, &header, kHeaderBytes);
  const std::size_t recordBytes =
      kHeaderBytes + std::size_t(header.cells) * columns * sizeof(double) + header.textBytes + 8;
  std::vector<unsigned char> window(std::max(recordBytes, kReadAheadBytes));
  std::size_t got = 0;
  while (got < window.size()) { // to the window's end or the file's
    const ssize_t n = ::pread(descriptors_.at(location.file), window.data() + got,
                              window.size() - got, static_cast<off_t>(location.offset + got));
    if (n < 0 && errno == EINTR)
      continue;
    if (n < 0)
      failed("cannot read", folder_ / files_.at(location.file), errno);
    if (n == 0)
      break;
    got += static_cast<std::size_t>(n);
  }
  if (got < recordBytes)
    failed("cannot read", folder_ / files_.at(location.file), 0);

  std::lock_guard lock(kept_->mutex);
  for (std::size_t at = 0; at + kHeaderBytes <= got;) {
    std::memcpy(&header, window.data() + at, kHeaderBytes);
    const auto c = static_cast<std::int64_t>(header.chunk);
    if (header.magic != kMagic || header.chunk >= kept_->chunks.size() ||
        header.columns != columns || header.cells != std::uint64_t(chunking_.count(c)))
      break;
    const std::size_t valueBytes = std::size_t(header.cells) * columns * sizeof(double);
    const std::size_t size = kHeaderBytes + valueBytes + header.textBytes + 8;
    if (at + size > got)
      break;
    const ChunkLocation& here = locations_[header.chunk];
    auto& slot = kept_->chunks[header.chunk];
    // Only the record the store uses for that chunk (a resumed chunk may have an older one).
    if (!slot && here.file == location.file && here.offset == location.offset + at) {
      const auto bytes = static_cast<std::int64_t>(valueBytes + header.textBytes);
      if (kept_->bytes + bytes > kept_->limit) {
        kept_->full = true;
        break;
      }
      auto whole = std::make_unique<KeptChunk>();
      whole->values.resize(valueBytes / sizeof(double));
      std::memcpy(whole->values.data(), window.data() + at + kHeaderBytes, valueBytes);
      const auto* texts = window.data() + at + kHeaderBytes + valueBytes;
      whole->texts.assign(texts, texts + header.textBytes);
      kept_->bytes += bytes;
      slot = std::move(whole);
    }
    at += size;
  }
  return kept_->chunks[static_cast<std::size_t>(chunk)].get();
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
    const double* values = columnValues_.data(); // the chunk's values of `column`
    if (const AtlasCellStore::KeptChunk* whole = store_.kept(chunk)) {
      values = whole->values.data() + column * static_cast<std::size_t>(cells);
    } else if (columnChunk_ != chunk || columnIndex_ != column) {
      // The values' place follows from the chunking: no need to read the header.
      const ChunkLocation location = store_.locations().at(static_cast<std::size_t>(chunk));
      if (!location.present())
        throw AtlasWriteError("the atlas's cells of chunk " + std::to_string(chunk) +
                              " are missing from " + store_.folder().string());
      columnValues_.resize(static_cast<std::size_t>(cells));
      store_.read(location.file, location.offset + kHeaderBytes + column * cells * sizeof(double),
                  columnValues_.data(), columnValues_.size() * sizeof(double));
      columnChunk_ = chunk;
      columnIndex_ = column;
      values = columnValues_.data();
    }
    const std::int64_t at = first - chunking.first(chunk);
    const std::int64_t take = std::min(count, cells - at);
    std::copy_n(values + at, take, out);
    out += take;
    first += take;
    count -= take;
  }
}

void AtlasCellReader::loadTexts(std::int64_t chunk) {
  if (textChunk_ == chunk)
    return;
  const std::int64_t cells = store_.chunking().count(chunk);
  std::vector<char> read;
  const AtlasCellStore::KeptChunk* whole = store_.kept(chunk);
  if (!whole) {
    const Header& h = header(chunk);
    const std::size_t valueCount = static_cast<std::size_t>(cells) * columns_;
    read.resize(h.record.textBytes);
    store_.read(h.location.file, h.location.offset + kHeaderBytes + valueCount * sizeof(double),
                read.data(), read.size());
  }
  const std::vector<char>& texts = whole ? whole->texts : read;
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

void AtlasCellReader::rows(
    std::int64_t first, std::int64_t count,
    const std::function<void(std::int64_t, std::span<const double>, const AtlasCellText&)>& each) {
  const AtlasChunking& chunking = store_.chunking();
  while (count > 0) {
    const std::int64_t chunk = chunking.chunkOf(first);
    const std::int64_t cells = chunking.count(chunk);
    const double* values = rowValues_.data(); // column-major
    if (const AtlasCellStore::KeptChunk* whole = store_.kept(chunk)) {
      values = whole->values.data();
    } else if (rowChunk_ != chunk) {
      const Header& h = header(chunk);
      rowValues_.resize(static_cast<std::size_t>(cells) * columns_);
      store_.read(h.location.file, h.location.offset + kHeaderBytes, rowValues_.data(),
                  rowValues_.size() * sizeof(double));
      rowChunk_ = chunk;
      values = rowValues_.data();
    }
    loadTexts(chunk);
    const std::int64_t at = first - chunking.first(chunk);
    const std::int64_t take = std::min(count, cells - at);
    for (std::int64_t i = at; i < at + take; ++i) {
      for (std::size_t c = 0; c < columns_; ++c)
        cellValues_[c] = values[c * static_cast<std::size_t>(cells) + static_cast<std::size_t>(i)];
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
      reader.column(static_cast<std::size_t>(column), chunking.first(chunk), chunking.count(chunk),
                    values.data());
      const auto n = std::count_if(values.begin(), values.end(), [](double v) { return v != 0; });
      (column == kFeasibleColumn    ? counts.feasible
       : column == kCompletedColumn ? counts.completed
                                    : counts.passed) += n;
    }
  }
  return counts;
}

} // namespace gaitscope::sweep
