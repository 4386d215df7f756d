#pragma once
// sin and cos together, for the per-frame path. glibc's sin/cos are correctly rounded over
// the whole double range and dominate a frame's cost (callgrind: ~64%); joint angles are
// small, so a Cody–Waite reduction by π/2 and the Cephes minimax polynomials on [−π/4, π/4]
// give the same values to a few ulp at a fraction of the cost (tests/core/core_trig_test.cpp).

#include <cmath>

namespace gaitscope::solver::detail {

struct SinCos {
  double sin;
  double cos;
};

/// sin and cos of `x` (radians), a few ulp from std::sin/std::cos for |x| < 1e5.
inline SinCos sinCos(double x) {
  // π/2 split so that n·kPiOver2High is exact for |n| < 2²⁰ (fdlibm's pio2_1, pio2_1t).
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPiOver2High = 1.57079632673412561417e+00;
  constexpr double kPiOver2Low = 6.07710050650619224932e-11;
  if (!(std::abs(x) < 1e5)) {
    return {std::sin(x), std::cos(x)}; // large or non-finite: the library handles it
  }
  // Round to nearest by the 1.5·2⁵² trick (no libm call without SSE4.1).
  constexpr double kRoundMagic = 6755399441055744.0;
  const double n = (x * kTwoOverPi + kRoundMagic) - kRoundMagic;
  const double r = (x - n * kPiOver2High) - n * kPiOver2Low;
  const double z = r * r;
  // Cephes sin.c / cos.c coefficients, valid on [−π/4, π/4].
  const double sinPoly = ((((((1.58962301576546568060e-10 * z - 2.50507477628578072866e-8) * z +
                              2.75573136213857245213e-6) *
                                 z -
                             1.98412698295895385996e-4) *
                                z +
                            8.33333333332211858878e-3) *
                               z -
                           1.66666666666666307295e-1));
  const double cosPoly = (((((-1.13585365213876817300e-11 * z + 2.08757008419747316778e-9) * z -
                             2.75573141792967388112e-7) *
                                z +
                            2.48015872888517045348e-5) *
                               z -
                           1.38888888888730564116e-3) *
                              z +
                          4.16666666666665929218e-2);
  const double s = r + r * z * sinPoly;
  const double c = 1.0 - 0.5 * z + z * z * cosPoly;
  switch (static_cast<long long>(n) & 3) {
  case 0:
    return {s, c};
  case 1:
    return {c, -s};
  case 2:
    return {-s, -c};
  default:
    return {-c, s};
  }
}

/// sin and cos of (a + delta) from those of a, for a predictor: a short series for small
/// steps (error < 1e-14 for |delta| ≤ 0.1), the full evaluation otherwise.
inline SinCos rotated(SinCos a, double delta) {
  SinCos d;
  if (std::abs(delta) <= 0.1) {
    const double z = delta * delta;
    d.sin = delta * (1.0 - z / 6.0 * (1.0 - z / 20.0 * (1.0 - z / 42.0)));
    d.cos = 1.0 - z / 2.0 * (1.0 - z / 12.0 * (1.0 - z / 30.0));
  } else {
    d = sinCos(delta);
  }
  return {a.sin * d.cos + a.cos * d.sin, a.cos * d.cos - a.sin * d.sin};
}

} // namespace gaitscope::solver::detail
