// `gaitscope fit` from the default configuration, as a user runs it: the built command end to
// end (wall time from spawn to exit, the child's CPU time, and the walks it evaluated, read
// from its report), and, in process, the cost of one evaluation (checkWalk with realism of
// the default walk), so wall time ≈ evaluations × that cost can be checked.
// Target (issue 13): the default fit under 30 s on the 2-core CI machine.
// Run: bench/bench_fit (see docs/performance.md, "fit").
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "gaitscope/analysis/check.h"
#include "gaitscope/analysis/normative.h"
#include "gaitscope/io/data_paths.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

extern char** environ;

namespace {

constexpr double kTargetSeconds = 30.0;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct FitRun {
  double wallSeconds = 0.0;
  double cpuSeconds = 0.0; ///< the child's user + system time
  int evaluations = 0;
  double gpsBefore = 0.0, gpsAfter = 0.0;
};

/// Runs `gaitscope fit --out <temporary>.json` with its report captured, then reads it.
FitRun runFitCommand() {
  namespace fs = std::filesystem;
  const fs::path folder = fs::temp_directory_path();
  const std::string out =
      (folder / ("gaitscope-bench-fit-" + std::to_string(::getpid()) + ".json")).string();
  const std::string report = out + ".txt";
  std::vector<char*> argv = {const_cast<char*>(GAITSCOPE_EXE), const_cast<char*>("fit"),
                             const_cast<char*>("--out"), const_cast<char*>(out.c_str()), nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, report.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, GAITSCOPE_EXE, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    throw std::runtime_error("cannot run " GAITSCOPE_EXE);
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("gaitscope fit failed");
  FitRun run;
  run.wallSeconds = secondsSince(start);
  const auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec * 1e-6; };
  run.cpuSeconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  std::ifstream in(report);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::smatch match;
  if (!std::regex_search(text, match, std::regex(R"(Search: (\d+) walks evaluated)")))
    throw std::runtime_error("no evaluation count in the report:\n" + text);
  run.evaluations = std::stoi(match[1]);
  if (!std::regex_search(text, match, std::regex(R"(Sagittal GPS ([0-9.]+) -> ([0-9.]+) deg)")))
    throw std::runtime_error("no GPS in the report:\n" + text);
  run.gpsBefore = std::stod(match[1]);
  run.gpsAfter = std::stod(match[2]);
  fs::remove(out);
  fs::remove(report);
  return run;
}

/// The default fit, end to end. One run per iteration (≈ a second or two).
void BM_DefaultFitCommand(benchmark::State& state) {
  FitRun last;
  double wall = 0.0, cpu = 0.0;
  for (auto _ : state) {
    last = runFitCommand();
    wall += last.wallSeconds;
    cpu += last.cpuSeconds;
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["evaluations"] = last.evaluations;
  state.counters["wall_s"] = wall / runs;
  state.counters["child_cpu_s"] = cpu / runs;
  state.counters["cpu_us_per_evaluation"] = 1e6 * cpu / runs / last.evaluations;
  state.counters["gps_before_deg"] = last.gpsBefore;
  state.counters["gps_after_deg"] = last.gpsAfter;
  state.counters["target_met"] = wall / runs < kTargetSeconds ? 1.0 : 0.0;
}
BENCHMARK(BM_DefaultFitCommand)
    ->Iterations(1)
    ->Repetitions(3)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

/// One evaluation of the search in process: the default walk through check with realism.
void BM_OneEvaluation(benchmark::State& state) {
  const gaitscope::analysis::NormativeReference reference =
      gaitscope::io::loadDefaultNormativeReference();
  const gaitscope::solver::GaitModel model{gaitscope::params::GaitParameters{}};
  gaitscope::analysis::CheckOptions options;
  options.reference = &reference;
  for (auto _ : state)
    benchmark::DoNotOptimize(gaitscope::analysis::checkWalk(model, options));
}
BENCHMARK(BM_OneEvaluation)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
