// `gaitscope check` streams each frame of the walk through MetricsAccumulator. Target
// (issue 10): the marginal cost of a frame through check is at most 1.3 x one
// WalkSimulator::advance(), measured in the same run. "Marginal" = (time of a walk of 2000
// cycles − time of 1 cycle) / (difference in frames), so set-up and process start cancel.
//
// BM_Advance and BM_AdvanceAndAccumulate time single frames; BM_CheckStreamingRatio times,
// interleaved in one loop, the bare walk, the walk + accumulator, checkWalk() (what the
// command runs) and the built `gaitscope check` command itself (child CPU time), and
// publishes the ratios against the bare walk.
#include <benchmark/benchmark.h>

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>

#include <fcntl.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitscope/analysis/check.h"
#include "gaitscope/analysis/metrics.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

extern char** environ;

namespace {

using gaitscope::analysis::MetricsAccumulator;
using gaitscope::params::GaitParameters;
using gaitscope::solver::GaitModel;
using gaitscope::solver::WalkSimulator;

constexpr double kRatioTarget = 1.3;
constexpr int kLongCycles = 2000; ///< the long walk of the marginal measurement
constexpr int kShortCycles = 1;   ///< the short one

GaitModel modelWithCycles(int cycles, bool left = false) {
  GaitParameters parameters;
  parameters.cycles = cycles;
  parameters.direction =
      left ? gaitscope::params::WalkDirection::Left : gaitscope::params::WalkDirection::Right;
  return GaitModel(parameters);
}

/// A default walk past its first cycle, endless so it never finishes.
WalkSimulator steadyWalk(const GaitModel& model) {
  WalkSimulator walk(model);
  walk.setEndless(true);
  for (int i = 0; i < model.framesPerCycle(); ++i)
    walk.advance();
  return walk;
}

const gaitscope::solver::FrameData& advanceFrame(WalkSimulator& walk) {
  const gaitscope::solver::FrameData& frame = walk.advance();
  benchmark::DoNotOptimize(frame.joints.data());
  benchmark::ClobberMemory();
  return frame;
}

/// One WalkSimulator::advance() (the baseline).
void BM_Advance(benchmark::State& state) {
  const GaitModel model{GaitParameters{}};
  WalkSimulator walk = steadyWalk(model);
  for (auto _ : state)
    advanceFrame(walk);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Advance);

/// One advance() and the frame into a MetricsAccumulator.
void BM_AdvanceAndAccumulate(benchmark::State& state) {
  const GaitModel model{GaitParameters{}};
  WalkSimulator walk = steadyWalk(model);
  MetricsAccumulator metrics(model);
  for (auto _ : state)
    metrics.add(advanceFrame(walk));
  benchmark::DoNotOptimize(metrics.result());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AdvanceAndAccumulate);

/// CPU time of this thread, nanoseconds (robust to other work on the shared machine).
double threadCpuNs() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e9 + static_cast<double>(now.tv_nsec);
}

double wallNs() {
  return std::chrono::duration<double, std::nano>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// CPU and wall time of one run, nanoseconds.
struct Times {
  double cpu = 0.0, wall = 0.0;
  Times& operator+=(const Times& other) {
    cpu += other.cpu;
    wall += other.wall;
    return *this;
  }
};

/// Times `work` on this thread.
template <typename Work> Times timed(Work&& work) {
  const double cpu = threadCpuNs(), wall = wallNs();
  work();
  return {threadCpuNs() - cpu, wallNs() - wall};
}

Times bareWalk(const GaitModel& model) {
  return timed([&] {
    WalkSimulator walk(model);
    while (!walk.finished())
      advanceFrame(walk);
  });
}

Times accumulatedWalk(const GaitModel& model) {
  return timed([&] {
    WalkSimulator walk(model);
    MetricsAccumulator metrics(model);
    metrics.add(walk.current());
    while (!walk.finished())
      metrics.add(advanceFrame(walk));
    benchmark::DoNotOptimize(metrics.result());
  });
}

Times checkInProcess(const GaitModel& model) {
  return timed([&] { benchmark::DoNotOptimize(gaitscope::analysis::checkWalk(model)); });
}

/// The command timed end to end: the one built with this benchmark, or another build's
/// (e.g. an older version, for a before/after) named by GAITSCOPE_BENCH_EXE.
const char* checkExecutable() {
  const char* other = std::getenv("GAITSCOPE_BENCH_EXE");
  return other && *other ? other : GAITSCOPE_EXE;
}

/// Runs `gaitscope check --set cycles=N [--set direction=left]` (output to /dev/null): the
/// child's CPU time (user + system) and the wall time from spawn to exit.
Times checkCommand(int cycles, bool left) {
  const char* exe = checkExecutable();
  const std::string set = "cycles=" + std::to_string(cycles);
  std::vector<char*> argv = {const_cast<char*>(exe), const_cast<char*>("check"),
                             const_cast<char*>("--set"), const_cast<char*>(set.c_str())};
  if (left) {
    argv.push_back(const_cast<char*>("--set"));
    argv.push_back(const_cast<char*>("direction=left"));
  }
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  const double wall = wallNs();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, exe, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    throw std::runtime_error(std::string("cannot run ") + exe);
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(std::string(exe) + " check failed");
  const auto ns = [](const timeval& t) { return t.tv_sec * 1e9 + t.tv_usec * 1e3; };
  return {ns(usage.ru_utime) + ns(usage.ru_stime), wallNs() - wall};
}

/// Sums of long- and short-walk times of one way of running the walk.
struct Marginal {
  Times longWalk, shortWalk;
  /// Marginal nanoseconds per frame, CPU and wall.
  Times perFrame(double samples, double frames) const {
    return {(longWalk.cpu - shortWalk.cpu) / (samples * frames),
            (longWalk.wall - shortWalk.wall) / (samples * frames)};
  }
};

/// The target, measured in one run. Each iteration times every way (long and short walk)
/// once, in an order that rotates so none always runs first. The target is judged on CPU
/// time (other work on the shared machine inflates wall time); wall ratios are published too.
void BM_CheckStreamingRatio(benchmark::State& state) {
  // Walking left (heading pi, sin pi != 0) every pelvis step has two non-zero horizontal
  // components: the accumulator's general std::hypot case on every walking frame.
  const bool left = state.range(0) == 1;
  const GaitModel longModel = modelWithCycles(kLongCycles, left);
  const GaitModel shortModel = modelWithCycles(kShortCycles, left);
  const double extraFrames = gaitscope::solver::expectedFrameCount(longModel) -
                             gaitscope::solver::expectedFrameCount(shortModel);
  Marginal bare, accumulated, inProcess, command;
  const std::array<std::function<void()>, 4> ways = {
      [&] {
        bare.longWalk += bareWalk(longModel);
        bare.shortWalk += bareWalk(shortModel);
      },
      [&] {
        accumulated.longWalk += accumulatedWalk(longModel);
        accumulated.shortWalk += accumulatedWalk(shortModel);
      },
      [&] {
        inProcess.longWalk += checkInProcess(longModel);
        inProcess.shortWalk += checkInProcess(shortModel);
      },
      [&] {
        command.longWalk += checkCommand(kLongCycles, left);
        command.shortWalk += checkCommand(kShortCycles, left);
      }};
  std::int64_t samples = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < ways.size(); ++k)
      ways[(k + static_cast<std::size_t>(samples)) % ways.size()]();
    ++samples;
  }
  const double n = static_cast<double>(samples);
  const Times bareNs = bare.perFrame(n, extraFrames);
  const Times accumulatedNs = accumulated.perFrame(n, extraFrames);
  const Times inProcessNs = inProcess.perFrame(n, extraFrames);
  const Times commandNs = command.perFrame(n, extraFrames);
  state.counters["advance_ns"] = bareNs.cpu;
  state.counters["advance_accumulate_ns"] = accumulatedNs.cpu;
  state.counters["check_in_process_ns"] = inProcessNs.cpu;
  state.counters["check_command_ns"] = commandNs.cpu;
  state.counters["ratio_accumulate"] = accumulatedNs.cpu / bareNs.cpu;
  state.counters["ratio_in_process"] = inProcessNs.cpu / bareNs.cpu;
  state.counters["ratio_command"] = commandNs.cpu / bareNs.cpu;
  state.counters["advance_wall_ns"] = bareNs.wall;
  state.counters["check_command_wall_ns"] = commandNs.wall;
  state.counters["ratio_command_wall"] = commandNs.wall / bareNs.wall;
  state.counters["target_ratio"] = kRatioTarget;
  state.counters["target_met"] = commandNs.cpu / bareNs.cpu <= kRatioTarget ? 1.0 : 0.0;
}
BENCHMARK(BM_CheckStreamingRatio)
    ->ArgName("left")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(6);

} // namespace

BENCHMARK_MAIN();
