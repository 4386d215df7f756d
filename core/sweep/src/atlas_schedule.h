#pragma once
// Handing out an atlas's chunks to the threads of every rank: in one process an atomic
// position in the list of missing chunks; under MPI rank 0 holds that position and answers
// the other ranks' requests between its own cells, each rank keeping a few requests in
// flight so that its threads never wait for an answer.

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace gaitscope::sweep {

class ProcessGroup;

namespace atlas_detail {

class ChunkSource {
public:
  virtual ~ChunkSource() = default;
  /// The next chunk to compute, or nullopt when none is left. Thread-safe.
  virtual std::optional<std::int64_t> next() = 0;
  /// A thread finished `cells` cells.
  virtual void finished(std::int64_t cells) = 0;
  /// Rank 0: answers the other ranks' requests (cheap when called often). Thread-safe.
  virtual void serve() {}
  /// After every thread stopped: rank 0 answers until every rank said it is done; the
  /// others wait for their requests in flight and say so. `failed`: stop handing out.
  virtual void close(bool failed) = 0;
  /// Rank 0: cells finished by every rank so far (this run).
  virtual std::int64_t cellsDone() const = 0;
  /// Stops handing out chunks (a thread failed).
  virtual void stop() = 0;
};

/// `missing` is the list of chunks to hand out (read only on rank 0; other ranks may pass
/// an empty list). `threads` sizes the requests kept in flight.
std::unique_ptr<ChunkSource> makeChunkSource(const ProcessGroup* group,
                                             std::vector<std::int64_t> missing, int threads);

} // namespace atlas_detail
} // namespace gaitscope::sweep
