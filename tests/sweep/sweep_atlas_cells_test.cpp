// The atlas's record files read back (atlas_cells.h): whatever the store keeps in memory,
// every reader gives back the values and texts that were written, from the record the
// store was told to use.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope/sweep/atlas_cells.h"

namespace fs = std::filesystem;
using namespace gaitscope::sweep;

namespace {

/// A value no two (cell, column, run) pairs share.
double valueOf(std::int64_t cell, std::size_t column, int run) {
  return static_cast<double>(cell) * 1000.0 + static_cast<double>(column) + 0.25 * run;
}

AtlasCellText textOf(std::int64_t cell) {
  if (cell % 3 == 0)
    return {"", ""}; // a passed cell
  return {"key." + std::to_string(cell), "problem of cell " + std::to_string(cell) +
                                             std::string(static_cast<std::size_t>(cell % 7), '!')};
}

/// Records of 37 cells in chunks of 4 (the last one short) as three processes write them:
/// an earlier run with chunks 2 and 3 (run 1's values), then two ranks of run 2 taking every
/// chunk in turn. The store is told to use run 1's chunk 2 and run 2's others, so a read
/// of run 1's file that also finds its chunk 3 must not take it.
class AtlasCellRecords : public ::testing::Test {
protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("gaitscope-cells-" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    chunking_.cells = 37;
    chunking_.chunkCells = 4;
    const auto append = [&](CellRecordWriter& writer, std::int64_t chunk, int run) {
      const std::int64_t count = chunking_.count(chunk);
      std::vector<double> values(static_cast<std::size_t>(count) * columns_);
      std::vector<AtlasCellText> texts;
      for (std::int64_t i = 0; i < count; ++i) {
        const std::int64_t cell = chunking_.first(chunk) + i;
        for (std::size_t c = 0; c < columns_; ++c)
          values[c * static_cast<std::size_t>(count) + static_cast<std::size_t>(i)] =
              valueOf(cell, c, run);
        texts.push_back(textOf(cell));
      }
      return writer.append(chunk, values, texts);
    };
    std::uint64_t oldChunk2 = 0;
    {
      CellRecordWriter old(folder_ / "run1-rank0.cells");
      oldChunk2 = append(old, 2, 1);
      append(old, 3, 1);
    }
    CellRecordWriter rank0(folder_ / "run2-rank0.cells"), rank1(folder_ / "run2-rank1.cells");
    std::vector<ChunkLocation> written; // where run 2 put each chunk, as the run tells it
    for (std::int64_t chunk = 0; chunk < chunking_.chunks(); ++chunk) {
      const int rank = static_cast<int>(chunk % 2);
      written.push_back(
          {static_cast<std::uint32_t>(1 + rank), append(rank == 0 ? rank0 : rank1, chunk, 2)});
    }
    const CellScan scan = scanCellRecords(folder_, chunking_);
    files_ = scan.files;
    ASSERT_EQ(files_, (std::vector<std::string>{"run1-rank0.cells", "run2-rank0.cells",
                                                "run2-rank1.cells"}));
    ASSERT_EQ(scan.locations[2].file, 0u); // the scan finds the earlier run's record first
    locations_ = written;
    locations_[2] = {0, oldChunk2};
  }

  /// The run whose record the store uses for `cell`.
  int runOf(std::int64_t cell) const { return chunking_.chunkOf(cell) == 2 ? 1 : 2; }
  void TearDown() override { fs::remove_all(folder_); }

  std::uint64_t textBytes(std::int64_t chunk) const {
    std::uint64_t bytes = 0;
    for (std::int64_t i = 0; i < chunking_.count(chunk); ++i) {
      const AtlasCellText text = textOf(chunking_.first(chunk) + i);
      bytes += text.problemKey.size() + text.problem.size() + 2;
    }
    return bytes;
  }

  AtlasCellStore store(std::int64_t keptBytes) const {
    return AtlasCellStore(folder_, chunking_, files_, locations_, keptBytes);
  }

  /// Every column through column(), in pieces that cross chunks, then rows() and texts().
  void expectEveryValueAndText(const AtlasCellStore& cells) const {
    AtlasCellReader reader(cells);
    for (int pass = 0; pass < 2; ++pass) // the second pass finds what the first one kept
      for (std::size_t c = 0; c < columns_; ++c)
        for (std::int64_t first = 0; first < chunking_.cells; first += 5) {
          const std::int64_t count = std::min<std::int64_t>(5, chunking_.cells - first);
          std::vector<double> got(static_cast<std::size_t>(count));
          reader.column(c, first, count, got.data());
          for (std::int64_t i = 0; i < count; ++i)
            ASSERT_EQ(got[static_cast<std::size_t>(i)], valueOf(first + i, c, runOf(first + i)))
                << "cell " << first + i << " column " << c;
        }
    std::int64_t expected = 3;
    reader.rows(3, chunking_.cells - 3,
                [&](std::int64_t cell, std::span<const double> values, const AtlasCellText& text) {
                  ASSERT_EQ(cell, expected++);
                  ASSERT_EQ(values.size(), columns_);
                  for (std::size_t c = 0; c < columns_; ++c)
                    ASSERT_EQ(values[c], valueOf(cell, c, runOf(cell)));
                  EXPECT_EQ(text.problemKey, textOf(cell).problemKey);
                  EXPECT_EQ(text.problem, textOf(cell).problem);
                });
    EXPECT_EQ(expected, chunking_.cells);
    std::int64_t cell = 0;
    reader.texts(0, chunking_.cells, [&](const AtlasCellText& text) {
      EXPECT_EQ(text.problem, textOf(cell++).problem);
    });
    EXPECT_EQ(cell, chunking_.cells);
  }

  fs::path folder_;
  AtlasChunking chunking_;
  std::vector<std::string> files_;
  std::vector<ChunkLocation> locations_;
  std::size_t columns_ = atlasValueColumns().size();
};

TEST_F(AtlasCellRecords, EveryChunkKeptGivesTheValuesAndTextsWritten) {
  const AtlasCellStore cells = store(AtlasCellStore::kKeptBytes);
  expectEveryValueAndText(cells);
  for (std::int64_t chunk = 0; chunk < chunking_.chunks(); ++chunk) {
    const AtlasCellStore::KeptChunk* kept = cells.kept(chunk);
    ASSERT_NE(kept, nullptr) << "chunk " << chunk;
    EXPECT_EQ(kept->values.size(), static_cast<std::size_t>(chunking_.count(chunk)) * columns_);
    const std::int64_t first = chunking_.first(chunk);
    EXPECT_EQ(kept->values.front(), valueOf(first, 0, runOf(first))); // the record used
    EXPECT_EQ(kept->texts.size(), textBytes(chunk));
    EXPECT_EQ(cells.kept(chunk), kept); // kept once, for the store's life
  }
}

TEST_F(AtlasCellRecords, NothingKeptGivesTheSameValuesAndTexts) {
  const AtlasCellStore cells = store(0);
  expectEveryValueAndText(cells);
  for (std::int64_t chunk = 0; chunk < chunking_.chunks(); ++chunk)
    EXPECT_EQ(cells.kept(chunk), nullptr);
}

TEST_F(AtlasCellRecords, PastTheLimitTheRestIsReadAsNeededAndTheLimitHolds) {
  // Room for every value and half the texts: some chunks are kept, not all.
  std::int64_t texts = 0;
  for (std::int64_t chunk = 0; chunk < chunking_.chunks(); ++chunk)
    texts += static_cast<std::int64_t>(textBytes(chunk));
  const std::int64_t limit = chunking_.cells * static_cast<std::int64_t>(columns_) * 8 + texts / 2;
  const AtlasCellStore cells = store(limit);
  expectEveryValueAndText(cells);
  std::int64_t kept = 0, bytes = 0;
  for (std::int64_t chunk = 0; chunk < chunking_.chunks(); ++chunk)
    if (const AtlasCellStore::KeptChunk* whole = cells.kept(chunk)) {
      ++kept;
      bytes += static_cast<std::int64_t>(whole->values.size() * 8 + whole->texts.size());
    }
  EXPECT_GE(kept, 1);
  EXPECT_LT(kept, chunking_.chunks());
  EXPECT_LE(bytes, limit);
}

TEST_F(AtlasCellRecords, AnAtlasWhoseValuesPassTheLimitKeepsNone) {
  // Room for all but one chunk's values: keeping part of it would save little.
  const std::int64_t limit = (chunking_.cells - 4) * static_cast<std::int64_t>(columns_) * 8;
  const AtlasCellStore cells = store(limit);
  expectEveryValueAndText(cells);
  for (std::int64_t chunk = 0; chunk < chunking_.chunks(); ++chunk)
    EXPECT_EQ(cells.kept(chunk), nullptr);
}

TEST_F(AtlasCellRecords, AMissingChunkIsAnAtlasWriteErrorNamingIt) {
  locations_[4] = ChunkLocation{};
  const AtlasCellStore cells = store(AtlasCellStore::kKeptBytes);
  AtlasCellReader reader(cells);
  std::vector<double> values(4);
  try {
    reader.column(0, 16, 4, values.data());
    FAIL() << "no AtlasWriteError";
  } catch (const AtlasWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("chunk 4"), std::string::npos) << e.what();
  }
}

} // namespace
