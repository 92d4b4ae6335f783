#pragma once
// atan2 for the blade-element loop, where the library call is a fifth of the cost.
// Octant reduction to t = min/max in [0, 1], then atan(t) = pi/4 + atan((t-1)/(t+1))
// for t > tan(pi/8), so the polynomial only sees |u| <= tan(pi/8):
//   atan(u) = u P(u^2), P of degree 8 in u^2, fitted by least squares on Chebyshev
//   nodes by tools/math/fit_atan.py (max error 1.2e-14 rad there).
// Pure arithmetic, so deterministic; differs from std::atan2 by < 1e-13 rad.

#include <cmath>

#include "sim_core/math/units.h"

namespace evtol {

inline double fast_atan2(double y, double x) noexcept {
  constexpr double kTanPi8 = 0.41421356237309503;
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = ax > ay ? ax : ay, lo = ax > ay ? ay : ax;
  if (hi == 0.0) return std::atan2(y, x);  // signed zeros as the library has them
  double t = lo / hi;
  double offset = 0.0;
  if (t > kTanPi8) {
    t = (t - 1.0) / (t + 1.0);
    offset = 0.25 * kPi;
  }
  const double s = t * t;
  double p = 0.030925078901926705;
  p = p * s - 0.05893047491000251;
  p = p * s + 0.0756905451287215;
  p = p * s - 0.0907920312745745;
  p = p * s + 0.11110454013260344;
  p = p * s - 0.14285693672363728;
  p = p * s + 0.1999999968271267;
  p = p * s - 0.333333333315701;
  p = p * s + 0.99999999999999;
  double r = offset + t * p;
  if (ay > ax) r = 0.5 * kPi - r;
  if (x < 0.0) r = kPi - r;
  return std::signbit(y) ? -r : r;
}

}  // namespace evtol
