// Core solver speed against its peer, KDL: one inverse-Jacobian step, one whole walk frame
// and one whole gait cycle, with one KDL ChainIkSolverVel_pinv step on the same 2-link
// chain as the baseline. Target (docs/performance.md): one frame < 0.1 × one KDL step,
// checked by BM_FrameVsKdlRatio, which times both in the same run. The extended model's
// frame against the seed's (issue 18: at most 1.5×): BM_ExtendedVsSeedFrameRatio.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <time.h>

#include <kdl/chain.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope/solver/kinematics.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

/// The default leg and a typical bent configuration of the swing leg (regular branch).
const gaitscope::params::GaitParameters kDefaults{};
const gaitscope::solver::LegGeometry kLeg{kDefaults.upperLegLength, kDefaults.lowerLegLength};
const gaitscope::solver::LegAngles kBent{20.0 * kDegree, 30.0 * kDegree};
/// A small foot displacement (metres, forward/up), the size of one frame's motion.
const glm::dvec2 kTipDelta{0.004, 0.002};

/// Ratio target from the project guide: a whole frame costs under a tenth of a KDL step.
constexpr double kRatioTarget = 0.1;

/// The same leg as a KDL chain: two revolute joints about z, links along −y when straight,
/// so KDL's q = (θ, −ζ) puts the foot where gaitscope::solver::footRelativeToHip does.
struct KdlLeg {
  KDL::Chain chain;
  KDL::JntArray q{2};
  KDL::JntArray qdot{2};
  KDL::Twist twist;

  KdlLeg() {
    chain.addSegment(
        KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(0.0, -kLeg.upper, 0.0))));
    chain.addSegment(
        KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(0.0, -kLeg.lower, 0.0))));
    q(0) = kBent.hipAngle;
    q(1) = -kBent.kneeFlexion;
    twist = KDL::Twist(KDL::Vector(kTipDelta.x, kTipDelta.y, 0.0), KDL::Vector::Zero());
  }
};

/// The default parameters of the extended model.
gaitscope::params::GaitParameters extendedDefaults() {
  gaitscope::params::GaitParameters parameters;
  parameters.model = "extended";
  return parameters;
}

/// The extended model's frame may cost at most this many seed frames (issue 18).
constexpr double kExtendedRatioTarget = 1.5;

/// A default walk past its first cycle, endless so it never finishes.
gaitscope::solver::WalkSimulator steadyWalk(const gaitscope::solver::GaitModel& model) {
  gaitscope::solver::WalkSimulator walk(model);
  walk.setEndless(true);
  for (int i = 0; i < model.framesPerCycle(); ++i) {
    walk.advance();
  }
  return walk;
}

/// One frame; DoNotOptimize on the frame keeps its (whole-body) output live.
void advanceFrame(gaitscope::solver::WalkSimulator& walk) {
  const gaitscope::solver::FrameData& frame = walk.advance();
  benchmark::DoNotOptimize(frame.joints.data());
  benchmark::ClobberMemory();
}

void kdlStep(KDL::ChainIkSolverVel_pinv& solver, KdlLeg& kdl) {
  const int status = solver.CartToJnt(kdl.q, kdl.twist, kdl.qdot);
  benchmark::DoNotOptimize(status);
  benchmark::DoNotOptimize(kdl.qdot.data.data());
  benchmark::ClobberMemory();
}

void BM_KdlPinvStep(benchmark::State& state) {
  KdlLeg kdl;
  KDL::ChainIkSolverVel_pinv solver(kdl.chain);
  for (auto _ : state) {
    kdlStep(solver, kdl);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_KdlPinvStep);

void BM_IkStep(benchmark::State& state) {
  gaitscope::solver::LegGeometry leg = kLeg;
  gaitscope::solver::LegAngles q = kBent;
  glm::dvec2 tipDelta = kTipDelta;
  double threshold = kDefaults.singularThreshold;
  for (auto _ : state) {
    // Opaque inputs: the compiler may not hoist the step out of the loop.
    benchmark::DoNotOptimize(leg);
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(tipDelta);
    benchmark::DoNotOptimize(threshold);
    gaitscope::solver::IkStep step =
        gaitscope::solver::inverseJacobianStep(leg, q, tipDelta, threshold);
    benchmark::DoNotOptimize(step);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_IkStep);

void BM_SolveFootTarget(benchmark::State& state) {
  gaitscope::solver::LegGeometry leg = kLeg;
  gaitscope::solver::LegAngles start = kBent;
  glm::dvec2 target = gaitscope::solver::footRelativeToHip(kLeg, kBent) + kTipDelta;
  double threshold = kDefaults.singularThreshold;
  int iterations = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(leg);
    benchmark::DoNotOptimize(start);
    benchmark::DoNotOptimize(target);
    benchmark::DoNotOptimize(threshold);
    gaitscope::solver::IkSolution solution =
        gaitscope::solver::solveFootTarget(leg, start, target, threshold);
    benchmark::DoNotOptimize(solution);
    iterations = solution.iterations;
  }
  state.counters["ik_iterations"] = iterations;
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SolveFootTarget);

/// Advances `walk` one frame per iteration.
void walkFrames(benchmark::State& state, const gaitscope::params::GaitParameters& parameters) {
  const gaitscope::solver::GaitModel model{parameters};
  gaitscope::solver::WalkSimulator walk = steadyWalk(model);
  for (auto _ : state) {
    advanceFrame(walk);
  }
  state.SetItemsProcessed(state.iterations());
}

/// One WalkSimulator::advance(): both legs solved, the whole body's 13 joints placed.
/// Averaged over the states of the cycle (the loop runs through many cycles).
void BM_WalkFrame(benchmark::State& state) {
  walkFrames(state, gaitscope::params::GaitParameters{});
}
BENCHMARK(BM_WalkFrame);

/// One WalkSimulator::advance() of the extended model (past its start), averaged over its
/// four phases.
void BM_ExtendedWalkFrame(benchmark::State& state) {
  walkFrames(state, extendedDefaults());
}
BENCHMARK(BM_ExtendedWalkFrame);

/// One full gait cycle: States 1–6, 6 × stepsPerState frames.
void BM_GaitCycle(benchmark::State& state) {
  const gaitscope::solver::GaitModel model{gaitscope::params::GaitParameters{}};
  gaitscope::solver::WalkSimulator walk = steadyWalk(model);
  const int framesPerCycle = model.framesPerCycle();
  for (auto _ : state) {
    for (int i = 0; i < framesPerCycle; ++i) {
      advanceFrame(walk);
    }
  }
  state.counters["frames_per_cycle"] = framesPerCycle;
  state.SetItemsProcessed(state.iterations() * framesPerCycle);
}
BENCHMARK(BM_GaitCycle)->Unit(benchmark::kMicrosecond);

/// CPU time of this thread, nanoseconds. The ratio uses CPU time rather than wall time so
/// other work on the shared 2-core VM (compilers, other benchmarks) does not skew it.
double threadCpuNs() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e9 + static_cast<double>(now.tv_nsec);
}

/// Per item, two kinds of work measured in the same run: CPU nanoseconds of each and the
/// ratio of their wall times (second over first).
struct PairedTimes {
  double firstNs = 0.0, secondNs = 0.0, wallRatio = 0.0;
};

/// Runs one batch of `batch` calls of `first` and one of `second` per iteration, the order
/// flipped every iteration so that neither always runs on a warm cache and both see the same
/// machine state; CPU time of this thread.
template <typename First, typename Second>
PairedTimes timeAlternately(benchmark::State& state, int batch, First&& first, Second&& second) {
  using Clock = std::chrono::steady_clock;
  struct Totals {
    double cpuNs = 0.0;
    std::chrono::duration<double, std::nano> wall{0};
  };
  Totals firstTotals, secondTotals;
  const auto timeBatch = [batch](Totals& totals, auto& work) {
    const double cpu0 = threadCpuNs();
    const auto wall0 = Clock::now();
    for (int i = 0; i < batch; ++i) {
      work();
    }
    totals.wall += Clock::now() - wall0;
    totals.cpuNs += threadCpuNs() - cpu0;
  };
  long long batches = 0;
  for (auto _ : state) {
    if (batches % 2 == 0) {
      timeBatch(firstTotals, first);
      timeBatch(secondTotals, second);
    } else {
      timeBatch(secondTotals, second);
      timeBatch(firstTotals, first);
    }
    ++batches;
  }
  const double samples = static_cast<double>(batches) * batch;
  return {firstTotals.cpuNs / samples, secondTotals.cpuNs / samples,
          secondTotals.wall.count() / firstTotals.wall.count()};
}

/// The speed target, measured in one run: alternating batches of KDL steps and walk frames.
/// Counters: CPU nanoseconds per KDL step and per frame, their ratio, the same ratio from
/// wall time, and target_met (1 when the CPU-time ratio is below 0.1).
void BM_FrameVsKdlRatio(benchmark::State& state) {
  constexpr int kBatch = 2000; // large enough that the clock reads cost nothing
  KdlLeg kdl;
  KDL::ChainIkSolverVel_pinv solver(kdl.chain);
  const gaitscope::solver::GaitModel model{gaitscope::params::GaitParameters{}};
  gaitscope::solver::WalkSimulator walk = steadyWalk(model);
  const PairedTimes times = timeAlternately(
      state, kBatch, [&] { kdlStep(solver, kdl); }, [&] { advanceFrame(walk); });
  const double ratio = times.secondNs / times.firstNs;
  state.counters["kdl_step_ns"] = times.firstNs;
  state.counters["frame_ns"] = times.secondNs;
  state.counters["ratio_vs_kdl"] = ratio;
  state.counters["ratio_vs_kdl_wall"] = times.wallRatio;
  state.counters["target_ratio"] = kRatioTarget;
  state.counters["target_met"] = ratio < kRatioTarget ? 1.0 : 0.0;
}
BENCHMARK(BM_FrameVsKdlRatio)->Unit(benchmark::kMillisecond);

/// The extended model's target, measured in one run like BM_FrameVsKdlRatio: alternating
/// batches of seed frames and extended frames (whole cycles of each, so every phase is
/// averaged), CPU time. Counters: nanoseconds per seed and per extended frame, their ratio
/// (CPU and wall), and target_met (1 when the CPU-time ratio is at most 1.5).
void BM_ExtendedVsSeedFrameRatio(benchmark::State& state) {
  const gaitscope::solver::GaitModel seedModel{gaitscope::params::GaitParameters{}};
  const gaitscope::solver::GaitModel extendedModel{extendedDefaults()};
  gaitscope::solver::WalkSimulator seed = steadyWalk(seedModel);
  gaitscope::solver::WalkSimulator extended = steadyWalk(extendedModel);
  const int batch = 20 * seedModel.framesPerCycle(); // the same for both models
  const PairedTimes times = timeAlternately(
      state, batch, [&] { advanceFrame(seed); }, [&] { advanceFrame(extended); });
  const double ratio = times.secondNs / times.firstNs;
  state.counters["seed_frame_ns"] = times.firstNs;
  state.counters["extended_frame_ns"] = times.secondNs;
  state.counters["ratio_vs_seed"] = ratio;
  state.counters["ratio_vs_seed_wall"] = times.wallRatio;
  state.counters["target_ratio"] = kExtendedRatioTarget;
  state.counters["target_met"] = ratio <= kExtendedRatioTarget ? 1.0 : 0.0;
}
BENCHMARK(BM_ExtendedVsSeedFrameRatio)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
