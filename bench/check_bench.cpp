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
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitscope/check.h"
#include "gaitscope/metrics.h"
#include "gaitscope/walk.h"

extern char** environ;

namespace {

using gaitscope::GaitModel;
using gaitscope::GaitParameters;
using gaitscope::MetricsAccumulator;
using gaitscope::WalkSimulator;

constexpr double kRatioTarget = 1.3;
constexpr int kLongCycles = 2000; ///< the long walk of the marginal measurement
constexpr int kShortCycles = 1;   ///< the short one

GaitModel modelWithCycles(int cycles) {
  GaitParameters parameters;
  parameters.cycles = cycles;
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

const gaitscope::FrameData& advanceFrame(WalkSimulator& walk) {
  const gaitscope::FrameData& frame = walk.advance();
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

double bareWalk(const GaitModel& model) {
  const double start = threadCpuNs();
  WalkSimulator walk(model);
  while (!walk.finished())
    advanceFrame(walk);
  return threadCpuNs() - start;
}

double accumulatedWalk(const GaitModel& model) {
  const double start = threadCpuNs();
  WalkSimulator walk(model);
  MetricsAccumulator metrics(model);
  metrics.add(walk.current());
  while (!walk.finished())
    metrics.add(advanceFrame(walk));
  benchmark::DoNotOptimize(metrics.result());
  return threadCpuNs() - start;
}

double checkInProcess(const GaitModel& model) {
  const double start = threadCpuNs();
  benchmark::DoNotOptimize(gaitscope::checkWalk(model));
  return threadCpuNs() - start;
}

/// Runs `gaitscope check --set cycles=N` (output to /dev/null) and returns the child's CPU
/// time (user + system), nanoseconds.
double checkCommand(int cycles) {
  const std::string set = "cycles=" + std::to_string(cycles);
  std::array<char*, 5> argv = {const_cast<char*>(GAITSCOPE_EXE), const_cast<char*>("check"),
                               const_cast<char*>("--set"), const_cast<char*>(set.c_str()), nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, GAITSCOPE_EXE, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    throw std::runtime_error(std::string("cannot run ") + GAITSCOPE_EXE);
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(std::string(GAITSCOPE_EXE) + " check failed");
  const auto ns = [](const timeval& t) { return t.tv_sec * 1e9 + t.tv_usec * 1e3; };
  return ns(usage.ru_utime) + ns(usage.ru_stime);
}

/// Sums of long- and short-walk times of one way of running the walk.
struct Marginal {
  double longNs = 0.0, shortNs = 0.0;
  double perFrame(double samples, double frames) const {
    return (longNs - shortNs) / (samples * frames);
  }
};

/// The target, measured in one run. Each iteration times every way (long and short walk)
/// once, in an order that rotates so none always runs first on a cold cache.
void BM_CheckStreamingRatio(benchmark::State& state) {
  const GaitModel longWalk = modelWithCycles(kLongCycles);
  const GaitModel shortWalk = modelWithCycles(kShortCycles);
  const double extraFrames =
      gaitscope::expectedFrameCount(longWalk) - gaitscope::expectedFrameCount(shortWalk);
  Marginal bare, accumulated, inProcess, command;
  const std::array<std::function<void()>, 4> ways = {
      [&] { bare.longNs += bareWalk(longWalk), bare.shortNs += bareWalk(shortWalk); },
      [&] {
        accumulated.longNs += accumulatedWalk(longWalk);
        accumulated.shortNs += accumulatedWalk(shortWalk);
      },
      [&] {
        inProcess.longNs += checkInProcess(longWalk);
        inProcess.shortNs += checkInProcess(shortWalk);
      },
      [&] {
        command.longNs += checkCommand(kLongCycles);
        command.shortNs += checkCommand(kShortCycles);
      }};
  std::int64_t samples = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < ways.size(); ++k)
      ways[(k + static_cast<std::size_t>(samples)) % ways.size()]();
    ++samples;
  }
  const double n = static_cast<double>(samples);
  const double bareNs = bare.perFrame(n, extraFrames);
  const double accumulatedNs = accumulated.perFrame(n, extraFrames);
  const double inProcessNs = inProcess.perFrame(n, extraFrames);
  const double commandNs = command.perFrame(n, extraFrames);
  state.counters["advance_ns"] = bareNs;
  state.counters["advance_accumulate_ns"] = accumulatedNs;
  state.counters["check_in_process_ns"] = inProcessNs;
  state.counters["check_command_ns"] = commandNs;
  state.counters["ratio_accumulate"] = accumulatedNs / bareNs;
  state.counters["ratio_in_process"] = inProcessNs / bareNs;
  state.counters["ratio_command"] = commandNs / bareNs;
  state.counters["target_ratio"] = kRatioTarget;
  state.counters["target_met"] = commandNs / bareNs <= kRatioTarget ? 1.0 : 0.0;
}
BENCHMARK(BM_CheckStreamingRatio)->Unit(benchmark::kMillisecond)->Iterations(6);

} // namespace

BENCHMARK_MAIN();
