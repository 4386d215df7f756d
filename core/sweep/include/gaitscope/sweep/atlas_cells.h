#pragma once
/// @file atlas_cells.h
/// The computed cells of an atlas on disk, while it is made and until its files are
/// written: the cells are cut into chunks (the unit handed to ranks and threads, and of
/// resume); each finished chunk is appended as one checksummed record to its process's
/// record file in `cells/` (`run<S>-rank<R>.cells`). A record cut short by a kill or a full
/// disk fails its checksum and counts as not computed. The writers of atlas.csv and the VTK
/// files read the cells back in cell order through AtlasCellReader, a chunk at a time, so
/// no process ever holds more than a few chunks. See docs/atlas.md, "Bounded memory".

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "gaitscope/sweep/atlas_cell.h"

namespace gaitscope::sweep {

/// The OS refused to read or write one of the atlas's own files (no space, permission, I/O
/// error); the message names the file and ends with the OS reason. A run-time error (exit 3).
class AtlasWriteError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// How the cells are cut into chunks of consecutive cells (a function of the cell count
/// only, so that every run of the same atlas cuts it the same way).
struct AtlasChunking {
  std::int64_t cells = 0;
  std::int64_t chunkCells = 1;
  std::int64_t chunks() const { return (cells + chunkCells - 1) / chunkCells; }
  std::int64_t first(std::int64_t chunk) const { return chunk * chunkCells; }
  std::int64_t count(std::int64_t chunk) const {
    return std::min(chunkCells, cells - chunk * chunkCells);
  }
  std::int64_t chunkOf(std::int64_t cell) const { return cell / chunkCells; }
};
/// 16 to 4096 cells a chunk: about 4096 chunks, so that ranks and threads stay balanced
/// while a record stays small.
AtlasChunking chunkingFor(std::int64_t cells);

/// Where a chunk's record is: file index into AtlasCellStore::files(), byte offset.
struct ChunkLocation {
  static constexpr std::uint32_t kMissing = 0xffffffffu;
  std::uint32_t file = kMissing;
  std::uint64_t offset = 0;
  bool present() const { return file != kMissing; }
};

/// Appends the records of one process. Thread-safe.
class CellRecordWriter {
public:
  /// Creates `path` (it must not exist). Throws AtlasWriteError.
  explicit CellRecordWriter(std::filesystem::path path);
  ~CellRecordWriter();
  CellRecordWriter(const CellRecordWriter&) = delete;
  CellRecordWriter& operator=(const CellRecordWriter&) = delete;
  /// Appends the record of `chunk`: `values` column-major (column c of cell i at
  /// c·cells + i), `texts` per cell. Returns the record's offset. Throws AtlasWriteError.
  std::uint64_t append(std::int64_t chunk, std::span<const double> values,
                       std::span<const AtlasCellText> texts);
  const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
  int descriptor_ = -1;
  std::uint64_t end_ = 0;
  std::mutex mutex_;
};

/// Every intact record found in the record files of `folder` (missing folder: none):
/// files by name, and per chunk of `chunking` where its first intact record is. Records of
/// another chunking or column count, and anything after the first damaged record of a file,
/// are ignored. Throws AtlasWriteError when a file cannot be read.
struct CellScan {
  std::vector<std::string> files;
  std::vector<ChunkLocation> locations; ///< chunking.chunks() entries
  int lastRun = 0;                      ///< the largest S of run<S>-rank<R>.cells, 0 if none
};
CellScan scanCellRecords(const std::filesystem::path& folder, const AtlasChunking& chunking);

/// The record files of a complete (or partly computed) atlas and where each chunk is.
/// Keeps the chunks it has read whole in memory up to a byte limit, so that the many passes
/// of the files' writers over the same cells (a VTK file passes over them once per array)
/// read each record once; an atlas whose values alone pass the limit keeps none (its passes
/// read the column they need of each chunk).
class AtlasCellStore {
public:
  /// The most bytes of chunks kept in memory by default: every chunk of an atlas of up to
  /// about 10^5 cells (a 10^6-cell atlas has 440 MB of values and keeps none).
  static constexpr std::int64_t kKeptBytes = std::int64_t(64) << 20;
  /// A chunk read whole: its values column-major (column c of cell i at c·cells + i) and its
  /// texts as the record has them (per cell: problem key, NUL, problem, NUL).
  struct KeptChunk {
    std::vector<double> values;
    std::vector<char> texts;
  };

  /// Opens the files read-only; keeps at most `keptBytes` of chunks in memory. Throws
  /// AtlasWriteError.
  AtlasCellStore(std::filesystem::path folder, AtlasChunking chunking,
                 std::vector<std::string> files, std::vector<ChunkLocation> locations,
                 std::int64_t keptBytes = kKeptBytes);
  ~AtlasCellStore();
  AtlasCellStore(AtlasCellStore&&) noexcept;
  AtlasCellStore& operator=(AtlasCellStore&&) noexcept;

  const AtlasChunking& chunking() const { return chunking_; }
  const std::filesystem::path& folder() const { return folder_; }
  const std::vector<std::string>& files() const { return files_; }
  const std::vector<ChunkLocation>& locations() const { return locations_; }
  /// Cells whose chunk has a record.
  std::int64_t cellsPresent() const;
  bool complete() const { return cellsPresent() == chunking_.cells; }
  /// pread of `size` bytes at `offset` of file `file`; throws AtlasWriteError.
  void read(std::uint32_t file, std::uint64_t offset, void* into, std::size_t size) const;
  /// `chunk` whole, read now or earlier; nullptr when keeping it would pass the limit
  /// (the caller then reads the part it needs). Valid while the store lives. Thread-safe;
  /// throws AtlasWriteError when the chunk is missing or cannot be read.
  const KeptChunk* kept(std::int64_t chunk) const;

private:
  struct Kept;
  std::filesystem::path folder_;
  AtlasChunking chunking_;
  std::vector<std::string> files_;
  std::vector<ChunkLocation> locations_;
  std::vector<int> descriptors_;
  std::unique_ptr<Kept> kept_;
};

/// Reads a complete store in cell order, a chunk at a time (one reader per thread).
class AtlasCellReader {
public:
  explicit AtlasCellReader(const AtlasCellStore& store);
  ~AtlasCellReader();
  /// Values of `column` for the cells first … first + count − 1.
  void column(std::size_t column, std::int64_t first, std::int64_t count, double* out);
  /// Calls `each(cell, values, text)` for the cells first … first + count − 1, values being
  /// the cell's atlasValueColumns() (cell-major).
  void rows(std::int64_t first, std::int64_t count,
            const std::function<void(std::int64_t cell, std::span<const double> values,
                                     const AtlasCellText& text)>& each);
  /// Calls `each(text)` for the cells first … first + count − 1 (reads only the texts).
  void texts(std::int64_t first, std::int64_t count,
             const std::function<void(const AtlasCellText& text)>& each);

private:
  struct Header;
  const Header& header(std::int64_t chunk);
  void loadTexts(std::int64_t chunk);
  const AtlasCellStore& store_;
  std::size_t columns_;
  std::int64_t headerChunk_ = -1;
  std::unique_ptr<Header> header_;
  std::int64_t columnChunk_ = -1;
  std::size_t columnIndex_ = 0;
  std::vector<double> columnValues_;
  std::int64_t rowChunk_ = -1;
  std::vector<double> rowValues_; ///< column-major
  std::int64_t textChunk_ = -1;
  std::vector<AtlasCellText> rowTexts_;
  std::vector<double> cellValues_;
};

/// How many cells are feasible, completed and passed.
struct AtlasCounts {
  std::int64_t cells = 0, feasible = 0, completed = 0, passed = 0;
};
AtlasCounts countAtlasCells(const AtlasCellStore& store);

} // namespace gaitscope::sweep
