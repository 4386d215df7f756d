#pragma once
/// @file atlas_compute.h
/// Computing the cells of an atlas on every thread (oneTBB) of every rank (MPI): the chunks
/// not yet in the record folder are handed out one at a time as threads and ranks become
/// free (rank 0 hands them out), each finished chunk is appended to its process's record
/// file at once, so memory stays bounded and an interrupted run can be resumed.

#include <cstdint>
#include <filesystem>
#include <functional>

#include "gaitscope/analysis/check.h"
#include "gaitscope/sweep/atlas.h"
#include "gaitscope/sweep/atlas_cells.h"

namespace gaitscope::sweep {

class ProcessGroup;

struct AtlasComputeOptions {
  /// Threads per process, at most the cores the process may use (tbb::info; more would only
  /// make oneTBB print its own warning and run fewer); 0: those cores shared by the
  /// machine's ranks.
  int threads = 0;
  /// Rank 0 only: called from time to time (and at the end) with the cells done in the
  /// whole atlas (every rank, cells of earlier runs included) and the total; from any
  /// thread but never concurrently. May throw to abort; the exception propagates.
  std::function<void(std::int64_t done, std::int64_t total)> progress;
  /// The ranks to split the cells over; null: this process alone.
  const ProcessGroup* group = nullptr;
  /// What `check` is given for each cell (the reference must outlive the call). Its
  /// `cancelled` hook is also polled before every cell: when it returns true every thread
  /// stops and computeAtlasCells throws solver::WalkCancelled (the records written stay).
  analysis::CheckOptions check;
};

struct AtlasComputeResult {
  AtlasCellStore store;           ///< every chunk, on every rank
  int threads = 1;                ///< threads of this process that evaluated cells
  int threadsAllowed = 1;         ///< the most it could use (allowedAtlasThreads)
  std::int64_t computedCells = 0; ///< rank 0: cells computed by this run on every rank
  std::int64_t resumedCells = 0;  ///< cells found in the folder from earlier runs
  double seconds = 0;             ///< wall time of the computation
};

/// The threads a process runs on: `requested`, at most the cores oneTBB may use; 0: those
/// cores shared by the ranks on its machine.
int allowedAtlasThreads(int requested, const ProcessGroup* group);

/// Computes every chunk of `grid` that `folder` (the record folder, created when missing)
/// does not hold yet, and returns the store of all of them. Collective under MPI: every rank
/// calls it with the same grid and folder (a shared file system). Throws AtlasWriteError on
/// I/O failure, AtlasPeerFailure when another rank failed, and lets exceptions of
/// `options.progress` and solver::WalkCancelled (options.check.cancelled) through; records
/// written before any failure stay for a resume.
AtlasComputeResult computeAtlasCells(const AtlasGrid& grid, const std::filesystem::path& folder,
                                     const AtlasComputeOptions& options = {});

/// Thrown on every rank when another rank failed (that rank reports why).
class AtlasPeerFailure : public std::runtime_error {
public:
  AtlasPeerFailure(const std::string& what, bool targetUnusable)
      : std::runtime_error(what), targetUnusable_(targetUnusable) {}
  /// The failure was the output target's (a usage error on that rank).
  bool targetUnusable() const { return targetUnusable_; }

private:
  bool targetUnusable_;
};

/// Runs `step` on every rank; fails on every rank when it failed on any (this rank's own
/// exception first, else AtlasPeerFailure). `isUsage` tells an exception that is the output
/// target's (exit 2) from a run-time one.
void atlasTogether(const ProcessGroup* group, const char* what, const std::function<void()>& step,
                   const std::function<bool(std::exception_ptr)>& isUsage = {});

} // namespace gaitscope::sweep
