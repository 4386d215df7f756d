#include "gaitscope/analysis/gait_cycle.h"

#include <stdexcept>
#include <string>

namespace gaitscope::analysis {

void resampleCycle(std::span<const double> timesSeconds, std::span<const double> values,
                   std::span<double> out) {
  if (timesSeconds.size() != values.size()) {
    throw std::invalid_argument("resampleCycle: " + std::to_string(timesSeconds.size()) +
                                " times but " + std::to_string(values.size()) + " values");
  }
  if (timesSeconds.size() < 2 || out.size() < 2) {
    throw std::invalid_argument("resampleCycle: needs at least two samples and two outputs");
  }
  for (std::size_t i = 1; i < timesSeconds.size(); ++i) {
    if (!(timesSeconds[i] > timesSeconds[i - 1])) {
      throw std::invalid_argument("resampleCycle: times must increase (sample " +
                                  std::to_string(i) + ")");
    }
  }
  const double start = timesSeconds.front();
  const double duration = timesSeconds.back() - start;
  const std::size_t last = out.size() - 1;
  std::size_t segment = 0; // values[segment] .. values[segment + 1] bracket the time
  for (std::size_t k = 0; k <= last; ++k) {
    if (k == last) {
      out[k] = values.back(); // exactly the closing foot strike, free of rounding
      break;
    }
    const double time = start + duration * static_cast<double>(k) / static_cast<double>(last);
    while (segment + 2 < timesSeconds.size() && timesSeconds[segment + 1] <= time) {
      ++segment;
    }
    const double t0 = timesSeconds[segment];
    const double t1 = timesSeconds[segment + 1];
    const double fraction = (time - t0) / (t1 - t0);
    out[k] = values[segment] + fraction * (values[segment + 1] - values[segment]);
  }
}

std::array<double, kOutputCycleSamples>
toPercentSamples(const std::array<double, kScoreCycleSamples>& everySecondPercent) {
  std::array<double, kOutputCycleSamples> samples{};
  for (std::size_t k = 0; k < kScoreCycleSamples; ++k) {
    samples[2 * k] = everySecondPercent[k];
  }
  for (std::size_t k = 1; k < kOutputCycleSamples; k += 2) {
    samples[k] = 0.5 * (samples[k - 1] + samples[k + 1]);
  }
  return samples;
}

} // namespace gaitscope::analysis
