// The processes of an atlas: MPI (used directly, MPI_THREAD_SERIALIZED) when a launcher
// started this process and gaitscope was built with MPI, otherwise this process alone.
#include "gaitscope/sweep/process_group.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <initializer_list>
#include <stdexcept>
#include <string_view>

#if GAITSCOPE_WITH_MPI
#include <mpi.h>
#endif

namespace gaitscope::sweep {
namespace {

std::optional<int> environmentInteger(const char* name) {
  const char* text = std::getenv(name);
  if (!text || !*text)
    return std::nullopt;
  int value = 0;
  const std::string_view view(text);
  const auto [end, error] = std::from_chars(view.data(), view.data() + view.size(), value);
  if (error != std::errc() || end != view.data() + view.size())
    return std::nullopt;
  return value;
}

std::optional<int> firstOf(std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (const auto value = environmentInteger(name))
      return value;
  return std::nullopt;
}

} // namespace

bool ProcessGroup::mpiBuiltIn() {
  return GAITSCOPE_WITH_MPI != 0;
}

std::optional<int> ProcessGroup::launcherRank() {
  // OpenMPI's mpirun, MPICH/Hydra and Slurm (PMI), PMIx-based launchers.
  return firstOf({"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"});
}

std::unique_ptr<ProcessGroup> ProcessGroup::alone() {
  return std::unique_ptr<ProcessGroup>(new ProcessGroup());
}

std::unique_ptr<ProcessGroup> ProcessGroup::start() {
  std::unique_ptr<ProcessGroup> group(new ProcessGroup());
  if (!launcherRank())
    return group;
#if GAITSCOPE_WITH_MPI
  int provided = MPI_THREAD_SINGLE;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  group->mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &group->rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &group->size_);
  group->localSize_ = std::max(
      1, firstOf({"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS", "SLURM_NTASKS_PER_NODE"})
             .value_or(group->size_));
  if (provided < MPI_THREAD_SERIALIZED)
    throw std::runtime_error("the MPI library offers thread level " + std::to_string(provided) +
                             "; the atlas needs MPI_THREAD_SERIALIZED (its threads take turns "
                             "to talk to the other ranks)");
  return group;
#else
  const auto size = firstOf({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"});
  if (size.value_or(2) > 1)
    throw std::runtime_error(
        "this gaitscope was built without MPI (GAITSCOPE_WITH_MPI=OFF), but an MPI launcher "
        "started it: every process would compute the whole atlas into the same folder; run it "
        "without mpirun, or rebuild with MPI");
  return group;
#endif
}

ProcessGroup::~ProcessGroup() {
#if GAITSCOPE_WITH_MPI
  if (mpi_) {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized)
      MPI_Finalize();
  }
#endif
}

int ProcessGroup::agree(int status) const {
#if GAITSCOPE_WITH_MPI
  if (mpi_) {
    int result = status;
    auto held = lock();
    MPI_Allreduce(&status, &result, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return result;
  }
#endif
  return status;
}

void ProcessGroup::broadcast(std::string& text) const {
#if GAITSCOPE_WITH_MPI
  if (!mpi_)
    return;
  auto held = lock();
  std::uint64_t length = text.size();
  MPI_Bcast(&length, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  text.resize(length);
  if (length > 0)
    MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD);
#else
  (void)text;
#endif
}

void ProcessGroup::broadcast(std::vector<std::uint64_t>& values) const {
#if GAITSCOPE_WITH_MPI
  if (!mpi_)
    return;
  auto held = lock();
  std::uint64_t length = values.size();
  MPI_Bcast(&length, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  values.resize(length);
  // In slices: MPI counts are ints.
  constexpr std::size_t kSlice = 1u << 26;
  for (std::size_t at = 0; at < length; at += kSlice)
    MPI_Bcast(values.data() + at, static_cast<int>(std::min<std::size_t>(kSlice, length - at)),
              MPI_UINT64_T, 0, MPI_COMM_WORLD);
#else
  (void)values;
#endif
}

std::vector<std::uint64_t> ProcessGroup::gather(const std::vector<std::uint64_t>& values) const {
#if GAITSCOPE_WITH_MPI
  if (mpi_) {
    auto held = lock();
    int count = static_cast<int>(values.size());
    std::vector<int> counts(rank_ == 0 ? size_ : 0), offsets(counts.size(), 0);
    MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::size_t total = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) {
      offsets[r] = static_cast<int>(total);
      total += static_cast<std::size_t>(counts[r]);
    }
    std::vector<std::uint64_t> all(total);
    MPI_Gatherv(values.data(), count, MPI_UINT64_T, all.data(), counts.data(), offsets.data(),
                MPI_UINT64_T, 0, MPI_COMM_WORLD);
    return all;
  }
#endif
  return values;
}

} // namespace gaitscope::sweep
