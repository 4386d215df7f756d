// The model variant as a seam: the registry and the `model` key agree, the facts every
// frame publishes follow from its feet alone, and a variant that is not the seed (seven
// phases of unequal length, tests/solver/test_variant/) walks through the same simulator.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitscope/analysis/gait_events.h"
#include "gaitscope/params/keys.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope/solver/walk.h"
#include "seven_phase_variant.h"

using namespace gaitscope;
using namespace gaitscope::params;
using namespace gaitscope::solver;
using test_support::sevenPhaseModel;
using test_support::SevenPhaseVariant;
using test_support::sevenPhaseVariant;

namespace {

GaitParameters reversing() {
  GaitParameters p;
  p.cycles = 3;
  p.reverseAtCycle = 1;
  return p;
}

GaitParameters paper() {
  GaitParameters p;
  p.solver = SolverMode::Paper;
  return p;
}

/// Neither foot planted: the turn (the feet pivot, they do not swing).
bool turning(const FrameData& f) {
  return !f.legs[0].stance && !f.legs[1].stance;
}

/// Checks every published fact of a walk against what its feet and its cycle say.
void expectFactsFollowFromTheFeet(const GaitModel& model, const std::vector<FrameData>& frames) {
  const CyclePhases& cycle = model.cycle();
  int cycleEnds = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const FrameData& f = frames[i];
    SCOPED_TRACE("frame " + std::to_string(f.frame));
    EXPECT_EQ(f.walking(), cycle.phaseOf(f) != nullptr);
    if (f.walking()) {
      const GaitPhase& phase = *cycle.phaseOf(f);
      EXPECT_GT(f.cyclePercent, phase.startPercent);
      EXPECT_LE(f.cyclePercent, phase.endPercent);
    } else {
      EXPECT_EQ(f.cyclePercent, 0.0);
    }
    // A cycle ends at 100 %, and the next frame starts another cycle or leaves the cycle.
    EXPECT_EQ(f.cycleEnd, f.walking() && f.cyclePercent == 100.0);
    if (f.cycleEnd && i + 1 < frames.size()) {
      EXPECT_TRUE(!frames[i + 1].walking() || frames[i + 1].cycle == f.cycle + 1);
    }
    cycleEnds += f.cycleEnd;
    for (int side = 0; side < 2; ++side) {
      const bool planted = f.legs[side].stance;
      const bool before = i > 0 && frames[i - 1].legs[side].stance;
      const bool after = i + 1 < frames.size() && frames[i + 1].legs[side].stance;
      const bool landed = i > 0 && planted && !before && !turning(frames[i - 1]);
      const bool lifts = i + 1 < frames.size() && planted && !after && !turning(frames[i + 1]);
      EXPECT_EQ(f.legs[side].footStrike, landed) << "side " << side;
      EXPECT_EQ(f.legs[side].footOff, lifts) << "side " << side;
    }
  }
  EXPECT_EQ(cycleEnds, model.parameters().cycles);
}

/// The gait events the detector finds from contact alone are the published ones, but for
/// the first landing after a turn (contact cannot tell that swing from the turn).
void expectTheDetectorFindsThePublishedEvents(const std::vector<FrameData>& frames) {
  std::vector<std::string> published, detected;
  bool afterTurn = false;
  for (const FrameData& f : frames) {
    afterTurn = afterTurn || turning(f);
    for (int side = 0; side < 2; ++side) {
      const std::string at = std::to_string(side) + "@" + std::to_string(f.frame);
      if (f.legs[side].footOff)
        published.push_back("off " + at);
      if (f.legs[side].footStrike) {
        if (afterTurn)
          afterTurn = false; // the detector misses this one
        else
          published.push_back("strike " + at);
      }
    }
  }
  for (const analysis::GaitEvent& event : analysis::detectGaitEvents(frames).events)
    detected.push_back((event.type == analysis::GaitEventType::FootOff ? "off " : "strike ") +
                       std::to_string(static_cast<int>(event.side)) + "@" +
                       std::to_string(event.frame));
  std::sort(published.begin(), published.end());
  std::sort(detected.begin(), detected.end());
  EXPECT_EQ(published, detected);
}

} // namespace

TEST(ModelRegistry, TheModelKeysWordsAreTheRegisteredVariants) {
  const ConfigKey* key = findConfigKey("model");
  ASSERT_NE(key, nullptr);
  EXPECT_EQ(key->kind, KeyKind::Word);
  std::vector<std::string> words(key->choices.begin(), key->choices.end()), names;
  for (const ModelVariant* variant : builtInVariants())
    names.emplace_back(variant->name());
  EXPECT_EQ(words, names);
  for (const std::string& name : names)
    EXPECT_EQ(findVariant(name)->name(), name);
  EXPECT_EQ(findVariant("nope"), nullptr);
  EXPECT_EQ(std::get<std::string>(defaultValue(*key)), "seed");
  for (const ModelVariant* variant : builtInVariants()) {
    EXPECT_FALSE(variant->meaning().empty()) << variant->name();
    for (std::string_view owned : variant->ownedKeys())
      EXPECT_NE(findConfigKey(owned), nullptr) << variant->name() << " owns " << owned;
  }
  EXPECT_TRUE(findVariant("seed")->ownedKeys().empty());
}

TEST(ModelRegistry, AModelIsWalkedByTheVariantItsParametersName) {
  const GaitModel model{GaitParameters{}};
  EXPECT_EQ(&model.variant(), findVariant("seed"));
  EXPECT_EQ(&GaitModel(reversing()).variant(), findVariant("seed"));
}

TEST(ModelRegistry, AnUnknownModelIsAnIssueOfTheModelKey) {
  GaitParameters p;
  p.model = "nope";
  const auto issues = validateParameters(p);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "model");
  EXPECT_EQ(issues[0].value, "nope");
  EXPECT_EQ(issues[0].allowed, "\"seed\" or \"extended\"");
  EXPECT_THROW(GaitModel{p}, ParameterError);
  GaitParameters q;
  EXPECT_THROW(findConfigKey("model")->set(q, std::string("nope")), std::invalid_argument);
}

TEST(SeedCycle, IsTheSixStatesOfThePaperInEqualPhases) {
  const GaitModel model{GaitParameters{}};
  const CyclePhases& cycle = model.cycle();
  const int n = model.parameters().stepsPerState;
  const char* names[] = {"lift right", "step right", "pivot on right",
                         "lift left",  "step left",  "pivot on left"};
  ASSERT_EQ(cycle.count(), 6);
  EXPECT_EQ(model.framesPerCycle(), 6 * n);
  for (int k = 1; k <= 6; ++k) {
    const GaitPhase& phase = cycle.phase(k);
    EXPECT_EQ(phase.number, k);
    EXPECT_EQ(phase.name, names[k - 1]);
    EXPECT_EQ(phase.label, "State " + std::to_string(k));
    EXPECT_EQ(phase.frames, n);
    EXPECT_EQ(phase.startPercent, (k - 1) * 100.0 / 6.0); // the chart's former bands
    EXPECT_DOUBLE_EQ(phase.startFraction, (k - 1) / 6.0);
    EXPECT_DOUBLE_EQ(phase.endFraction, k / 6.0);
  }
  EXPECT_EQ(cycle.boundaryPercents().back(), 100.0);
  EXPECT_THROW(cycle.phase(0), std::out_of_range);
  EXPECT_THROW(cycle.phase(7), std::out_of_range);
}

TEST(FrameFacts, FollowFromTheFeetInEveryWalkOfTheSeed) {
  for (const GaitParameters& p : {GaitParameters{}, reversing(), paper()}) {
    const GaitModel model(p);
    const auto frames = simulateWalk(model);
    expectFactsFollowFromTheFeet(model, frames);
    expectTheDetectorFindsThePublishedEvents(frames);
  }
}

TEST(FrameFacts, FollowFromTheFeetInTheSevenPhaseVariant) {
  for (const GaitParameters& p : {GaitParameters{}, reversing()}) {
    const GaitModel model = sevenPhaseModel(p);
    const auto frames = simulateWalk(model);
    expectFactsFollowFromTheFeet(model, frames);
    expectTheDetectorFindsThePublishedEvents(frames);
  }
}

TEST(SevenPhaseVariant, WalksItsPhasesInOrderWithTheirOwnLengths) {
  const GaitParameters p;
  const GaitModel model = sevenPhaseModel(p);
  EXPECT_EQ(&model.variant(), &sevenPhaseVariant());
  const int n = p.stepsPerState, hold = SevenPhaseVariant::holdFrames(p);
  ASSERT_NE(hold, n);
  EXPECT_EQ(model.framesPerCycle(), 6 * n + hold);
  const auto frames = simulateWalk(model);
  ASSERT_EQ(static_cast<int>(frames.size()), model.expectedFrameCount());
  EXPECT_EQ(static_cast<int>(frames.size()), 1 + p.cycles * (6 * n + hold));
  // Phase k of cycle c: frames of the phase's length, numbered k, in order.
  int expectedPhase = 1, inPhase = 0, cycle = 1;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const FrameData& f = frames[i];
    ASSERT_TRUE(f.walking());
    EXPECT_EQ(f.state, expectedPhase) << "frame " << i;
    EXPECT_EQ(f.cycle, cycle) << "frame " << i;
    const int length = expectedPhase == 3 ? hold : n;
    if (++inPhase == length) {
      inPhase = 0;
      if (++expectedPhase == 8) {
        expectedPhase = 1;
        ++cycle;
      }
    }
  }
  // Both feet carry the body through the hold.
  for (const FrameData& f : frames)
    if (f.state == 3) {
      EXPECT_TRUE(f.legs[0].stance && f.legs[1].stance) << "frame " << f.frame;
    }
}

TEST(SevenPhaseVariant, MovesLikeTheSeedExceptForTheHold) {
  // The hold moves nothing, so every frame is a frame of the seed's walk (the hold repeats
  // the landing), bit for bit.
  const GaitParameters p;
  const auto seed = simulateWalk(GaitModel(p));
  const auto seven = simulateWalk(sevenPhaseModel(p));
  const int n = p.stepsPerState, hold = SevenPhaseVariant::holdFrames(p);
  for (const FrameData& f : seven) {
    int seedFrame = 0;
    if (f.walking()) {
      const int intoCycle = f.frame - 1 - (f.cycle - 1) * (6 * n + hold);
      const int intoSeedCycle =
          intoCycle < 2 * n ? intoCycle : std::max(2 * n - 1, intoCycle - hold);
      seedFrame = 1 + (f.cycle - 1) * 6 * n + intoSeedCycle;
    }
    const FrameData& s = seed[static_cast<std::size_t>(seedFrame)];
    ASSERT_EQ(f.joints, s.joints) << "frame " << f.frame << " vs the seed's " << seedFrame;
    EXPECT_EQ(f.legs[0].kneeFlexion, s.legs[0].kneeFlexion);
    EXPECT_EQ(f.legs[1].hipAngle, s.legs[1].hipAngle);
    if (f.state != 3) { // the hold is the landing frame again, at State 2
      EXPECT_EQ(SevenPhaseVariant::seedPhaseOf(f.state), s.state) << "frame " << f.frame;
    }
  }
}

TEST(SevenPhaseVariant, StopsAndTurnsAtTheEndOfItsCycle) {
  const GaitModel model = sevenPhaseModel(reversing());
  const auto frames = simulateWalk(model);
  ASSERT_EQ(static_cast<int>(frames.size()), model.expectedFrameCount());
  const int perCycle = model.framesPerCycle();
  // After the first cycle: the stop and the turn, then two cycles the other way.
  EXPECT_TRUE(frames[static_cast<std::size_t>(perCycle)].cycleEnd);
  EXPECT_FALSE(frames[static_cast<std::size_t>(perCycle) + 1].walking());
  EXPECT_EQ(frames.front().direction, 1);
  EXPECT_EQ(frames.back().direction, -1);
  EXPECT_TRUE(frames.back().cycleEnd);
}

TEST(SevenPhaseVariant, ASimulatorCopyContinuesAsTheOriginal) {
  const GaitModel model = sevenPhaseModel();
  WalkSimulator walk(model);
  for (int i = 0; i < 2 * model.parameters().stepsPerState + 2; ++i)
    walk.advance(); // into the hold
  WalkSimulator copy(walk);
  while (!walk.finished()) {
    const FrameData& a = walk.advance();
    const FrameData& b = copy.advance();
    ASSERT_EQ(a.joints, b.joints) << "frame " << a.frame;
  }
  EXPECT_TRUE(copy.finished());
}

TEST(SevenPhaseVariant, KeepsItsVariantWithOtherParameters) {
  GaitParameters p;
  p.stepLength = 0.6;
  const GaitModel model = sevenPhaseModel().withParameters(p);
  EXPECT_EQ(&model.variant(), &sevenPhaseVariant());
  EXPECT_EQ(model.parameters().stepLength, 0.6);
}

TEST(SevenPhaseVariant, CapsTheWalkAtItsOwnFrameCount) {
  // Long phases: a seed walk of this many cycles fits in 32-bit frame numbers, a walk of the
  // longer cycle does not.
  GaitParameters p;
  p.stepsPerState = 10000;
  const int seedCycle = 6 * p.stepsPerState;
  const int sevenCycle = seedCycle + SevenPhaseVariant::holdFrames(p);
  p.cycles = static_cast<int>((kMaxWalkFrames - 1) / seedCycle);
  ASSERT_GT(1 + static_cast<long long>(p.cycles) * sevenCycle, kMaxWalkFrames);
  const auto cycleIssue = [](const std::vector<ParameterIssue>& issues) {
    return std::find_if(issues.begin(), issues.end(),
                        [](const ParameterIssue& issue) { return issue.field == "cycles"; });
  };
  const auto seedIssues = findVariant("seed")->validate(p);
  EXPECT_EQ(cycleIssue(seedIssues), seedIssues.end());
  const auto sevenIssues = sevenPhaseVariant().validate(p);
  const auto issue = cycleIssue(sevenIssues);
  ASSERT_NE(issue, sevenIssues.end());
  EXPECT_EQ(issue->allowed, "integer 1 … " + std::to_string((kMaxWalkFrames - 1) / sevenCycle) +
                                " with steps_per_state = 10000");
}

TEST(CyclePhasesTable, RejectsACycleTheWalkCannotRun) {
  using enum Contact;
  const PhaseSpec stop{"stop here", "S", "S", 4, {Swing, Planted}, Side::Right};
  EXPECT_NO_THROW(CyclePhases({stop}));
  EXPECT_THROW(CyclePhases({}), std::logic_error);
  PhaseSpec noStop = stop;
  noStop.stopSettles.reset();
  EXPECT_THROW(CyclePhases({noStop}), std::logic_error); // the last phase must be a stop
  PhaseSpec plantedSettler = stop;
  plantedSettler.contact = {Planted, Planted};
  EXPECT_THROW(CyclePhases({plantedSettler}), std::logic_error);
  PhaseSpec otherLifts = stop;
  otherLifts.contact = {Swing, Landing}; // the other foot lifts into the next phase
  EXPECT_THROW(CyclePhases({otherLifts}), std::logic_error);
  PhaseSpec empty = stop;
  empty.frames = 0;
  EXPECT_THROW(CyclePhases({empty}), std::logic_error);
  PhaseSpec unnamed = stop;
  unnamed.name.clear();
  EXPECT_THROW(CyclePhases({unnamed}), std::logic_error);
}
