// Atlas benchmarks (issue 11; results in docs/performance.md, "Parameter atlas").
//
// Targets, each measured against its baseline in the same run:
//   BM_CellVsSolver: one cell (evaluateAtlasCell as the command runs it: validation, the walk
//     through the streaming metrics and the realism analysis against the shipped normative
//     data, the row of values) costs at most 1.2 x the solver alone for the same frames (a
//     WalkSimulator run over the same validated model). Interleaved, CPU time.
//   BM_ThreadScaling: the 100 x 100 atlas of the default walk (10^4 cells, 3 cycles each) on
//     2 threads at least 1.7 x faster than on 1 (wall time, interleaved in one loop).
//   BM_AtlasCommand: the built `gaitscope atlas` for that atlas, on 2 threads, under 2 s wall
//     on a 2-core machine (process start, every cell, every file).
#include <benchmark/benchmark.h>

#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitscope/analysis/normative.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/solver/walk.h"
#include "gaitscope/sweep/atlas.h"
#include "gaitscope/sweep/atlas_cell.h"
#include "gaitscope_atlas/atlas.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

extern char** environ;

namespace fs = std::filesystem;
using namespace gaitscope;
using Clock = std::chrono::steady_clock;

namespace {

// 100 x 100 around the default walk, every cell feasible and walking its 3 cycles.
const std::vector<std::string> kSweeps = {"theta_max_deg=20:40:100", "step_length=0.45:0.65:100"};

/// What `check` (and so `gaitscope atlas`) gives every walk by default: the shipped normative
/// data, the class chosen by speed, realism reported and not judged; prepared once for all
/// cells, as the atlas does.
const CheckOptions& checkOptions() {
  static const NormativeReference reference = loadDefaultNormativeReference();
  static const RealismReference prepared(
      std::shared_ptr<const NormativeReference>(std::shared_ptr<const void>(), &reference));
  static const CheckOptions options = [] {
    CheckOptions o;
    o.reference = &reference;
    o.preparedReference = &prepared;
    return o;
  }();
  return options;
}

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

fs::path scratch(const char* name) {
  const fs::path folder = fs::temp_directory_path() / "gaitscope-atlas-bench";
  fs::create_directories(folder);
  return folder / name;
}

/// The solver alone: every frame of the walk of an already validated model.
int solveWalk(const GaitModel& model) {
  WalkSimulator walk(model);
  int frames = 1;
  while (!walk.finished()) {
    benchmark::DoNotOptimize(walk.advance().joints.data());
    ++frames;
  }
  return frames;
}

void BM_Cell(benchmark::State& state) {
  const GaitParameters parameters;
  std::vector<double> values(atlasValueColumns().size());
  for (auto _ : state) {
    const AtlasCellText text = evaluateAtlasCell(parameters, values, checkOptions());
    benchmark::DoNotOptimize(text.problem.data());
    benchmark::DoNotOptimize(values.data());
  }
}
BENCHMARK(BM_Cell)->Unit(benchmark::kMicrosecond);

void BM_Solver(benchmark::State& state) {
  const GaitModel model{GaitParameters{}};
  for (auto _ : state)
    benchmark::DoNotOptimize(solveWalk(model));
}
BENCHMARK(BM_Solver)->Unit(benchmark::kMicrosecond);

/// Cells and solver runs alternating in batches (CPU time), so drift hits both alike.
void BM_CellVsSolver(benchmark::State& state) {
  constexpr int kBatch = 200;
  const GaitParameters parameters;
  const GaitModel model(parameters);
  std::vector<double> values(atlasValueColumns().size());
  double cellSeconds = 0.0, solverSeconds = 0.0;
  long batches = 0;
  for (auto _ : state) {
    double start = cpuSeconds();
    for (int i = 0; i < kBatch; ++i) {
      benchmark::DoNotOptimize(
          evaluateAtlasCell(parameters, values, checkOptions()).problem.data());
      benchmark::DoNotOptimize(values.data());
    }
    cellSeconds += cpuSeconds() - start;
    start = cpuSeconds();
    for (int i = 0; i < kBatch; ++i)
      benchmark::DoNotOptimize(solveWalk(model));
    solverSeconds += cpuSeconds() - start;
    ++batches;
  }
  const double cell = cellSeconds / (batches * kBatch), solver = solverSeconds / (batches * kBatch);
  state.counters["cell_us"] = 1e6 * cell;
  state.counters["solver_us"] = 1e6 * solver;
  state.counters["ratio"] = cell / solver;
  state.counters["target_met"] = cell / solver <= 1.2 ? 1.0 : 0.0;
}
BENCHMARK(BM_CellVsSolver)->Unit(benchmark::kMillisecond)->MinTime(2.0);

/// One in-process run of the 100 x 100 atlas: wall time, the cells' wall time (the parallel
/// part), and the process's CPU time (every thread).
struct AtlasRun {
  double wall = 0.0, cellsWall = 0.0, cpu = 0.0;
};

AtlasRun runAtlas(int threads) {
  const AtlasGrid grid(GaitParameters{}, parseSweeps(kSweeps));
  views::AtlasOptions options;
  options.threads = threads;
  options.force = true;
  options.check = checkOptions();
  const double cpuStart = cpuSeconds();
  const auto start = Clock::now();
  const views::AtlasSummary summary = views::writeAtlas(grid, scratch("atlas"), options);
  AtlasRun run;
  run.wall = std::chrono::duration<double>(Clock::now() - start).count();
  run.cpu = cpuSeconds() - cpuStart;
  run.cellsWall = summary.seconds;
  if (summary.passed != 10000 || summary.threads != threads)
    throw std::runtime_error("the benchmark atlas should have 10000 passing cells");
  return run;
}

double atlasWallSeconds(int threads) {
  return runAtlas(threads).wall;
}

/// The whole atlas (cells and files) in process, on `threads` threads, wall time.
void BM_Atlas(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state)
    state.SetIterationTime(atlasWallSeconds(threads));
  state.counters["cells_per_s"] =
      benchmark::Counter(1e4 * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Atlas)->Arg(1)->Arg(2)->UseManualTime()->Unit(benchmark::kMillisecond);

/// 1 and 2 threads alternating in one loop: the speed-up is measured in the same moments.
/// Also published, for a machine shared with other work (where a process rarely gets both
/// cores): the cells' own speed-up, the serial share of a 1-thread run (files, set-up), the
/// CPU the 2-thread run spends over the 1-thread run (parallel overhead), and the speed-up
/// Amdahl's law gives on two free cores from those.
void BM_ThreadScaling(benchmark::State& state) {
  AtlasRun one, two;
  long rounds = 0;
  const auto add = [](AtlasRun& sum, const AtlasRun& run) {
    sum.wall += run.wall;
    sum.cellsWall += run.cellsWall;
    sum.cpu += run.cpu;
  };
  for (auto _ : state) {
    if (rounds % 2 == 0) {
      add(one, runAtlas(1));
      add(two, runAtlas(2));
    } else {
      add(two, runAtlas(2));
      add(one, runAtlas(1));
    }
    ++rounds;
  }
  const double serial = (one.wall - one.cellsWall) / one.wall;
  const double overhead = two.cpu / one.cpu;
  state.counters["one_thread_s"] = one.wall / rounds;
  state.counters["two_threads_s"] = two.wall / rounds;
  state.counters["speedup"] = one.wall / two.wall;
  state.counters["cells_speedup"] = one.cellsWall / two.cellsWall;
  state.counters["serial_share"] = serial;
  state.counters["cpu_2_over_1"] = overhead;
  state.counters["amdahl_2_cores"] = 1.0 / (serial + (1.0 - serial) * overhead / 2.0);
  state.counters["target_met"] = one.wall / two.wall >= 1.7 ? 1.0 : 0.0;
}
BENCHMARK(BM_ThreadScaling)->Unit(benchmark::kMillisecond)->Iterations(4);

/// The built command end to end (process start, cells, files), wall time.
void BM_AtlasCommand(benchmark::State& state) {
  const std::string exe =
      std::getenv("GAITSCOPE_BENCH_EXE") ? std::getenv("GAITSCOPE_BENCH_EXE") : GAITSCOPE_EXE;
  const std::string out = scratch("command").string();
  std::vector<std::string> args = {exe,     "atlas", "--threads", "2",
                                   "--out", out,     "--force",   "--quiet"};
  for (const std::string& sweep : kSweeps) {
    args.push_back("--sweep");
    args.push_back(sweep);
  }
  std::vector<char*> argv;
  for (std::string& arg : args)
    argv.push_back(arg.data());
  argv.push_back(nullptr);
  double total = 0.0;
  for (auto _ : state) {
    const auto start = Clock::now();
    pid_t pid = 0;
    if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
      throw std::runtime_error("cannot run " + exe);
    int status = 0;
    waitpid(pid, &status, 0);
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      throw std::runtime_error("gaitscope atlas failed");
    state.SetIterationTime(seconds);
    total += seconds;
  }
  const double mean = total / double(state.iterations());
  state.counters["wall_s"] = mean;
  state.counters["target_met"] = mean < 2.0 ? 1.0 : 0.0;
}
BENCHMARK(BM_AtlasCommand)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

} // namespace

BENCHMARK_MAIN();
