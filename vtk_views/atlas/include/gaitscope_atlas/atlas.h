#pragma once
/// @file atlas.h
/// `gaitscope atlas`: every cell of a parameter grid evaluated as `gaitscope check` would,
/// on every core and every MPI rank (gaitscope::sweep's computation), written as one folder
/// that appears when complete: atlas.csv, and for up to three keys atlas.vti and atlas.pvti
/// with its pieces, for four to six keys atlas.pvd with its 3-D blocks; README.txt,
/// open_in_paraview.py and atlas.run. While it is computed the folder is `.NAME.partial`
/// beside it, which `--resume` continues after an interruption. See docs/atlas.md.
/// readAtlas() loads a folder back.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

#include "gaitscope/analysis/check.h"
#include "gaitscope/sweep/atlas.h"
#include "gaitscope/sweep/atlas_compute.h"
#include "gaitscope/sweep/atlas_table.h"

namespace gaitscope::sweep {
class ProcessGroup;
}

namespace gaitscope::views {

using sweep::AtlasPeerFailure;

/// How to compute and write an atlas.
struct AtlasOptions {
  /// Threads per process, at most the cores the process may use (tbb::info); 0: those cores
  /// shared by the machine's ranks.
  int threads = 0;
  bool force = false;  ///< replace an existing target folder, or a partial one
  bool resume = false; ///< continue the partial folder of an interrupted run of this command
  /// Ends the note printed when a signal stops the run (the partial folder stays): how the
  /// caller's user continues it. The command line says "run the same command with --resume".
  std::string howToResume = "call writeAtlas again with AtlasOptions::resume to continue";
  /// Rank 0: called from time to time (and at the end) with the atlas's cells done (every
  /// rank, earlier runs included) and its total, from any thread but never concurrently.
  /// May throw to abort (Ctrl-C): the exception propagates; the partial folder stays.
  std::function<void(std::int64_t done, std::int64_t total)> progress;
  /// The ranks to split the cells over; null: this process alone.
  const sweep::ProcessGroup* group = nullptr;
  /// What `check` is given for each cell: the normative reference (which must outlive the
  /// call) and class of the realism numbers, a GPS limit.
  analysis::CheckOptions check;
};

/// What an atlas run did.
struct AtlasSummary {
  std::filesystem::path folder;
  std::int64_t cells = 0, feasible = 0, completed = 0, passed = 0;
  std::int64_t computed = 0;    ///< rank 0: cells computed by this run (every rank)
  std::int64_t resumed = 0;     ///< cells an interrupted run had computed
  bool alreadyFinished = false; ///< --resume on a finished atlas of this command: nothing done
  int threads = 1;              ///< threads of this process that evaluated cells
  int threadsAllowed = 1; ///< the most it could use: AtlasOptions::threads, capped at the cores
  int processes = 1;      ///< ranks
  double seconds = 0;     ///< wall time of the computation (cells) on this process
  std::string warning;    ///< non-fatal (a replaced folder that could not be deleted)
};

/// Thrown by writeAtlas (rank 0, before anything is touched) when AtlasOptions::resume meets
/// a folder another command made; the message names what differs, not the target (the
/// caller names it, as the command line's `--out DIR: --resume:`). A usage error (exit 2).
class AtlasResumeMismatch : public sweep::AtlasUsageError {
public:
  explicit AtlasResumeMismatch(std::string sentence)
      : sweep::AtlasUsageError(Input::Grid, std::move(sentence)) {}
};

/// Computes the atlas of `grid` and writes the folder `target`. Throws OutputTargetError
/// (gaitscope/io/output_target.h) or AtlasResumeMismatch before computing when the target
/// cannot be used, OutputWriteError (also for sweep::AtlasWriteError) on I/O failure,
/// AtlasPeerFailure when another rank failed, and lets exceptions of `options.progress`
/// through. On a failure or a signal after the cells started, the partial folder stays for
/// `--resume`. Collective: under MPI every rank must call it with the same grid.
AtlasSummary writeAtlas(const sweep::AtlasGrid& grid, const std::filesystem::path& target,
                        const AtlasOptions& options = {});

/// Loads the atlas folder `folder` (its atlas.vti, or the blocks of its atlas.pvd). Throws
/// AtlasUsageError (Input::Folder, naming the folder) when it is missing or not a gaitscope
/// atlas.
sweep::AtlasTable readAtlas(const std::filesystem::path& folder);

} // namespace gaitscope::views
