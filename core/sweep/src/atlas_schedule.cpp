// Dynamic hand-out of an atlas's chunks (atlas_schedule.h).
#include "atlas_schedule.h"

#include <chrono>
#include <deque>
#include <mutex>
#include <thread>

#include "gaitscope/sweep/process_group.h"

#if GAITSCOPE_WITH_MPI
#include <mpi.h>
#endif

namespace gaitscope::sweep::atlas_detail {
namespace {

using Clock = std::chrono::steady_clock;

/// The list of missing chunks and a shared position in it.
class ChunkList {
public:
  explicit ChunkList(std::vector<std::int64_t> missing) : missing_(std::move(missing)) {}
  std::optional<std::int64_t> claim() {
    const std::size_t at = position_.fetch_add(1, std::memory_order_relaxed);
    if (at >= missing_.size())
      return std::nullopt;
    return missing_[at];
  }
  void stop() { position_.store(missing_.size(), std::memory_order_relaxed); }

private:
  std::vector<std::int64_t> missing_;
  std::atomic<std::size_t> position_{0};
};

class LocalSource : public ChunkSource {
public:
  explicit LocalSource(std::vector<std::int64_t> missing) : list_(std::move(missing)) {}
  std::optional<std::int64_t> next() override { return list_.claim(); }
  void finished(std::int64_t cells) override { done_.fetch_add(cells, std::memory_order_relaxed); }
  void close(bool) override {}
  std::int64_t cellsDone() const override { return done_.load(std::memory_order_relaxed); }
  void stop() override { list_.stop(); }

private:
  ChunkList list_;
  std::atomic<std::int64_t> done_{0};
};

#if GAITSCOPE_WITH_MPI
constexpr int kRequestTag = 2101, kReplyTag = 2102, kByeTag = 2103;
constexpr auto kServeInterval = std::chrono::microseconds(50);
constexpr auto kIdleSleep = std::chrono::microseconds(50);

/// Rank 0 of several: hands out to its own threads and, between their cells, to the others.
class RootSource : public ChunkSource {
public:
  RootSource(const ProcessGroup& group, std::vector<std::int64_t> missing)
      : group_(group), list_(std::move(missing)),
        lastServe_(Clock::now().time_since_epoch().count()) {}

  std::optional<std::int64_t> next() override {
    serve();
    return list_.claim();
  }
  void finished(std::int64_t cells) override { done_.fetch_add(cells, std::memory_order_relaxed); }
  std::int64_t cellsDone() const override { return done_.load(std::memory_order_relaxed); }
  void stop() override { list_.stop(); }

  void serve() override {
    const auto now = Clock::now().time_since_epoch().count();
    if (now - lastServe_.load(std::memory_order_relaxed) <
        std::chrono::duration_cast<Clock::duration>(kServeInterval).count())
      return;
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock())
      return;
    lastServe_.store(now, std::memory_order_relaxed);
    answer();
  }

  void close(bool failed) override {
    if (failed)
      list_.stop();
    for (;;) {
      {
        std::lock_guard lock(mutex_);
        answer();
        if (byes_ == group_.size() - 1)
          return;
      }
      std::this_thread::sleep_for(kIdleSleep);
    }
  }

private:
  void answer() { // with mutex_ held
    auto mpi = group_.lock();
    receiveAll(kRequestTag, [this](int source) {
      const std::int64_t reply = list_.claim().value_or(-1);
      MPI_Send(&reply, 1, MPI_INT64_T, source, kReplyTag, MPI_COMM_WORLD);
    });
    receiveAll(kByeTag, [this](int) { ++byes_; });
  }

  /// Receives every pending message of `tag` ({cells done since the last, failed}; failures
  /// are agreed on later, by the group), counts its cells and hands its sender to `handle`.
  /// With mutex_ and the MPI lock held.
  template <typename Handle> void receiveAll(int tag, Handle handle) {
    for (;;) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &flag, &status);
      if (!flag)
        return;
      std::int64_t message[2];
      MPI_Recv(message, 2, MPI_INT64_T, status.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      done_.fetch_add(message[0], std::memory_order_relaxed);
      handle(status.MPI_SOURCE);
    }
  }

  const ProcessGroup& group_;
  ChunkList list_;
  std::atomic<std::int64_t> done_{0};
  std::atomic<Clock::rep> lastServe_;
  std::mutex mutex_;
  int byes_ = 0;
};

/// A rank other than 0: keeps `depth` requests (or granted chunks) ahead of its threads.
class RemoteSource : public ChunkSource {
public:
  RemoteSource(const ProcessGroup& group, int threads)
      : group_(group), depth_(static_cast<std::size_t>(2 * threads + 2)) {}

  std::optional<std::int64_t> next() override {
    for (;;) {
      {
        std::lock_guard lock(mutex_);
        poll();
        if (!ready_.empty()) {
          const std::int64_t chunk = ready_.front();
          ready_.pop_front();
          poll(); // ask for the next one at once
          return chunk;
        }
        if (exhausted_ && inFlight_.empty())
          return std::nullopt;
      }
      std::this_thread::sleep_for(kIdleSleep);
    }
  }
  void finished(std::int64_t cells) override {
    std::lock_guard lock(mutex_);
    unreported_ += cells;
  }
  std::int64_t cellsDone() const override { return 0; }
  void stop() override {
    std::lock_guard lock(mutex_);
    stopped_ = exhausted_ = true;
    ready_.clear();
  }

  void close(bool failed) override {
    if (failed)
      stop();
    for (;;) {
      {
        std::lock_guard lock(mutex_);
        poll();
        if (inFlight_.empty())
          break;
      }
      std::this_thread::sleep_for(kIdleSleep);
    }
    std::lock_guard lock(mutex_);
    std::int64_t message[2] = {unreported_, failed ? 1 : 0};
    unreported_ = 0;
    auto mpi = group_.lock();
    MPI_Send(message, 2, MPI_INT64_T, 0, kByeTag, MPI_COMM_WORLD);
  }

private:
  struct Pending {
    MPI_Request request;
    std::int64_t chunk = -1;
  };

  void poll() { // with mutex_ held: collect answers, keep the pipeline full
    auto mpi = group_.lock();
    while (!inFlight_.empty()) {
      int flag = 0;
      MPI_Test(&inFlight_.front()->request, &flag, MPI_STATUS_IGNORE);
      if (!flag)
        break; // answers come in the order asked
      const std::int64_t chunk = inFlight_.front()->chunk;
      inFlight_.pop_front();
      if (chunk < 0)
        exhausted_ = true;
      else if (!stopped_)
        ready_.push_back(chunk);
    }
    while (!exhausted_ && inFlight_.size() + ready_.size() < depth_) {
      auto pending = std::make_unique<Pending>();
      MPI_Irecv(&pending->chunk, 1, MPI_INT64_T, 0, kReplyTag, MPI_COMM_WORLD, &pending->request);
      std::int64_t message[2] = {unreported_, 0};
      unreported_ = 0;
      MPI_Send(message, 2, MPI_INT64_T, 0, kRequestTag, MPI_COMM_WORLD);
      inFlight_.push_back(std::move(pending));
    }
  }

  const ProcessGroup& group_;
  std::size_t depth_;
  std::mutex mutex_;
  std::deque<std::unique_ptr<Pending>> inFlight_;
  std::deque<std::int64_t> ready_;
  bool exhausted_ = false; ///< no more requests: rank 0 has none left, or stop()
  bool stopped_ = false;
  std::int64_t unreported_ = 0;
};
#endif

} // namespace

std::unique_ptr<ChunkSource> makeChunkSource(const ProcessGroup* group,
                                             std::vector<std::int64_t> missing, int threads) {
#if GAITSCOPE_WITH_MPI
  if (group && group->usesMpi() && group->size() > 1) {
    if (group->rank() == 0)
      return std::make_unique<RootSource>(*group, std::move(missing));
    return std::make_unique<RemoteSource>(*group, threads);
  }
#endif
  (void)group;
  (void)threads;
  return std::make_unique<LocalSource>(std::move(missing));
}

} // namespace gaitscope::sweep::atlas_detail
