#pragma once
// Prandtl's tip-loss factor F(f) = 2/pi acos(exp(-f)) (Leishman, Principles of
// Helicopter Aerodynamics, 2nd ed., 3.3.8), f = b (1 - r/R) / (2 (r/R) |sin phi|),
// for the blade-element loop, where exp and acos were a fifth of a rotor
// evaluation.
//
// F has a square-root singularity at f = 0 (F ~ 2/pi sqrt(2 f)), so it is
// tabulated in s = sqrt(f), where g(s) = F(s^2) is smooth (odd and analytic), on
// 0 <= s <= sqrt(12) with step 1/128, values and slopes, and evaluated by cubic
// Hermite interpolation: |error| < 2e-11 (tests/unit/prandtl_tip_loss_test.cpp
// checks 1e-10 against the closed form). Beyond f = 12, 1 - F < 4e-6 and F = 1.
// Pure arithmetic on a table built once: deterministic.

#include <array>
#include <cmath>

#include "sim_core/math/units.h"

namespace evtol {

class PrandtlTipLoss {
 public:
  static constexpr double kFMax = 12.0;  // F = 1 beyond

  // F at f >= 0 (f given as the quotient num / den, den > 0, so that the common
  // case f >= 12 costs no division). A NaN argument gives 1, not a table index from a
  // NaN (undefined behaviour, once a SIGSEGV): the NaN reaches the state through the
  // other terms and the divergence guard (sim/divergence_guard.h) names it.
  static double factor(double num, double den) noexcept {
    if (!(num < kFMax * den)) return 1.0;
    const double s = std::sqrt(num / den) * kInvStep;
    int i = static_cast<int>(s);
    if (i > kIntervals - 1) i = kIntervals - 1;
    const double t = s - i;
    const Node& a = table()[static_cast<std::size_t>(i)];
    const Node& b = table()[static_cast<std::size_t>(i) + 1];
    // Hermite basis with slopes per unit t.
    const double t2 = t * t, t3 = t2 * t;
    return a.g + (a.slope * t) + (3.0 * (b.g - a.g) - 2.0 * a.slope - b.slope) * t2 +
           (2.0 * (a.g - b.g) + a.slope + b.slope) * t3;
  }

  // The closed form, for the table and the tests.
  static double exact(double f) { return (2.0 / kPi) * std::acos(std::exp(-f)); }

  static constexpr double kInvStep = 128.0;  // s step 1/128
  // sqrt(12) * 128 = 443.4: 444 intervals reach past s = sqrt(12).
  static constexpr int kIntervals = 444;
  // The nodes as consecutive pairs g(s_i), h g'(s_i), i = 0 .. kIntervals (the vectorised
  // blade loop, blade_row_avx2.cpp, reads node i and i + 1 as four doubles).
  static const double* node_data() noexcept { return &table()[0].g; }

 private:
  struct Node {
    double g, slope;  // g(s_i) and h g'(s_i)
  };
  static_assert(sizeof(Node) == 2 * sizeof(double));
  static const std::array<Node, kIntervals + 1>& table() noexcept {
    static const std::array<Node, kIntervals + 1> t = [] {
      std::array<Node, kIntervals + 1> n{};
      for (int i = 0; i <= kIntervals; ++i) {
        const double s = i / kInvStep;
        const double e = std::exp(-s * s);
        // g'(s) = 2/pi 2 s e / sqrt(1 - e^2); its limit at s = 0 is 2/pi sqrt(2).
        const double root = std::sqrt(-std::expm1(-2.0 * s * s));
        const double dg = i == 0 ? (2.0 / kPi) * std::sqrt(2.0) : (2.0 / kPi) * 2.0 * s * e / root;
        n[static_cast<std::size_t>(i)] = {exact(s * s), dg / kInvStep};
      }
      return n;
    }();
    return t;
  }
};

}  // namespace evtol
