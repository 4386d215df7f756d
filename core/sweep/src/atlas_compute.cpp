// Computing an atlas's missing chunks on every thread of every rank (atlas_compute.h).
#include "gaitscope/sweep/atlas_compute.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>

#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "atlas_schedule.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope/sweep/process_group.h"

using namespace gaitscope::analysis;

namespace fs = std::filesystem;

namespace gaitscope::sweep {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kProgressInterval = std::chrono::milliseconds(50);

/// Calls the progress function from one thread at a time, at most every kProgressInterval.
class ProgressThrottle {
public:
  ProgressThrottle(const std::function<void(std::int64_t, std::int64_t)>& report,
                   std::int64_t total)
      : report_(report), total_(total), last_(Clock::now().time_since_epoch().count()) {}

  void tick(std::int64_t done) {
    if (!report_)
      return;
    const auto now = Clock::now().time_since_epoch().count();
    if (now - last_.load(std::memory_order_relaxed) <
        std::chrono::duration_cast<Clock::duration>(kProgressInterval).count())
      return;
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock())
      return;
    last_.store(now, std::memory_order_relaxed);
    report_(done, total_);
  }
  void finish(std::int64_t done) {
    if (report_)
      report_(done, total_);
  }

private:
  const std::function<void(std::int64_t, std::int64_t)>& report_;
  std::int64_t total_;
  std::atomic<Clock::rep> last_;
  std::mutex mutex_;
};

std::string recordFileName(int run, int rank) {
  return "run" + std::to_string(run) + "-rank" + std::to_string(rank) + ".cells";
}

} // namespace

int allowedAtlasThreads(int requested, const ProcessGroup* group) {
  const int cores = std::max(1, tbb::info::default_concurrency());
  if (requested > 0)
    return std::min(requested, cores);
  return std::max(1, cores / (group ? group->localSize() : 1));
}

void atlasTogether(const ProcessGroup* group, const char* what, const std::function<void()>& step,
                   const std::function<bool(std::exception_ptr)>& isUsage) {
  std::exception_ptr failure;
  int status = 0; // 1: a run-time failure, 2: the output target cannot be used
  try {
    step();
  } catch (...) {
    failure = std::current_exception();
    status = isUsage && isUsage(failure) ? 2 : 1;
  }
  const int worst = group ? group->agree(status) : status;
  if (failure)
    std::rethrow_exception(failure);
  if (worst != 0)
    throw AtlasPeerFailure(std::string("another MPI process failed ") + what + " (it printed why)",
                           worst == 2);
}

AtlasComputeResult computeAtlasCells(const AtlasGrid& grid, const fs::path& folder,
                                     const AtlasComputeOptions& options) {
  const ProcessGroup* group = options.group;
  const int rank = group ? group->rank() : 0;
  const int ranks = group ? group->size() : 1;
  const bool root = rank == 0;
  const AtlasChunking chunking = chunkingFor(grid.cellCount());
  const int threads = allowedAtlasThreads(options.threads, group);

  // 1. Rank 0 finds what earlier runs computed; every rank opens its record file.
  CellScan scan;
  std::vector<std::int64_t> missing;
  std::string run = "0";
  atlasTogether(group, "to read the atlas's records", [&] {
    if (!root)
      return;
    std::error_code error;
    fs::create_directories(folder, error);
    if (error)
      throw AtlasWriteError("cannot create " + folder.string() + ": " + error.message());
    scan = scanCellRecords(folder, chunking);
    for (std::int64_t chunk = 0; chunk < chunking.chunks(); ++chunk)
      if (!scan.locations[static_cast<std::size_t>(chunk)].present())
        missing.push_back(chunk);
    run = std::to_string(scan.lastRun + 1);
  });
  if (group)
    group->broadcast(run);
  const std::string ownFile = recordFileName(std::stoi(run), rank);
  std::unique_ptr<CellRecordWriter> writer;
  atlasTogether(group, "to write into the output folder",
                [&] { writer = std::make_unique<CellRecordWriter>(folder / ownFile); });

  // 2. The cells, chunk by chunk, as threads and ranks become free.
  AtlasComputeResult result{AtlasCellStore(folder, chunking, {}, {}), 0, threads, 0, 0, 0.0};
  std::atomic<int> lanesThatRan{0}; // lanes that evaluated cells: the threads that really ran
  std::int64_t resumed = 0;
  for (std::int64_t chunk = 0; root && chunk < chunking.chunks(); ++chunk)
    if (scan.locations[static_cast<std::size_t>(chunk)].present())
      resumed += chunking.count(chunk);
  std::vector<std::uint64_t> written; // (chunk, offset) pairs of this process
  std::mutex writtenMutex;
  const auto started = Clock::now();
  atlasTogether(group, "while computing its cells", [&] {
    auto source = atlas_detail::makeChunkSource(group, std::move(missing), threads);
    // The normative reference prepared once for all cells (lent: options outlive the run).
    std::optional<RealismReference> prepared;
    CheckOptions cellCheck = options.check;
    if (cellCheck.reference && !cellCheck.preparedReference) {
      prepared.emplace(std::shared_ptr<const NormativeReference>(std::shared_ptr<const void>(),
                                                                 cellCheck.reference));
      cellCheck.preparedReference = &*prepared;
    }
    const std::function<void(std::int64_t, std::int64_t)> progress =
        root ? options.progress : nullptr;
    ProgressThrottle throttle(progress, chunking.cells);
    std::exception_ptr failure;
    std::mutex failureMutex;
    const std::size_t columns = atlasValueColumns().size();
    const auto lane = [&] {
      try {
        std::vector<double> cell(columns);
        std::vector<double> record(static_cast<std::size_t>(chunking.chunkCells) * columns);
        std::vector<AtlasCellText> texts(static_cast<std::size_t>(chunking.chunkCells));
        bool ran = false;
        while (const auto chunk = source->next()) {
          if (!std::exchange(ran, true))
            lanesThatRan.fetch_add(1, std::memory_order_relaxed);
          const std::int64_t first = chunking.first(*chunk), count = chunking.count(*chunk);
          for (std::int64_t i = 0; i < count; ++i) {
            if (cellCheck.cancelled && cellCheck.cancelled())
              throw solver::WalkCancelled(); // caught below: every lane stops, then rethrown
            texts[static_cast<std::size_t>(i)] =
                evaluateAtlasCell(grid.parametersOf(first + i), cell, cellCheck);
            for (std::size_t c = 0; c < columns; ++c)
              record[c * static_cast<std::size_t>(count) + static_cast<std::size_t>(i)] = cell[c];
            source->serve();
          }
          const std::uint64_t offset = writer->append(
              *chunk,
              std::span<const double>(record.data(), static_cast<std::size_t>(count) * columns),
              std::span<const AtlasCellText>(texts.data(), static_cast<std::size_t>(count)));
          {
            std::lock_guard lock(writtenMutex);
            written.push_back(static_cast<std::uint64_t>(*chunk));
            written.push_back(offset);
          }
          source->finished(count);
          throttle.tick(resumed + source->cellsDone());
        }
      } catch (...) {
        std::lock_guard lock(failureMutex);
        if (!failure)
          failure = std::current_exception();
        source->stop();
      }
    };
    tbb::task_arena arena(std::max(1, threads));
    arena.execute([&] {
      tbb::parallel_for(
          0, std::max(1, threads), [&](int) { lane(); }, tbb::simple_partitioner());
    });
    source->close(failure != nullptr);
    if (failure)
      std::rethrow_exception(failure);
    throttle.finish(resumed + source->cellsDone());
    result.computedCells = source->cellsDone();
    result.threads = std::max(1, lanesThatRan.load());
  });
  result.seconds = std::chrono::duration<double>(Clock::now() - started).count();
  result.resumedCells = resumed;
  writer.reset();

  // 3. Where every chunk is, on every rank: rank 0 adds every rank's records to the scan.
  std::vector<std::uint64_t> tagged; // (rank, chunk, offset) triples
  tagged.reserve(written.size() / 2 * 3);
  for (std::size_t i = 0; i < written.size(); i += 2)
    tagged.insert(tagged.end(), {static_cast<std::uint64_t>(rank), written[i], written[i + 1]});
  const std::vector<std::uint64_t> all = group ? group->gather(tagged) : tagged;
  std::vector<std::uint64_t> table; // per chunk (file, offset), then the file names
  std::string names;
  if (root) {
    const auto oldFiles = static_cast<std::uint32_t>(scan.files.size());
    for (int r = 0; r < ranks; ++r)
      scan.files.push_back(recordFileName(std::stoi(run), r));
    for (std::size_t i = 0; i < all.size(); i += 3)
      scan.locations[all[i + 1]] = {oldFiles + static_cast<std::uint32_t>(all[i]), all[i + 2]};
    for (const ChunkLocation& location : scan.locations)
      table.insert(table.end(), {location.file, location.offset});
    for (const std::string& name : scan.files)
      names += name + "\n";
  }
  if (group) {
    group->broadcast(table);
    group->broadcast(names);
  }
  std::vector<std::string> files;
  for (std::size_t at = 0; at < names.size();) {
    const std::size_t end = names.find('\n', at);
    files.push_back(names.substr(at, end - at));
    at = end + 1;
  }
  std::vector<ChunkLocation> locations(table.size() / 2);
  for (std::size_t i = 0; i < locations.size(); ++i)
    locations[i] = {static_cast<std::uint32_t>(table[2 * i]), table[2 * i + 1]};
  atlasTogether(group, "to read the atlas's records", [&] {
    result.store = AtlasCellStore(folder, chunking, std::move(files), std::move(locations));
  });
  return result;
}

} // namespace gaitscope::sweep
