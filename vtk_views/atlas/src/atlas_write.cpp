// gaitscope::views::writeAtlas: the folder is staged as `.NAME.partial` (kept across
// interrupts, to be resumed), the cells are computed by gaitscope::sweep into its record
// files, then every rank writes its share of the files from the records (rank 0 the CSV,
// atlas.vti, the texts; each rank its .pvti piece or its blocks) and rank 0 moves the folder
// into place. Every step that can fail on one rank ends with an agreement, so that no rank
// waits forever for a rank that gave up.
#include <algorithm>
#include <fstream>
#include <sstream>

#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#include <vtkExtentTranslator.h>
#include <vtkNew.h>

#include "atlas_dataset.h"
#include "atlas_files.h"
#include "gaitscope/io/output_target.h"
#include "gaitscope/io/signal_cleanup.h"
#include "gaitscope/sweep/atlas_run.h"
#include "gaitscope/sweep/process_group.h"
#include "gaitscope_atlas/atlas.h"

using namespace gaitscope::params;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

namespace fs = std::filesystem;

namespace gaitscope::views {
namespace {

using namespace atlas_detail;

constexpr const char* kRunFile = "atlas.run";
constexpr const char* kCellsFolder = "cells";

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

bool isUsage(std::exception_ptr failure) {
  try {
    std::rethrow_exception(failure);
  } catch (const OutputTargetError&) {
    return true;
  } catch (const AtlasUsageError&) {
    return true;
  } catch (...) {
    return false;
  }
}

/// `step`, with the sweep's I/O errors as views' (OutputWriteError).
template <typename Step> void asOutputErrors(Step&& step) {
  try {
    step();
  } catch (const AtlasWriteError& e) {
    throw OutputWriteError(e.what());
  }
}

std::string quoted(const fs::path& path) {
  return "'" + path.string() + "'";
}

std::optional<std::string> readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeTextFile(const fs::path& path, const std::string& text) {
  const fs::path temporary = path.string() + ".new";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out)
      throw OutputWriteError("cannot write " + temporary.string());
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error)
    throw OutputWriteError("cannot write " + path.string() + ": " + error.message());
}

std::string joined(const std::vector<std::string>& parts) {
  std::string text;
  for (const std::string& part : parts)
    text += (text.empty() ? "" : "; ") + part;
  return text;
}

/// Rank 0, before anything is touched: checks what resuming (or not) finds there and
/// returns true when the atlas is already finished.
bool checkExisting(const fs::path& target, const std::string& runText, const AtlasOptions& o) {
  const fs::path partial = keptStagingFolder(target);
  const fs::path resolved = resolvedOutputFolder(target);
  std::error_code error;
  const bool partialThere = fs::exists(fs::symlink_status(partial, error));
  const bool targetThere = fs::is_directory(resolved, error);
  if (o.resume && !o.force && targetThere && !partialThere) {
    const auto there = readText(resolved / kRunFile);
    if (!there)
      throw AtlasResumeMismatch("the folder has no " + std::string(kRunFile) +
                                ", so no gaitscope atlas run made it; nothing was changed");
    const auto differences = atlasRunDifferences(*there, runText);
    if (!differences.empty())
      throw AtlasResumeMismatch("the atlas there was made by another command (" +
                                joined(differences) + "); nothing was changed");
    return true;
  }
  if (!partialThere)
    return false;
  if (!fs::is_directory(fs::symlink_status(partial, error)))
    throw OutputTargetError(quoted(partial) + ": exists and is not the folder of a partial atlas; "
                                              "not touching it (remove it)");
  if (o.resume) {
    if (const auto there = readText(partial / kRunFile)) {
      const auto differences = atlasRunDifferences(*there, runText);
      if (!differences.empty())
        throw AtlasResumeMismatch("the partial atlas " + quoted(partial) +
                                  " was made by another command (" + joined(differences) +
                                  "); nothing was changed");
    }
    return false;
  }
  if (!o.force)
    throw OutputTargetError(quoted(partial) + ": a partial atlas of an interrupted run is there",
                            OutputTargetError::Remedy::ResumeOrReplace);
  fs::remove_all(partial, error);
  if (error)
    throw OutputWriteError("cannot remove " + partial.string() + ": " + error.message());
  return false;
}

} // namespace

AtlasSummary writeAtlas(const AtlasGrid& grid, const fs::path& target,
                        const AtlasOptions& options) {
  const ProcessGroup* group = options.group;
  const int rank = group ? group->rank() : 0;
  const int ranks = group ? group->size() : 1;
  const bool root = rank == 0;
  const std::string runText = atlasRunText(grid, options.check);

  // 1. The folder: what is there, then the staging folder with atlas.run.
  std::unique_ptr<OutputFolder> folder;
  std::optional<SignalNote> note; // a signal keeps the partial folder: say how to go on
  std::string staging, finished = "0";
  atlasTogether(
      group, "to create the output folder",
      [&] {
        if (!root)
          return;
        if (checkExisting(target, runText, options)) {
          finished[0] = '1'; // (not = "1": GCC 12 warns falsely, -Wrestrict)
          return;
        }
        // The note before the staging folder exists: a signal never leaves one unannounced.
        note.emplace("the atlas computed so far is kept in " + keptStagingFolder(target).string() +
                     ": " + options.howToResume);
        folder = std::make_unique<OutputFolder>(
            target, options.force ? ExistingFolder::Replace : ExistingFolder::Refuse,
            OutputFolder::Staging::Kept);
        staging = folder->path().string();
        if (readText(folder->path() / kRunFile) != runText)
          writeTextFile(folder->path() / kRunFile, runText);
      },
      isUsage);
  if (group) {
    group->broadcast(staging);
    group->broadcast(finished);
  }
  AtlasSummary summary;
  summary.processes = ranks;
  summary.cells = grid.cellCount();
  if (finished == "1") {
    summary.alreadyFinished = true;
    summary.folder = target;
    return summary;
  }

  // 2. The cells.
  AtlasComputeOptions compute;
  compute.threads = options.threads;
  compute.progress = options.progress;
  compute.group = group;
  compute.check = options.check;
  std::optional<AtlasComputeResult> result;
  asOutputErrors(
      [&] { result.emplace(computeAtlasCells(grid, fs::path(staging) / kCellsFolder, compute)); });
  const AtlasCellStore& store = result->store;
  summary.threads = result->threads;
  summary.threadsAllowed = result->threadsAllowed;
  summary.seconds = result->seconds;
  summary.computed = result->computedCells;
  summary.resumed = result->resumedCells;

  // 3. The files, from the records, on every rank's threads: rank 0 atlas.csv; the last rank
  // atlas.vti, atlas.pvti (or atlas.pvd), README.txt and open_in_paraview.py, so that two
  // ranks share about equally the files only one writes; each rank its piece of atlas.pvti
  // or its share of the blocks.
  const fs::path folderPath(staging);
  const int lastRank = ranks - 1;
  const bool blocks = grid.axes().size() > static_cast<std::size_t>(kMaxImageAxes);
  atlasTogether(group, "to prepare the atlas's files", [&] {
    if (!root)
      return;
    std::error_code error;
    for (const char* sub : {"atlas", "blocks"}) {
      fs::remove_all(folderPath / sub, error);
      if (error)
        throw OutputWriteError("cannot remove " + (folderPath / sub).string() + ": " +
                               error.message());
    }
    fs::create_directory(folderPath / (blocks ? "blocks" : "atlas"), error);
    if (error)
      throw OutputWriteError("cannot create a folder in " + staging + ": " + error.message());
  });
  AtlasCounts counts;
  atlasTogether(group, "to write the atlas", [&] {
    asOutputErrors([&] {
      tbb::task_arena arena(std::max(1, summary.threadsAllowed));
      arena.execute([&] {
        tbb::task_group files;
        if (root)
          files.run([&] {
            writeAtlasCsv(folderPath / "atlas.csv", grid, store);
            counts = countAtlasCells(store); // for the summary: the chunks are in memory now
          });
        if (rank == lastRank)
          files.run([&] {
            writeAtlasReadme(folderPath / "README.txt", grid, countAtlasCells(store),
                             options.check);
            writeAtlasParaViewScript(folderPath / "open_in_paraview.py", grid, store);
            if (blocks)
              writeAtlasCollection(folderPath / "atlas.pvd", grid);
          });
        const Extent whole = wholeExtent(grid);
        if (!blocks) {
          if (rank == lastRank)
            files.run([&] {
              writeVti(folderPath / "atlas.vti", atlasImage(grid, store, whole, 0, true));
              std::vector<PvtiPiece> pieces;
              for (int r = 0; r < ranks; ++r)
                pieces.push_back(
                    {pieceExtent(whole, r, ranks), "atlas/atlas_" + std::to_string(r) + ".vti"});
              writePvti(folderPath / "atlas.pvti", whole, atlasImage(grid, store, whole, 0, false),
                        pieces);
            });
          files.run([&] {
            writeVti(folderPath / "atlas" / ("atlas_" + std::to_string(rank) + ".vti"),
                     atlasImage(grid, store, pieceExtent(whole, rank, ranks), 0, false));
          });
        } else {
          for (std::int64_t block = rank; block < blockCount(grid); block += ranks)
            files.run([&, block] {
              writeVti(folderPath / atlasBlockFile(grid, block),
                       atlasImage(grid, store, whole, block, true));
            });
        }
        files.wait();
      });
    });
  });

  // 4. Rank 0 drops the records and moves the folder into place.
  atlasTogether(group, "to finish the atlas", [&] {
    if (!root)
      return;
    std::error_code error;
    fs::remove_all(folderPath / kCellsFolder, error);
    summary.warning = folder->commit();
    summary.folder = folder->target();
  });
  summary.feasible = counts.feasible;
  summary.completed = counts.completed;
  summary.passed = counts.passed;
  return summary;
}

} // namespace gaitscope::views
