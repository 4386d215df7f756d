#pragma once
// Curves sampled over a stride, for tests that derive gait numbers independently of
// core/analysis (header only).
#include <array>
#include <cstddef>
#include <vector>

namespace gaitscope::testing {

/// Linear interpolation of (t, v) at N evenly spaced points of [t.front(), t.back()]
/// (t increasing, at least two points).
template <std::size_t N>
std::array<double, N> resample(const std::vector<double>& t, const std::vector<double>& v) {
  std::array<double, N> out{};
  for (std::size_t k = 0; k < N; ++k) {
    const double time = t.front() + (t.back() - t.front()) * k / (N - 1.0);
    std::size_t i = 0;
    while (i + 2 < t.size() && t[i + 1] < time)
      ++i;
    out[k] = v[i] + (v[i + 1] - v[i]) * (time - t[i]) / (t[i + 1] - t[i]);
  }
  return out;
}

} // namespace gaitscope::testing
