#include "atlas_compute.h"

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <vector>

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::views::atlas_detail {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kProgressInterval = std::chrono::milliseconds(50);

/// Calls the progress function from one thread at a time, at most every kProgressInterval.
class ProgressThrottle {
public:
  ProgressThrottle(const std::function<void(std::int64_t, std::int64_t)>& report,
                   std::int64_t total)
      : report_(report), total_(total), last_(Clock::now().time_since_epoch().count()) {}

  void cellDone() {
    const std::int64_t done = done_.fetch_add(1, std::memory_order_relaxed) + 1;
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
    report_(done, total_); // may throw: TBB cancels the loop and rethrows in the caller
  }
  void finish() {
    if (report_)
      report_(done_.load(), total_);
  }

private:
  const std::function<void(std::int64_t, std::int64_t)>& report_;
  std::int64_t total_;
  std::atomic<std::int64_t> done_{0};
  std::atomic<Clock::rep> last_;
  std::mutex mutex_;
};

} // namespace

std::int64_t pointCount(const Extent& e) {
  if (e[1] < e[0] || e[3] < e[2] || e[5] < e[4])
    return 0;
  return std::int64_t(e[1] - e[0] + 1) * (e[3] - e[2] + 1) * (e[5] - e[4] + 1);
}

Extent wholeExtent(const AtlasGrid& grid) {
  const auto d = grid.dimensions();
  return {0, d[0] - 1, 0, d[1] - 1, 0, d[2] - 1};
}

std::int64_t cellOf(const AtlasGrid& grid, const Extent& e, std::int64_t local) {
  const std::int64_t nx = e[1] - e[0] + 1, ny = e[3] - e[2] + 1;
  return grid.cellAt({e[0] + static_cast<int>(local % nx),
                      e[2] + static_cast<int>((local / nx) % ny),
                      e[4] + static_cast<int>(local / (nx * ny))});
}

AtlasPiece computePiece(const AtlasGrid& grid, const Extent& extent, int threads,
                        const std::function<void(std::int64_t, std::int64_t)>& progress,
                        const CheckOptions& check) {
  AtlasPiece piece;
  piece.extent = extent;
  const std::int64_t count = pointCount(extent);
  const std::size_t columns = atlasValueColumns().size();
  piece.values.resize(static_cast<std::size_t>(count) * columns);
  piece.texts.resize(static_cast<std::size_t>(count));
  // The normative reference prepared once for all cells (lent: `check` outlives the piece).
  std::optional<RealismReference> prepared;
  CheckOptions cellCheck = check;
  if (check.reference && !check.preparedReference) {
    prepared.emplace(
        std::shared_ptr<const NormativeReference>(std::shared_ptr<const void>(), check.reference));
    cellCheck.preparedReference = &*prepared;
  }
  ProgressThrottle throttle(progress, count);
  tbb::task_arena arena(std::max(1, threads));
  // Which of the arena's slots evaluated cells: the threads that really ran.
  std::vector<std::atomic<bool>> ran(static_cast<std::size_t>(std::max(1, threads)));
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::int64_t>(0, count),
        [&](const tbb::blocked_range<std::int64_t>& range) {
          const int slot = tbb::this_task_arena::current_thread_index();
          if (slot >= 0 && static_cast<std::size_t>(slot) < ran.size())
            ran[static_cast<std::size_t>(slot)].store(true, std::memory_order_relaxed);
          for (std::int64_t local = range.begin(); local != range.end(); ++local) {
            const auto at = static_cast<std::size_t>(local);
            piece.texts[at] = evaluateAtlasCell(
                grid.parametersOf(cellOf(grid, extent, local)),
                std::span<double>(piece.values).subspan(at * columns, columns), cellCheck);
            throttle.cellDone();
          }
        });
  });
  throttle.finish();
  for (const auto& slot : ran)
    piece.threads += slot.load();
  return piece;
}

} // namespace gaitscope::views::atlas_detail
