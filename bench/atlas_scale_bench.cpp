// Atlas at cluster scale (issue 21; results in docs/performance.md, "Atlas at scale").
//
// Targets, each measured against its baseline in the same run:
//   BM_RankScaling: `mpirun -np K gaitscope atlas --threads 1` on the half-infeasible sweep
//     (step_length 0.3-1.3 m x theta_max_deg 20-40 deg, 100 x 100 cells: the feasible cells,
//     ~100 x dearer, lie in one corner), K = 1, 2, 4 (4 oversubscribed on 2 cores),
//     interleaved, net of mpirun's start-up (a 1-cell atlas under the same mpirun): 2 ranks
//     at least 1.8 x one rank.
//   BM_WeakScaling: K = 1, 2, 4 ranks on 5000 x K cells of the same ranges (written down).
//   BM_AtlasMemory: the largest resident set of `gaitscope atlas` (every thread, every file)
//     at 10^6 and 4 x 10^6 one-cycle cells: at most 256 MB each, the larger at most 1.2 x the
//     smaller.
#include <benchmark/benchmark.h>

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string exe() {
  const char* given = std::getenv("GAITSCOPE_BENCH_EXE");
  return given ? given : GAITSCOPE_EXE;
}

fs::path scratch(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / "gaitscope-atlas-scale-bench";
  fs::create_directories(folder);
  return folder / name;
}

struct Run {
  double seconds = 0;
  long maxResidentKb = 0; ///< of the largest process (the command, or one rank)
};

/// Runs `args` (argv[0] found on PATH), waits, returns its wall time and its largest
/// resident set (wait4's ru_maxrss of that process).
Run spawnAndWait(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& arg : args)
    argv.push_back(arg.data());
  argv.push_back(nullptr);
  const auto start = Clock::now();
  pid_t pid = 0;
  if (posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot run " + args[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  Run run;
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  run.maxResidentKb = usage.ru_maxrss;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(args[0] + " failed");
  return run;
}

std::vector<std::string> mpirun(int ranks) {
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  return {"mpirun", "--oversubscribe", "--bind-to", "none", "-np", std::to_string(ranks)};
}

std::vector<std::string> atlasArgs(const std::vector<std::string>& sweeps, const fs::path& out,
                                   int threads) {
  std::vector<std::string> args = {exe(),     "atlas",   "--out",     out.string(),
                                   "--force", "--quiet", "--threads", std::to_string(threads)};
  for (const std::string& sweep : sweeps) {
    args.push_back("--sweep");
    args.push_back(sweep);
  }
  return args;
}

const std::vector<std::string> kHalfInfeasible = {"step_length=0.3:1.3:300",
                                                  "theta_max_deg=20:40:200"};

double underMpirun(int ranks, const std::vector<std::string>& sweeps) {
  std::vector<std::string> args = mpirun(ranks);
  for (const std::string& arg : atlasArgs(sweeps, scratch("ranks"), 1))
    args.push_back(arg);
  return spawnAndWait(args).seconds;
}

void BM_RankScaling(benchmark::State& state) {
  std::map<int, double> seconds, startup;
  const std::vector<int> ranks = {1, 2, 4};
  for (auto _ : state)
    for (int k : ranks) { // interleaved: drift of the machine's load hits every K alike
      startup[k] += underMpirun(k, {"step_length=0.5:0.5:1"});
      seconds[k] += underMpirun(k, kHalfInfeasible);
    }
  const double n = double(state.iterations());
  for (int k : ranks) {
    state.counters["ranks_" + std::to_string(k) + "_s"] = seconds[k] / n;
    state.counters["startup_" + std::to_string(k) + "_s"] = startup[k] / n;
  }
  const auto net = [&](int k) { return (seconds[k] - startup[k]) / n; };
  state.counters["speedup_2"] = net(1) / net(2);
  state.counters["speedup_4_oversubscribed"] = net(1) / net(4);
  state.counters["target_met"] = net(1) / net(2) >= 1.8 ? 1.0 : 0.0;
}
BENCHMARK(BM_RankScaling)->Unit(benchmark::kMillisecond)->Iterations(5);

/// Weak scaling: K ranks of 1 thread on 5000 x K cells of the same half-infeasible ranges
/// (step_length in 50 x K values), so each rank has the same work; net of mpirun's start-up.
void BM_WeakScaling(benchmark::State& state) {
  std::map<int, double> seconds, startup;
  const std::vector<int> ranks = {1, 2, 4};
  for (auto _ : state)
    for (int k : ranks) {
      startup[k] += underMpirun(k, {"step_length=0.5:0.5:1"});
      seconds[k] += underMpirun(
          k, {"step_length=0.3:1.3:" + std::to_string(50 * k), "theta_max_deg=20:40:100"});
    }
  const double n = double(state.iterations());
  for (int k : ranks) {
    state.counters["cells_" + std::to_string(k)] = 5000.0 * k;
    state.counters["net_" + std::to_string(k) + "_s"] = (seconds[k] - startup[k]) / n;
  }
}
BENCHMARK(BM_WeakScaling)->Unit(benchmark::kMillisecond)->Iterations(3);

/// One-cycle walks over 1000 x N cells of the default walk's neighbourhood.
Run memoryRun(int thousands) {
  std::vector<std::string> args =
      atlasArgs({"theta_max_deg=20:40:1000", "step_length=0.45:0.65:" + std::to_string(thousands)},
                scratch("memory"), 2);
  args.insert(args.end(), {"--set", "cycles=1"}); // one-cycle walks, as the issue measured
  return spawnAndWait(args);
}

void BM_AtlasMemory(benchmark::State& state) {
  Run small, large;
  for (auto _ : state) {
    small = memoryRun(1000);
    large = memoryRun(4000);
  }
  state.counters["rss_1e6_MB"] = small.maxResidentKb / 1024.0;
  state.counters["rss_4e6_MB"] = large.maxResidentKb / 1024.0;
  state.counters["seconds_1e6"] = small.seconds;
  state.counters["seconds_4e6"] = large.seconds;
  state.counters["ratio"] = double(large.maxResidentKb) / double(small.maxResidentKb);
  state.counters["target_met"] = large.maxResidentKb <= 256 * 1024 &&
                                         small.maxResidentKb <= 256 * 1024 &&
                                         large.maxResidentKb <= 1.2 * small.maxResidentKb
                                     ? 1.0
                                     : 0.0;
}
BENCHMARK(BM_AtlasMemory)->Unit(benchmark::kSecond)->Iterations(1);

} // namespace

BENCHMARK_MAIN();
