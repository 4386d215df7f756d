#pragma once
/// @file atlas.h
/// `gaitscope atlas`: every cell of a parameter grid evaluated as `gaitscope check` would,
/// on every core (oneTBB) and, under mpirun, on every rank; written as one folder
/// (atlas.csv, atlas.vti, atlas.pvti with its pieces, README.txt, open_in_paraview.py) that
/// appears atomically. See docs/atlas.md for the files. readAtlas() loads a folder back.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

#include "gaitscope/analysis/check.h"
#include "gaitscope/sweep/atlas.h"
#include "gaitscope/sweep/atlas_table.h"

namespace gaitscope::views {

class ProcessGroup;

/// How to compute and write an atlas.
struct AtlasOptions {
  /// Threads per process, at most the cores the process may use (tbb::info); 0: those cores
  /// shared by the machine's ranks.
  int threads = 0;
  bool force = false; ///< replace an existing target folder
  /// Called from time to time (and at the end) with this process's cells done and its
  /// total, from any thread but never concurrently. May throw to abort (Ctrl-C): the
  /// exception propagates after the clean-up.
  std::function<void(std::int64_t done, std::int64_t total)> progress;
  /// The ranks to split the cells over; null: this process alone.
  const ProcessGroup* group = nullptr;
  /// What `check` is given for each cell: the normative reference (which must outlive the
  /// call) and class of the realism numbers, a GPS limit.
  analysis::CheckOptions check;
  /// The command line that made the atlas, for README.txt.
  std::string commandLine;
};

/// What an atlas run did (on rank 0: the whole atlas; elsewhere: that rank's piece).
struct AtlasSummary {
  std::filesystem::path folder;
  std::int64_t cells = 0, feasible = 0, completed = 0, passed = 0;
  int threads = 1;        ///< threads of this process that evaluated cells
  int threadsAllowed = 1; ///< the most it could use: AtlasOptions::threads, capped at the cores
  int processes = 1;      ///< ranks
  double seconds = 0;     ///< wall time of the computation on this process
  std::string warning;    ///< non-fatal (a replaced folder that could not be deleted)
};

/// Thrown on every rank when another rank failed (that rank reports why).
class AtlasPeerFailure : public std::runtime_error {
public:
  AtlasPeerFailure(const std::string& what, bool targetUnusable)
      : std::runtime_error(what), targetUnusable_(targetUnusable) {}
  /// The failure was the output target's (an OutputTargetError on that rank: a usage error).
  bool targetUnusable() const { return targetUnusable_; }

private:
  bool targetUnusable_;
};

/// Computes the atlas of `grid` and writes the folder `target`. Throws OutputTargetError
/// (gaitscope_views/output_target.h) before computing when the target cannot be used,
/// OutputWriteError on I/O failure, AtlasPeerFailure when another rank failed, and lets exceptions
/// of `options.progress` through; in every error case (and on SIGINT/SIGTERM, through
/// signal_cleanup.h) no target and no temporary folder is left behind. Collective: under MPI every
/// rank must call it with the same grid.
AtlasSummary writeAtlas(const sweep::AtlasGrid& grid, const std::filesystem::path& target,
                        const AtlasOptions& options = {});

/// Loads the atlas folder `folder` (its atlas.vti). Throws AtlasUsageError (Input::Folder,
/// naming the folder) when it is missing or not a gaitscope atlas.
sweep::AtlasTable readAtlas(const std::filesystem::path& folder);

} // namespace gaitscope::views
