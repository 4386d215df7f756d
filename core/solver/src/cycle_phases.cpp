#include "gaitscope/solver/cycle_phases.h"

#include <stdexcept>
#include <string>

namespace gaitscope::solver {
namespace {

constexpr std::array<Side, 2> kSides = {Side::Right, Side::Left};

std::string phaseText(const GaitPhase& phase) {
  return "phase " + std::to_string(phase.number) + " (" + phase.name + ")";
}

/// A stop after `phase` must agree with walking on into `next`: the settling leg swings at
/// the phase's end (the stop puts it down), the other one is planted then and stays planted
/// into `next`, so the feet that lift after the phase are the same (none) either way. A
/// variant's own stop may also lift a settling leg planted at the phase's end.
void checkStop(const GaitPhase& phase, const GaitPhase& next, bool ownStop) {
  const Side settling = *phase.stopSettles;
  const Side other = settling == Side::Right ? Side::Left : Side::Right;
  if ((!ownStop && phase.planted(settling, phase.frames)) || !phase.planted(other, phase.frames) ||
      !next.planted(other, 1))
    throw std::logic_error(phaseText(phase) +
                           ": a stop must put down the leg that swings at the phase's end, "
                           "while the other carries the body into the next phase");
}

} // namespace

CyclePhases::CyclePhases(std::vector<PhaseSpec> phases, CycleEnds ends)
    : start_(std::move(ends.start)), stopFrames_(ends.stopFrames) {
  if (stopFrames_ < 0)
    throw std::logic_error("a stop cannot have a negative number of frames");
  if (start_ && (start_->frames < 1 || start_->name.empty()))
    throw std::logic_error("a start needs a name and frames");
  if (phases.empty())
    throw std::logic_error("a gait cycle needs at least one phase");
  int first = 0;
  for (PhaseSpec& spec : phases) {
    GaitPhase phase;
    static_cast<PhaseSpec&>(phase) = std::move(spec);
    phase.number = static_cast<int>(phases_.size()) + 1;
    if (phase.frames < 1 || phase.name.empty() || phase.label.empty() || phase.abbreviation.empty())
      throw std::logic_error(phaseText(phase) +
                             ": a phase needs a name, a label, an abbreviation and frames");
    phase.firstFrame = first;
    first += phase.frames;
    phases_.push_back(std::move(phase));
  }
  framesPerCycle_ = first;
  const double perCycle = framesPerCycle_;
  for (GaitPhase& phase : phases_) {
    const int end = phase.firstFrame + phase.frames;
    phase.startFraction = phase.firstFrame / perCycle;
    phase.endFraction = end / perCycle;
    // As FrameData::cyclePercent: 100 × frames / frames per cycle, in this order.
    phase.startPercent = 100.0 * phase.firstFrame / perCycle;
    phase.endPercent = 100.0 * end / perCycle;
  }
  if (!phases_.back().stopSettles)
    throw std::logic_error(phaseText(phases_.back()) +
                           ": the cycle's last phase must be a place to stop");
  for (std::size_t i = 0; i < phases_.size(); ++i)
    if (phases_[i].stopSettles)
      checkStop(phases_[i], phases_[(i + 1) % phases_.size()], ownStop());
  for (const GaitPhase& phase : phases_)
    for (Side side : kSides)
      if (phase.contact[static_cast<int>(side)] == Contact::Landing && phase.frames < 2)
        throw std::logic_error(phaseText(phase) + ": a landing needs a frame in the air first");
}

const GaitPhase& CyclePhases::phase(int number) const {
  if (number < 1 || number > count())
    throw std::out_of_range("no phase " + std::to_string(number) + " in a cycle of " +
                            std::to_string(count()));
  return phases_[static_cast<std::size_t>(number - 1)];
}

const GaitPhase* CyclePhases::phaseOf(const FrameData& frame) const {
  if (!frame.walking() || frame.state > count())
    return nullptr;
  return &phases_[static_cast<std::size_t>(frame.state - 1)];
}

std::vector<double> CyclePhases::boundaryPercents() const {
  std::vector<double> percents;
  for (const GaitPhase& phase : phases_)
    percents.push_back(phase.startPercent);
  percents.push_back(phases_.back().endPercent);
  return percents;
}

} // namespace gaitscope::solver
