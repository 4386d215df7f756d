// gaitscope::views::writeAtlas: the folder appears atomically (views' OutputFolder);
// under MPI each rank computes and writes its piece, rank 0 gathers the cells and writes
// the merged files. Every step that can fail on one rank ends with an agreement, so that
// no rank waits forever for a rank that gave up.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <fstream>
#include <limits>

#include <tbb/info.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#include <vtkExtentTranslator.h>
#include <vtkImageData.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>

#include "atlas_compute.h"
#include "atlas_dataset.h"
#include "atlas_files.h"
#include "gaitscope/io/output_target.h"
#include "gaitscope_atlas/atlas.h"
#include "gaitscope_atlas/process_group.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

namespace fs = std::filesystem;

namespace gaitscope::views {
namespace {

using namespace atlas_detail;
using Clock = std::chrono::steady_clock;

/// The rank's piece of the whole extent: VTK's block split (in cells, so neighbouring
/// pieces share their boundary points, as ParaView's readers expect).
Extent pieceExtent(const Extent& whole, int piece, int pieces) {
  if (pieces <= 1)
    return whole;
  int wholeExtent[6], extent[6];
  std::copy(whole.begin(), whole.end(), wholeExtent);
  vtkNew<vtkExtentTranslator> translator;
  if (!translator->PieceToExtentThreadSafe(piece, pieces, 0, wholeExtent, extent,
                                           vtkExtentTranslator::BLOCK_MODE, 0))
    return {0, -1, 0, -1, 0, -1};
  return {extent[0], extent[1], extent[2], extent[3], extent[4], extent[5]};
}

/// The threads a process runs on: `requested`, at most the cores oneTBB may use (more would
/// only make oneTBB print its own warning and run fewer); 0: those cores shared by the
/// machine's ranks.
int allowedThreads(int requested, const ProcessGroup* group) {
  const int cores = std::max(1, tbb::info::default_concurrency());
  if (requested > 0)
    return std::min(requested, cores);
  return std::max(1, cores / (group ? group->localSize() : 1));
}

/// Runs `step`; on every rank, fails when it failed on any rank (this rank's own exception
/// first, else AtlasPeerFailure, which says whether the failure was the output target's).
template <typename Step> void together(const ProcessGroup* group, const char* what, Step&& step) {
  std::exception_ptr failure;
  int status = 0; // 1: a run-time failure, 2: the output target cannot be used
  try {
    step();
  } catch (const OutputTargetError&) {
    failure = std::current_exception();
    status = 2;
  } catch (...) {
    failure = std::current_exception();
    status = 1;
  }
  const int worst = group ? group->agree(status) : status;
  if (failure)
    std::rethrow_exception(failure);
  if (worst != 0)
    throw AtlasPeerFailure(std::string("another MPI process failed ") + what +
                               " (it printed why); nothing was written",
                           worst == 2);
}

/// Rank 0 receives every rank's piece and assembles the whole atlas in cell order (MPI only).
AtlasPiece gatherPieces(const AtlasGrid& grid, const AtlasPiece& own, const ProcessGroup* group) {
  vtkMultiProcessController* controller = group->controller();
  const int ranks = controller->GetNumberOfProcesses();
  const bool root = controller->GetLocalProcessId() == 0;
  const std::size_t columns = atlasValueColumns().size();

  std::vector<int> extents(root ? 6 * ranks : 0);
  controller->Gather(own.extent.data(), extents.data(), 6, 0);

  std::string texts; // key '\0' problem '\0' per cell
  for (const AtlasCellText& text : own.texts) {
    texts += text.problemKey;
    texts += '\0';
    texts += text.problem;
    texts += '\0';
  }
  const auto gatherLengths = [&](vtkIdType length) {
    std::vector<vtkIdType> lengths(root ? ranks : 0);
    controller->Gather(&length, lengths.data(), 1, 0);
    std::vector<vtkIdType> offsets(lengths.size(), 0);
    for (std::size_t r = 1; r < lengths.size(); ++r)
      offsets[r] = offsets[r - 1] + lengths[r - 1];
    return std::make_pair(lengths, offsets);
  };
  auto [valueLengths, valueOffsets] = gatherLengths(static_cast<vtkIdType>(own.values.size()));
  auto [textLengths, textOffsets] = gatherLengths(static_cast<vtkIdType>(texts.size()));
  std::vector<double> values(root ? valueOffsets.back() + valueLengths.back() : 0);
  std::vector<char> text(root ? textOffsets.back() + textLengths.back() : 0);
  controller->GatherV(own.values.data(), values.data(), static_cast<vtkIdType>(own.values.size()),
                      valueLengths.data(), valueOffsets.data(), 0);
  controller->GatherV(texts.data(), text.data(), static_cast<vtkIdType>(texts.size()),
                      textLengths.data(), textOffsets.data(), 0);
  if (!root)
    return {};

  AtlasPiece whole;
  whole.extent = wholeExtent(grid);
  whole.values.assign(static_cast<std::size_t>(grid.cellCount()) * columns,
                      std::numeric_limits<double>::quiet_NaN());
  whole.texts.resize(static_cast<std::size_t>(grid.cellCount()));
  for (int r = 0; r < ranks; ++r) {
    const Extent extent{extents[6 * r],     extents[6 * r + 1], extents[6 * r + 2],
                        extents[6 * r + 3], extents[6 * r + 4], extents[6 * r + 5]};
    const char* cursor = text.data() + textOffsets[r];
    // Points shared by neighbouring pieces were computed by both, with the same result.
    for (std::int64_t local = 0; local < pointCount(extent); ++local) {
      const auto cell = static_cast<std::size_t>(cellOf(grid, extent, local));
      std::copy_n(values.data() + valueOffsets[r] + local * static_cast<std::int64_t>(columns),
                  columns, whole.values.data() + cell * columns);
      whole.texts[cell].problemKey = cursor;
      cursor += whole.texts[cell].problemKey.size() + 1;
      whole.texts[cell].problem = cursor;
      cursor += whole.texts[cell].problem.size() + 1;
    }
  }
  return whole;
}

/// Fails (on every rank, before any cell is computed) when a rank cannot write into the
/// staging folder: the ranks must share a file system.
void probeWritable(const fs::path& folder, int rank) {
  const fs::path probe = folder / (".probe-" + std::to_string(rank));
  std::ofstream(probe) << rank;
  std::error_code error;
  if (!fs::exists(probe, error))
    throw OutputWriteError("MPI process " + std::to_string(rank) + " cannot write into " +
                           folder.string() +
                           ": every process must see the output folder (a shared file system)");
  fs::remove(probe, error);
}

} // namespace

AtlasSummary writeAtlas(const AtlasGrid& grid, const fs::path& target,
                        const AtlasOptions& options) {
  const ProcessGroup* group = options.group;
  const int rank = group ? group->rank() : 0;
  const int ranks = group ? group->size() : 1;
  const bool root = rank == 0;

  std::unique_ptr<OutputFolder> folder;
  std::string staging;
  together(group, "to create the output folder", [&] {
    if (root) {
      folder = std::make_unique<OutputFolder>(target, options.force ? ExistingFolder::Replace
                                                                    : ExistingFolder::Refuse);
      staging = folder->path().string();
      fs::create_directory(folder->path() / "atlas");
    }
  });
  if (group)
    group->broadcast(staging);

  together(group, "to write into the output folder",
           [&] { probeWritable(fs::path(staging) / "atlas", rank); });

  AtlasSummary summary;
  summary.threadsAllowed = allowedThreads(options.threads, group);
  summary.processes = ranks;
  const Extent whole = wholeExtent(grid);
  AtlasPiece piece;
  const auto started = Clock::now();
  together(group, "while computing its cells", [&] {
    piece = computePiece(grid, pieceExtent(whole, rank, ranks), summary.threadsAllowed,
                         options.progress, options.check);
  });
  summary.threads = std::max(1, piece.threads);
  summary.seconds = std::chrono::duration<double>(Clock::now() - started).count();

  // The files are the serial part of a run: the independent ones are written side by side
  // (on the --threads threads). VTK's parallel writer talks to the other ranks, so under MPI
  // it runs alone on this thread.
  const fs::path pvti = fs::path(staging) / "atlas.pvti";
  const auto writePiece = [&] {
    if (!writeAtlasPieces(pvti, makeAtlasImage(grid, piece, false), whole,
                          group ? group->controller() : nullptr, rank, ranks))
      throw OutputWriteError("cannot write this process's piece of " + pvti.string());
  };
  const auto writeMerged = [&](const AtlasPiece& all, bool withPiece) {
    tbb::task_arena arena(summary.threadsAllowed);
    arena.execute([&] {
      tbb::task_group files;
      if (withPiece)
        files.run(writePiece);
      files.run([&] { writeAtlasCsv(folder->path() / "atlas.csv", grid, all); });
      files.run([&] {
        writeAtlasImage(folder->path() / "atlas.vti", makeAtlasImage(grid, all, true));
        writeAtlasReadme(folder->path() / "README.txt", grid, all, options.check);
        writeAtlasParaViewScript(folder->path() / "open_in_paraview.py", grid, all);
      });
      files.wait();
    });
    summary.warning = folder->commit();
    summary.folder = folder->target();
  };

  AtlasPiece gathered;
  if (ranks == 1) {
    together(group, "to write the atlas", [&] { writeMerged(piece, true); });
  } else {
    together(group, "to write its piece", writePiece);
    gathered = gatherPieces(grid, piece, group);
    together(group, "to write the atlas", [&] {
      if (root)
        writeMerged(gathered, false);
    });
  }

  const AtlasPiece& counted = root && ranks > 1 ? gathered : piece;
  const std::size_t columns = atlasValueColumns().size();
  summary.cells = static_cast<std::int64_t>(counted.texts.size());
  for (std::size_t cell = 0; cell < counted.texts.size(); ++cell) {
    summary.feasible += counted.values[cell * columns + kFeasibleColumn] != 0.0;
    summary.completed += counted.values[cell * columns + kCompletedColumn] != 0.0;
    summary.passed += counted.values[cell * columns + kPassedColumn] != 0.0;
  }
  return summary;
}

} // namespace gaitscope::views
