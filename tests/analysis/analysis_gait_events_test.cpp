// Gait events and strides from hand-built walks with known contact frames and from the
// model's walks (events at frames derived from the state machine), and the resampling of a
// cycle against exact linear interpolation.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope/analysis/gait_cycle.h"
#include "gaitscope/analysis/gait_events.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

using namespace gaitscope;

namespace {

constexpr double kStartTime = 0.5;
constexpr double kTimeStep = 0.1;

/// A hand-built walk with a 20-frame stride: the right foot is planted at frames 0–11 of
/// each period, the left one 10 frames later (frames 10–21). Both feet are planted from 0 to
/// 1 and from 10 to 11: double support 2 × 0.1 s per 2 s stride = 10 %.
std::vector<FrameData> handBuiltWalk(int frames) {
  std::vector<FrameData> walk;
  for (int f = 0; f < frames; ++f) {
    FrameData frame;
    frame.frame = f;
    frame.time = kStartTime + kTimeStep * f;
    frame.state = 1 + (f / 5) % 6; // any walking state; only stance and state 0 matter
    frame.legs[0].stance = f % 20 <= 11;
    frame.legs[1].stance = (f + 10) % 20 <= 11;
    walk.push_back(frame);
  }
  return walk;
}

double timeOf(int frame) {
  return kStartTime + kTimeStep * frame;
}

/// Frames of the events of one type and side; each event's time is its frame's.
std::vector<int> framesOf(const GaitEventLog& log, GaitEventType type, Side side,
                          const std::vector<FrameData>& walk) {
  std::vector<int> frames;
  for (const auto& event : log.events) {
    if (event.type == type && event.side == side) {
      frames.push_back(event.frame);
      EXPECT_EQ(event.timeSeconds, walk.at(event.frame).time);
    }
  }
  return frames;
}

} // namespace

TEST(GaitEvents, HandBuiltWalkGivesTheKnownStrikeAndOffFrames) {
  const auto walk = handBuiltWalk(66);
  const GaitEventLog log = detectGaitEvents(walk);
  // Frame 0 has both feet planted without a swing before: no strike there.
  EXPECT_EQ(framesOf(log, GaitEventType::FootStrike, Side::Right, walk),
            (std::vector<int>{20, 40, 60}));
  EXPECT_EQ(framesOf(log, GaitEventType::FootOff, Side::Right, walk),
            (std::vector<int>{11, 31, 51}));
  EXPECT_EQ(framesOf(log, GaitEventType::FootStrike, Side::Left, walk),
            (std::vector<int>{10, 30, 50}));
  EXPECT_EQ(framesOf(log, GaitEventType::FootOff, Side::Left, walk),
            (std::vector<int>{1, 21, 41, 61}));
  for (std::size_t i = 1; i < log.events.size(); ++i) {
    EXPECT_LE(log.events[i - 1].frame, log.events[i].frame); // time order
  }
  // Strides in order of completion: left 10–30, right 20–40, left 30–50, right 40–60.
  ASSERT_EQ(log.strides.size(), 4u);
  const int starts[] = {10, 20, 30, 40};
  for (std::size_t i = 0; i < 4; ++i) {
    const Stride& stride = log.strides[i];
    EXPECT_EQ(stride.side, i % 2 == 0 ? Side::Left : Side::Right);
    EXPECT_EQ(stride.strikeFrame, starts[i]);
    EXPECT_EQ(stride.footOffFrame, starts[i] + 11);
    EXPECT_EQ(stride.nextStrikeFrame, starts[i] + 20);
    EXPECT_DOUBLE_EQ(stride.strikeTimeSeconds, timeOf(starts[i]));
    EXPECT_DOUBLE_EQ(stride.footOffTimeSeconds, timeOf(starts[i] + 11));
    EXPECT_NEAR(stride.durationSeconds(), 2.0, 1e-12);
    EXPECT_NEAR(stride.footOffPercent, 55.0, 1e-9); // 11 of 20 intervals
    EXPECT_NEAR(stride.stancePercent(), 55.0, 1e-9);
    EXPECT_NEAR(stride.swingPercent(), 45.0, 1e-9);
    EXPECT_NEAR(stride.doubleSupportPercent, 10.0, 1e-9);
    ASSERT_TRUE(stride.oppositeFootOffPercent.has_value());
    EXPECT_NEAR(*stride.oppositeFootOffPercent, 5.0, 1e-9);
    ASSERT_TRUE(stride.oppositeFootStrikePercent.has_value());
    EXPECT_NEAR(*stride.oppositeFootStrikePercent, 50.0, 1e-9);
  }
  const GaitEventSummary& summary = log.summary;
  for (const auto& leg : summary.legs) {
    EXPECT_EQ(leg.strides, 2);
    EXPECT_NEAR(leg.footOffPercent, 55.0, 1e-9);
    EXPECT_NEAR(leg.swingPercent, 45.0, 1e-9);
    EXPECT_NEAR(leg.doubleSupportPercent, 10.0, 1e-9);
    EXPECT_NEAR(leg.durationSeconds, 2.0, 1e-12);
  }
  EXPECT_EQ(summary.footStrikes, (std::array<int, 2>{3, 3}));
  EXPECT_EQ(summary.footOffs, (std::array<int, 2>{3, 4}));
  EXPECT_NEAR(summary.doubleSupportPercent(), 10.0, 1e-9);
}

TEST(GaitEvents, StreamingReportsEachEventOnceWhenItBecomesKnown) {
  GaitEventDetector detector;
  for (const FrameData& frame : handBuiltWalk(32)) {
    const auto events = detector.add(frame);
    for (const auto& event : events) {
      // A strike is known at its own frame, a foot off one frame later.
      EXPECT_EQ(event.frame,
                event.type == GaitEventType::FootStrike ? frame.frame : frame.frame - 1);
    }
    if (frame.frame == 30) {
      ASSERT_EQ(detector.completedStrides().size(), 1u);
      EXPECT_EQ(detector.completedStrides()[0].side, Side::Left);
    } else {
      EXPECT_TRUE(detector.completedStrides().empty()) << frame.frame;
    }
  }
}

TEST(GaitEvents, UnevenStridesAreAveraged) {
  // Stretch the second right stride: frames after 45 count double in time.
  auto walk = handBuiltWalk(66);
  for (auto& frame : walk) {
    if (frame.frame > 45) {
      frame.time += kTimeStep * (frame.frame - 45);
    }
  }
  const GaitEventLog log = detectGaitEvents(walk);
  // Right 40–60: strike at t(40), off at t(51) + 0.6, next strike t(60) + 1.5.
  const Stride& right = log.strides[3];
  ASSERT_EQ(right.strikeFrame, 40);
  EXPECT_NEAR(right.durationSeconds(), 3.5, 1e-12);
  EXPECT_NEAR(right.footOffPercent, 100.0 * 1.7 / 3.5, 1e-9);
  EXPECT_NEAR(log.summary.legs[0].footOffPercent, (55.0 + 100.0 * 1.7 / 3.5) / 2.0, 1e-9);
  EXPECT_NEAR(log.summary.legs[0].durationSeconds, (2.0 + 3.5) / 2.0, 1e-12);
}

TEST(GaitEvents, AStopOrTurnEndsTheStrideAndIsNoEvent) {
  auto walk = handBuiltWalk(80);
  // Frames 44–47: a turn (state 0, neither foot planted); 48–52 standing (state 0).
  for (auto& frame : walk) {
    if (frame.frame >= 44 && frame.frame <= 52) {
      frame.state = 0;
      frame.legs[0].stance = frame.legs[1].stance = frame.frame >= 48;
    }
  }
  const GaitEventLog log = detectGaitEvents(walk);
  // Right: planted 40–43, turn, planted again 48–52: no foot off at 43, no strike at 48; it
  // lifts after 52 (foot off at 52) and strikes at 60.
  EXPECT_EQ(framesOf(log, GaitEventType::FootStrike, Side::Right, walk),
            (std::vector<int>{20, 40, 60}));
  EXPECT_EQ(framesOf(log, GaitEventType::FootOff, Side::Right, walk),
            (std::vector<int>{11, 31, 52, 71}));
  // Left: lifts after 41 (foot off at 41); the turn cuts its swing, so being planted at 48 is
  // no strike. It stays planted until 61 and strikes again at 70.
  EXPECT_EQ(framesOf(log, GaitEventType::FootStrike, Side::Left, walk),
            (std::vector<int>{10, 30, 70}));
  EXPECT_EQ(framesOf(log, GaitEventType::FootOff, Side::Left, walk),
            (std::vector<int>{1, 21, 41, 61}));
  // Left 30–70 and right 40–60 contain the stop: only left 10–30 and right 20–40 count.
  ASSERT_EQ(log.strides.size(), 2u);
  EXPECT_EQ(log.strides[0].side, Side::Left);
  EXPECT_EQ(log.strides[0].strikeFrame, 10);
  EXPECT_EQ(log.strides[1].side, Side::Right);
  EXPECT_EQ(log.strides[1].strikeFrame, 20);
  EXPECT_EQ(log.summary.legs[0].strides, 1);
  EXPECT_EQ(log.summary.legs[1].strides, 1);
}

TEST(GaitEvents, DefaultWalkEventsFollowTheStateMachine) {
  GaitParameters parameters;
  parameters.cycles = 3;
  const GaitModel model(parameters);
  const int n = parameters.stepsPerState;
  const int cycle = 6 * n;
  const auto walk = simulateWalk(model);
  const GaitEventLog log = detectGaitEvents(walk);
  // The right foot lands at the end of State 2 and lifts after State 5 (it was planted from
  // rest until State 1); the left lands at the end of State 5 and lifts after State 2.
  std::vector<int> rightStrikes, rightOffs = {0}, leftStrikes, leftOffs;
  for (int c = 0; c < 3; ++c) {
    rightStrikes.push_back(c * cycle + 2 * n);
    rightOffs.push_back(c * cycle + 5 * n);
    leftStrikes.push_back(c * cycle + 5 * n);
    leftOffs.push_back(c * cycle + 2 * n);
  }
  EXPECT_EQ(framesOf(log, GaitEventType::FootStrike, Side::Right, walk), rightStrikes);
  EXPECT_EQ(framesOf(log, GaitEventType::FootOff, Side::Right, walk), rightOffs);
  EXPECT_EQ(framesOf(log, GaitEventType::FootStrike, Side::Left, walk), leftStrikes);
  EXPECT_EQ(framesOf(log, GaitEventType::FootOff, Side::Left, walk), leftOffs);
  // Stance from 2N to 5N of a 6N cycle: half of it. The feet swap in the same frame: no
  // double support. The opposite foot lifts as this one lands and lands half a cycle later.
  ASSERT_EQ(log.strides.size(), 4u);
  for (const Stride& stride : log.strides) {
    EXPECT_EQ(stride.nextStrikeFrame - stride.strikeFrame, cycle);
    EXPECT_NEAR(stride.footOffPercent, 50.0, 1e-9);
    EXPECT_EQ(stride.doubleSupportPercent, 0.0);
    EXPECT_NEAR(stride.oppositeFootOffPercent.value(), 0.0, 1e-9);
    EXPECT_NEAR(stride.oppositeFootStrikePercent.value(), 50.0, 1e-9);
  }
}

TEST(GaitEvents, ReversedWalkScoresOnlyStridesOfSteadyWalking) {
  GaitParameters parameters;
  parameters.cycles = 5;
  parameters.reverseAtCycle = 2;
  const auto frames = simulateWalk(GaitModel(parameters));
  const GaitEventLog log = detectGaitEvents(frames);
  const int cycle = 6 * parameters.stepsPerState;
  EXPECT_GE(log.summary.legs[0].strides, 2);
  EXPECT_GE(log.summary.legs[1].strides, 2);
  for (const Stride& stride : log.strides) {
    EXPECT_EQ(stride.nextStrikeFrame - stride.strikeFrame, cycle);
    for (int f = stride.strikeFrame; f <= stride.nextStrikeFrame; ++f) {
      EXPECT_NE(frames[f].state, 0) << "stride " << stride.strikeFrame << " contains frame " << f;
    }
  }
  for (const GaitEvent& event : log.events) {
    const FrameData& frame = frames[event.frame];
    EXPECT_TRUE(frame.leg(event.side).stance); // both events are planted frames
  }
}

TEST(CycleResampling, MatchesExactLinearInterpolation) {
  // Uneven sample times of a piecewise-linear function whose kinks are at sample times: linear
  // interpolation between the samples reproduces it exactly.
  const std::vector<double> times = {1.0, 1.07, 1.2, 1.31, 1.5, 1.52, 1.8, 2.0};
  const auto f = [](double t) {
    return 3.0 * t - 4.0 * std::abs(t - 1.31) + 2.0 * std::abs(t - 1.8);
  };
  std::vector<double> values;
  for (double t : times) {
    values.push_back(f(t));
  }
  std::array<double, kScoreCycleSamples> out51{};
  std::array<double, kOutputCycleSamples> out101{};
  resampleCycle(times, values, out51);
  resampleCycle(times, values, out101);
  for (std::size_t k = 0; k < out51.size(); ++k) {
    EXPECT_NEAR(out51[k], f(1.0 + k / 50.0), 1e-12) << k;
  }
  for (std::size_t k = 0; k < out101.size(); ++k) {
    EXPECT_NEAR(out101[k], f(1.0 + k / 100.0), 1e-12) << k;
  }
  EXPECT_EQ(out51.front(), values.front());
  EXPECT_EQ(out51.back(), values.back());
}

TEST(CycleResampling, BetweenTwoSamplesItIsTheWeightedMean) {
  const std::vector<double> times = {0.0, 0.3, 1.0};
  const std::vector<double> values = {10.0, 40.0, -30.0};
  std::array<double, 11> out{};
  resampleCycle(times, values, out);
  EXPECT_NEAR(out[2], 10.0 + (0.2 / 0.3) * 30.0, 1e-12);
  EXPECT_NEAR(out[3], 40.0, 1e-12);
  EXPECT_NEAR(out[6], 40.0 + (0.3 / 0.7) * -70.0, 1e-12);
}

TEST(CycleResampling, RejectsInputItCannotInterpolate) {
  std::array<double, 5> out{};
  const std::vector<double> two = {0.0, 1.0};
  EXPECT_THROW(resampleCycle(two, std::vector<double>{1.0}, out), std::invalid_argument);
  EXPECT_THROW(resampleCycle(std::vector<double>{0.0}, std::vector<double>{1.0}, out),
               std::invalid_argument);
  EXPECT_THROW(resampleCycle(std::vector<double>{0.0, 1.0, 1.0}, std::vector<double>{1, 2, 3}, out),
               std::invalid_argument);
}

TEST(CycleResampling, OddPercentsOfTheReferenceAreHalfway) {
  std::array<double, kScoreCycleSamples> everySecond{};
  for (std::size_t k = 0; k < everySecond.size(); ++k) {
    everySecond[k] = std::sin(0.3 * k) * 10.0;
  }
  const auto samples = toPercentSamples(everySecond);
  for (std::size_t p = 0; p <= 100; ++p) {
    const double expected =
        p % 2 == 0 ? everySecond[p / 2] : (everySecond[p / 2] + everySecond[p / 2 + 1]) / 2.0;
    EXPECT_EQ(samples[p], expected) << p;
  }
}
