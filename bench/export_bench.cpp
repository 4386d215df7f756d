// Export benchmarks (results in docs/performance.md, "Export throughput and memory").
//
// BM_Export: the whole `gaitscope export` work (solve, build both datasets, write both
//   .vtp files, .pvd/.csv/.mot rows, then field, trajectory and script) per frame.
// BM_BareWriterLoop: the same skeleton and body polydata of every frame, built before the
//   timing, written by one vtkXMLPolyDataWriter each with the export's settings. The ratio
//   BM_Export / BM_BareWriterLoop (frames per second) is the export's efficiency; target ≥ 0.8.
// BM_ExportPeakMemory: peak resident memory (ru_maxrss of wait4) of a child process that
//   exports 1 000 or 100 000 frames (this binary re-executed with --export-memory-probe).
#include <malloc.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include "export_body.h"
#include "export_skeleton.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope_export/export.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

extern char** environ;

namespace fs = std::filesystem;
using namespace gaitscope;

namespace {

constexpr int kThroughputCycles = 10; // 1 081 frames

GaitModel modelWithCycles(int cycles) {
  GaitParameters parameters;
  parameters.cycles = cycles;
  return GaitModel(parameters);
}

fs::path scratchFolder() {
  const fs::path root = fs::temp_directory_path() / "gaitscope-export-bench";
  fs::create_directories(root);
  return root;
}

void BM_Export(benchmark::State& state) {
  const GaitModel model = modelWithCycles(kThroughputCycles);
  const fs::path target = scratchFolder() / "export";
  fs::remove_all(target);
  int frames = 0;
  for (auto _ : state) {
    frames = views::exportWalk(model, target).frames;
    state.PauseTiming();
    fs::remove_all(target);
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations() * frames);
  state.counters["frames"] = frames;
}

/// Arguments: keep_heap_top (1 = the export's malloc setting, 0 = glibc's default trim
/// threshold); to_string (1 = serialise to memory and write once, as the export does;
/// 0 = the writer's own file output).
void BM_BareWriterLoop(benchmark::State& state) {
  const bool keepHeapTop = state.range(0) != 0;
  const bool toString = state.range(1) != 0;
  ::mallopt(M_TRIM_THRESHOLD, keepHeapTop ? 64 * 1024 * 1024 : 128 * 1024);
  const GaitModel model = modelWithCycles(kThroughputCycles);
  const std::vector<FrameData> frames = simulateWalk(model);
  std::vector<vtkSmartPointer<vtkPolyData>> skeletons;
  std::vector<vtkSmartPointer<vtkPolyData>> bodies;
  views::exporting::SkeletonDataset skeleton;
  views::exporting::BodySurfaces body(model.parameters().body);
  for (const FrameData& frame : frames) {
    skeleton.update(frame);
    body.update(frame);
    skeletons.push_back(vtkSmartPointer<vtkPolyData>::New());
    skeletons.back()->DeepCopy(skeleton.data());
    bodies.push_back(vtkSmartPointer<vtkPolyData>::New());
    bodies.back()->DeepCopy(body.data());
  }
  const fs::path folder = scratchFolder() / "bare";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  writer->SetWriteToOutputString(toString);
  auto write = [&](vtkPolyData* data, const fs::path& path) {
    writer->SetInputData(data);
    if (toString) {
      writer->Write();
      std::FILE* file = std::fopen(path.c_str(), "wb");
      const std::string& bytes = writer->GetOutputString();
      std::fwrite(bytes.data(), 1, bytes.size(), file);
      std::fclose(file);
    } else {
      writer->SetFileName(path.c_str());
      writer->Write();
    }
  };
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(folder);
    fs::create_directories(folder / "frames");
    fs::create_directories(folder / "body");
    state.ResumeTiming();
    char name[64];
    for (std::size_t i = 0; i < frames.size(); ++i) {
      std::snprintf(name, sizeof name, "frame_%06zu.vtp", i);
      write(skeletons[i], folder / "frames" / name);
      write(bodies[i], folder / "body" / name);
    }
  }
  fs::remove_all(folder);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(frames.size()));
  state.counters["frames"] = static_cast<double>(frames.size());
}

/// The child side: export `cycles` cycles into `folder`, exit 0 on success.
int runMemoryProbe(int cycles, const char* folder) {
  try {
    views::exportWalk(modelWithCycles(cycles), folder);
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "export_bench probe: %s\n", error.what());
    return 1;
  }
}

void BM_ExportPeakMemory(benchmark::State& state) {
  const int cycles = static_cast<int>(state.range(0));
  const fs::path target = scratchFolder() / ("memory-" + std::to_string(cycles));
  fs::remove_all(target);
  long peakKiB = 0;
  for (auto _ : state) {
    const std::string cyclesText = std::to_string(cycles);
    const std::string targetText = target.string();
    char* argv[] = {const_cast<char*>("/proc/self/exe"), const_cast<char*>("--export-memory-probe"),
                    const_cast<char*>(cyclesText.c_str()), const_cast<char*>(targetText.c_str()),
                    nullptr};
    pid_t child = 0;
    if (::posix_spawn(&child, "/proc/self/exe", nullptr, nullptr, argv, environ) != 0) {
      state.SkipWithError("posix_spawn failed");
      return;
    }
    int status = 0;
    rusage usage{};
    ::wait4(child, &status, 0, &usage);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError("the export child failed");
      return;
    }
    peakKiB = usage.ru_maxrss; // KiB on Linux
    state.PauseTiming();
    fs::remove_all(target);
    state.ResumeTiming();
  }
  state.counters["frames"] = 108.0 * cycles + 1.0;
  state.counters["peak_rss_MiB"] = peakKiB / 1024.0;
}

} // namespace

BENCHMARK(BM_Export)->Unit(benchmark::kMillisecond)->MinTime(5.0);
BENCHMARK(BM_BareWriterLoop)
    ->ArgNames({"keep_heap_top", "to_string"})
    ->Args({1, 1})
    ->Args({1, 0})
    ->Args({0, 0})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(5.0);
// 9 cycles = 973 frames, 926 cycles = 100 009 frames.
BENCHMARK(BM_ExportPeakMemory)->Arg(9)->Arg(926)->Unit(benchmark::kSecond)->Iterations(1);

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--export-memory-probe") == 0) {
    return runMemoryProbe(std::atoi(argv[2]), argv[3]);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
