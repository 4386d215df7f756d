// The processes of an atlas: MPI through VTK's vtkMPIController when a launcher started this
// process (and gaitscope was built with MPI), otherwise this process alone.
#include "gaitscope_atlas/process_group.h"

#include <charconv>
#include <cstdlib>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <vtkMultiProcessController.h>
#include <vtkSmartPointer.h>

#if GAITSCOPE_WITH_MPI
#include <vtkMPIController.h>
#endif

namespace gaitscope::views {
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

struct ProcessGroup::Mpi {
#if GAITSCOPE_WITH_MPI
  vtkSmartPointer<vtkMPIController> controller;
#endif
};

ProcessGroup::ProcessGroup() = default;

bool ProcessGroup::mpiBuiltIn() {
  return GAITSCOPE_WITH_MPI != 0;
}

std::optional<int> ProcessGroup::launcherRank() {
  // OpenMPI's mpirun, MPICH/Hydra and Slurm (PMI), PMIx-based launchers.
  return firstOf({"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"});
}

std::unique_ptr<ProcessGroup> ProcessGroup::start() {
  std::unique_ptr<ProcessGroup> group(new ProcessGroup());
  if (!launcherRank())
    return group;
#if GAITSCOPE_WITH_MPI
  group->mpi_ = std::make_unique<Mpi>();
  auto controller = vtkSmartPointer<vtkMPIController>::New();
  controller->Initialize(nullptr, nullptr);
  vtkMultiProcessController::SetGlobalController(controller);
  group->mpi_->controller = controller;
  group->rank_ = controller->GetLocalProcessId();
  group->size_ = controller->GetNumberOfProcesses();
  group->localSize_ = std::max(
      1, firstOf({"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS", "SLURM_NTASKS_PER_NODE"})
             .value_or(group->size_));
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
  if (mpi_ && mpi_->controller) {
    vtkMultiProcessController::SetGlobalController(nullptr);
    mpi_->controller->Finalize();
  }
#endif
}

vtkMultiProcessController* ProcessGroup::controller() const {
#if GAITSCOPE_WITH_MPI
  if (mpi_)
    return mpi_->controller;
#endif
  return nullptr;
}

int ProcessGroup::agree(int status) const {
  vtkMultiProcessController* c = controller();
  if (!c)
    return status;
  int result = status;
  c->AllReduce(&status, &result, 1, vtkCommunicator::MAX_OP);
  return result;
}

void ProcessGroup::broadcast(std::string& text) const {
  vtkMultiProcessController* c = controller();
  if (!c)
    return;
  vtkIdType length = static_cast<vtkIdType>(text.size());
  c->Broadcast(&length, 1, 0);
  std::vector<char> buffer(text.begin(), text.end());
  buffer.resize(static_cast<std::size_t>(length));
  if (length > 0)
    c->Broadcast(buffer.data(), length, 0);
  text.assign(buffer.begin(), buffer.end());
}

} // namespace gaitscope::views
