// Target (issue 20): `gaitscope report` of the default walk in under 5 s. BM_ReportCommand
// times the built command end to end (wall clock: it renders five pictures offscreen and
// encodes them), interleaved with `gaitscope check --json` of the same walk as the baseline
// measured in the same run; BM_ReportPage times the page writer alone (check's result and
// five 300 kB pictures to inline).
#include <benchmark/benchmark.h>

#include <spawn.h>
#include <sys/wait.h>

#include <fcntl.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitscope/analysis/check.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/report/report_page.h"

extern char** environ;

namespace {

constexpr double kTargetSeconds = 5.0;

/// Runs argv (stdout and stderr to /dev/null) and returns its wall time, seconds.
double runSeconds(const std::vector<std::string>& argv) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  std::vector<char*> args;
  for (const std::string& arg : argv)
    args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ) != 0)
    throw std::runtime_error("cannot run " + argv[0]);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  waitpid(pid, &status, 0);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) > 1)
    throw std::runtime_error(argv[0] + " " + argv[1] + " failed (needs an X display)");
  return seconds;
}

void BM_ReportCommand(benchmark::State& state) {
  const char* exe =
      std::getenv("GAITSCOPE_BENCH_EXE") ? std::getenv("GAITSCOPE_BENCH_EXE") : GAITSCOPE_EXE;
  const std::string out =
      (std::filesystem::temp_directory_path() / "gaitscope-bench-report.html").string();
  double report = 0.0, check = 0.0;
  for (auto _ : state) {
    report += runSeconds({exe, "report", "--out", out, "--force", "--quiet"});
    check += runSeconds({exe, "check", "--json"});
  }
  std::filesystem::remove(out);
  const double n = static_cast<double>(state.iterations());
  state.counters["report_s"] = report / n;
  state.counters["check_s"] = check / n;
  state.counters["report_over_check"] = report / check;
  state.counters["target_met"] = report / n < kTargetSeconds ? 1.0 : 0.0;
}
BENCHMARK(BM_ReportCommand)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();

void BM_ReportPage(benchmark::State& state) {
  using namespace gaitscope;
  const solver::GaitModel model{params::GaitParameters{}};
  const analysis::NormativeReference reference = io::loadDefaultNormativeReference();
  analysis::CheckOptions options;
  options.reference = &reference;
  const analysis::CheckResult result = analysis::checkWalk(model, options);
  report::ReportInput input;
  input.model = &model;
  input.result = &result;
  const report::Figure picture{std::string(300'000, '\x5a'), 1280, 720, "alt", "caption"};
  input.profile = input.kinematics = input.dashboard = input.detJ = input.workspace = picture;
  for (auto _ : state) {
    std::ostringstream page;
    report::writeReportPage(page, input);
    benchmark::DoNotOptimize(page.str().size());
  }
}
BENCHMARK(BM_ReportPage)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
