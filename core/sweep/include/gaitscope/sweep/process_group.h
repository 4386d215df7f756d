#pragma once
/// @file process_group.h
/// The processes an atlas is computed by: this process alone, or every rank of an MPI job
/// (`mpirun -np K gaitscope atlas ...`, MPI used directly). MPI is started only by start(),
/// which only `gaitscope atlas` calls, and only when an MPI launcher started the process:
/// every other command, and a plain `gaitscope atlas`, never touch MPI. Every MPI call of
/// gaitscope goes through this class or holds lock() (MPI_THREAD_SERIALIZED).

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace gaitscope::sweep {

class ProcessGroup {
public:
  /// True when this gaitscope was built with MPI (the CMake option GAITSCOPE_WITH_MPI).
  static bool mpiBuiltIn();
  /// This process's rank as an MPI launcher announces it in the environment (OpenMPI's
  /// OMPI_COMM_WORLD_RANK, PMI_RANK, PMIX_RANK), or nullopt when no launcher started it.
  static std::optional<int> launcherRank();
  /// The group of this process: every rank of the job when a launcher started it (MPI is
  /// initialised here), else this process alone. Throws std::runtime_error when a launcher
  /// started a gaitscope built without MPI (each copy would compute the whole atlas), or
  /// when the MPI library cannot serialise calls from several threads.
  static std::unique_ptr<ProcessGroup> start();
  /// This process alone (no MPI), for tests and library callers.
  static std::unique_ptr<ProcessGroup> alone();
  /// Finalises MPI when start() initialised it.
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// True when MPI is running (a job of one rank under mpirun included).
  bool usesMpi() const { return mpi_; }
  /// Processes of the job on this machine (from the launcher's environment), ≥ 1.
  int localSize() const { return localSize_; }

  /// Every rank passes its status (0 = fine); every rank gets the largest.
  int agree(int status) const;
  /// Rank 0's `text` on every rank.
  void broadcast(std::string& text) const;
  /// Rank 0's `values` on every rank.
  void broadcast(std::vector<std::uint64_t>& values) const;
  /// Every rank's `values`, concatenated in rank order, on rank 0 (empty elsewhere).
  std::vector<std::uint64_t> gather(const std::vector<std::uint64_t>& values) const;
  /// Held around every MPI call made from a worker thread.
  std::unique_lock<std::mutex> lock() const { return std::unique_lock(mutex_); }

private:
  ProcessGroup() = default;
  bool mpi_ = false;
  int rank_ = 0;
  int size_ = 1;
  int localSize_ = 1;
  mutable std::mutex mutex_;
};

} // namespace gaitscope::sweep
