#pragma once
// Gauss-Legendre quadrature nodes and weights on [-1, 1] (Abramowitz & Stegun 25.4.29):
// the roots of P_n by Newton's iteration from Tricomi's estimate cos(pi (i - 1/4) / (n + 1/2)),
// weights 2 / ((1 - x^2) P_n'(x)^2). Exact for polynomials of degree 2n - 1.

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace evtol {

struct GaussLegendre {
  std::vector<double> nodes, weights;

  explicit GaussLegendre(int n) {
    if (n < 1 || n > 64) throw std::invalid_argument("Gauss-Legendre: order must be in 1..64");
    nodes.resize(static_cast<std::size_t>(n));
    weights.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
      double dp = 1.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = x;  // P_0, P_1, then the recurrence up to P_n
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1.0);
        const double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) < 1e-15) break;
      }
      nodes[static_cast<std::size_t>(i)] = x;
      weights[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * dp * dp);
    }
  }

  // The integral over [a, b] of f.
  template <class F>
  double integrate(double a, double b, F&& f) const {
    const double h = 0.5 * (b - a), c = 0.5 * (a + b);
    double s = 0.0;
    for (std::size_t i = 0; i < nodes.size(); ++i) s += weights[i] * f(c + h * nodes[i]);
    return h * s;
  }
};

}  // namespace evtol
