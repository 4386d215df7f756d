#pragma once
/// @file process_group.h
/// The processes an atlas is computed by: this process alone, or every rank of an MPI job
/// (`mpirun -np K gaitscope atlas ...`, through VTK's vtkMPIController). MPI is started only
/// by start(), which only `gaitscope atlas` calls, and only when an MPI launcher started the
/// process: every other command, and a plain `gaitscope atlas`, never touch MPI.

#include <memory>
#include <optional>
#include <string>

class vtkMultiProcessController;

namespace gaitscope::views {

class ProcessGroup {
public:
  /// True when this gaitscope was built with MPI (the CMake option GAITSCOPE_WITH_MPI).
  static bool mpiBuiltIn();
  /// This process's rank as an MPI launcher announces it in the environment (OpenMPI's
  /// OMPI_COMM_WORLD_RANK, PMI_RANK, PMIX_RANK), or nullopt when no launcher started it.
  static std::optional<int> launcherRank();
  /// The group of this process: every rank of the job when a launcher started it (MPI is
  /// initialised here), else this process alone. Throws std::runtime_error when a launcher
  /// started a gaitscope built without MPI (each copy would compute the whole atlas).
  static std::unique_ptr<ProcessGroup> start();
  /// Finalises MPI when start() initialised it.
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// VTK's controller of the job; null for a process alone.
  vtkMultiProcessController* controller() const;
  /// Processes of the job on this machine (from the launcher's environment), ≥ 1.
  int localSize() const { return localSize_; }

  /// Every rank passes its status (0 = fine); every rank gets the largest.
  int agree(int status) const;
  /// Rank 0's `text` on every rank.
  void broadcast(std::string& text) const;

private:
  struct Mpi;
  ProcessGroup();
  std::unique_ptr<Mpi> mpi_;
  int rank_ = 0;
  int size_ = 1;
  int localSize_ = 1;
};

} // namespace gaitscope::views
