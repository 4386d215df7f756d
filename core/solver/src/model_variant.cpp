// What every variant's validation shares (the ranges and the frame count of the whole walk),
// and the registry of the built-in variants.
#include "gaitscope/solver/model_variant.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include "extended_variant.h"
#include "gaitscope/params/keys.h"
#include "seed_variant.h"

using namespace gaitscope::params;

namespace gaitscope::solver {
namespace {

/// The keys that count frames: the frame count is checked when they are in range.
constexpr std::array<std::string_view, 4> kCountingKeys = {"cycles", "steps_per_state",
                                                           "turn_frames", "reverse_at_cycle"};

std::string valueOf(std::string_view key, const GaitParameters& p) {
  return formatValue(findConfigKey(key)->get(p));
}

/// Frame numbers are 32-bit: the whole walk must fit (about 68 years of walking at 0.01 s).
void checkFrameCount(const GaitParameters& p, const CyclePhases& phases,
                     std::vector<ParameterIssue>& issues) {
  const int framesPerCycle = phases.framesPerCycle();
  const long long frames = walkFrameCount(p, phases);
  if (frames <= kMaxWalkFrames)
    return;
  const long long extra = frames - static_cast<long long>(p.cycles) * framesPerCycle;
  const long long mostCycles = (kMaxWalkFrames - extra) / framesPerCycle;
  issues.push_back({"cycles",
                    valueOf("cycles", p),
                    "integer 1 … " + std::to_string(mostCycles) +
                        " with steps_per_state = " + std::to_string(p.stepsPerState),
                    "the walk would have " + std::to_string(frames) + " frames, more than the " +
                        std::to_string(kMaxWalkFrames) + " a walk can number",
                    {{"steps_per_state", valueOf("steps_per_state", p)}}});
}

/// One built-in variant: its `model` word and the variant.
struct Registered {
  std::string_view name;
  const ModelVariant& (*variant)();
};

constexpr std::array<Registered, 2> kRegistry = {
    {{"seed", &seed::seedVariant}, {"extended", &extended::extendedVariant}}};

// One variant per word of the `model` key, in its order: the two lists cannot drift apart.
static_assert(kRegistry.size() == kModelWords.size(), "one variant per word of the model key");
static_assert(
    [] {
      for (std::size_t i = 0; i < kRegistry.size(); ++i)
        if (kRegistry[i].name != kModelWords[i])
          return false;
      return true;
    }(),
    "the registry names the model key's words, in their order");

} // namespace

long long walkFrameCount(const GaitParameters& p, const CyclePhases& phases) {
  // The rest at frame 0, the start, the cycles, and for a reverse the stop (the walk's settle
  // puts the settling leg down over steps_per_state frames), the turn and the start again.
  const long long start = phases.startFrames();
  const long long extra =
      1 + start +
      (p.reverseAtCycle ? phases.stopFrames(p.stepsPerState) + p.turnFrames + start : 0);
  return extra + static_cast<long long>(p.cycles) * phases.framesPerCycle();
}

void PhaseStepper::start(WalkBody&, int) {
  throw std::logic_error("this model variant declares a start but its stepper has none");
}

void PhaseStepper::stop(WalkBody&, int, int) {
  throw std::logic_error("this model variant declares its own stop but its stepper has none");
}

std::vector<ParameterIssue> ModelVariant::validate(const GaitParameters& parameters) const {
  std::vector<ParameterIssue> issues = rangeIssues(parameters);
  const bool countsInRange =
      std::none_of(issues.begin(), issues.end(), [](const ParameterIssue& issue) {
        return std::find(kCountingKeys.begin(), kCountingKeys.end(), issue.field) !=
               kCountingKeys.end();
      });
  if (countsInRange)
    checkFrameCount(parameters, cycle(parameters), issues);
  if (issues.empty())
    issues = feasibilityIssues(parameters);
  return issues;
}

std::span<const ModelVariant* const> builtInVariants() {
  static const std::array<const ModelVariant*, kRegistry.size()> variants = [] {
    std::array<const ModelVariant*, kRegistry.size()> all{};
    for (std::size_t i = 0; i < kRegistry.size(); ++i) {
      all[i] = &kRegistry[i].variant();
      if (all[i]->name() != kRegistry[i].name)
        throw std::logic_error("the variant registered as \"" + std::string(kRegistry[i].name) +
                               "\" calls itself \"" + std::string(all[i]->name()) + "\"");
    }
    return all;
  }();
  return variants;
}

const ModelVariant* findVariant(std::string_view name) {
  for (const ModelVariant* variant : builtInVariants())
    if (variant->name() == name)
      return variant;
  return nullptr;
}

} // namespace gaitscope::solver
