// The vortex-particle kernel (sim_core/vpm/particle_field.h) against what it must
// reduce to: the singular Biot-Savart law far from a particle, a velocity gradient
// equal to the finite difference of the velocity, a smoothing function that carries
// the particle's whole strength, and results that do not depend on the thread count.

#include "sim_core/vpm/particle_field.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace evtol::vpm {
namespace {

constexpr double kPi = 3.14159265358979323846;

ParticleField random_field(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ParticleField f;
  for (int i = 0; i < n; ++i) f.add({u(gen), u(gen), u(gen)}, {u(gen), u(gen), u(gen)}, 0.2 + 0.1 * (u(gen) + 1.0));
  return f;
}

TEST(VpmKernel, FarFromAParticleTheVelocityIsBiotSavart) {
  ParticleField f;
  const Vec3 alpha(0.3, -0.2, 0.5);
  f.add(Vec3::Zero(), alpha, 0.05);
  for (const Vec3& x : {Vec3(2.0, 0.0, 0.0), Vec3(0.7, -1.1, 0.4), Vec3(0.0, 0.0, -3.0)}) {
    Vec3 u;
    induced_velocity(f, std::span<const Vec3>(&x, 1), std::span<Vec3>(&u, 1));
    // u = alpha x d / (4 pi |d|^3) for a point vortex element.
    const Vec3 exact = alpha.cross(x) / (4.0 * kPi * std::pow(x.norm(), 3));
    // The high-order algebraic kernel's q(rho) = 1 - O(rho^-4): at rho >= 14 below 1e-4.
    EXPECT_NEAR((u - exact).norm() / exact.norm(), 0.0, 1e-4) << x.transpose();
  }
}

TEST(VpmKernel, StretchingIsTheDirectionalDerivativeOfTheVelocity) {
  const ParticleField f = random_field(30, 7);
  const Vec3 x(0.1, 0.25, -0.3), a(0.4, -0.7, 0.2);
  Vec3 u, g;
  induced_velocity(f, std::span<const Vec3>(&x, 1), std::span<Vec3>(&u, 1), std::span<const Vec3>(&a, 1),
                   std::span<Vec3>(&g, 1));
  const double h = 1e-5;
  const Vec3 xp = x + h * a, xm = x - h * a;
  Vec3 up, um;
  induced_velocity(f, std::span<const Vec3>(&xp, 1), std::span<Vec3>(&up, 1));
  induced_velocity(f, std::span<const Vec3>(&xm, 1), std::span<Vec3>(&um, 1));
  const Vec3 fd = (up - um) / (2.0 * h);
  EXPECT_NEAR((g - fd).norm(), 0.0, 1e-6 * fd.norm() + 1e-9);
}

TEST(VpmKernel, TheSmoothingFunctionCarriesTheWholeStrength) {
  // Integral of zeta_sigma over space = 1: the vorticity integrated over a large ball
  // equals alpha (spherical shells, midpoint rule in r; the tail beyond 60 sigma is
  // below 1e-5 of the total).
  ParticleField f;
  const Vec3 alpha(0.0, 0.0, 1.0);
  const double sigma = 0.1;
  f.add(Vec3::Zero(), alpha, sigma);
  double total = 0.0;
  const int n = 60000;
  const double r_max = 60.0 * sigma, dr = r_max / n;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    total += vorticity(f, Vec3(r, 0.0, 0.0)).z() * 4.0 * kPi * r * r * dr;
  }
  EXPECT_NEAR(total, 1.0, 2e-5);
}

TEST(VpmKernel, ResultsDoNotDependOnTheThreadCount) {
  const ParticleField f = random_field(500, 11);
  std::vector<Vec3> t(f.size()), a(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    t[i] = f.position(i) + Vec3(0.01, 0.0, 0.0);
    a[i] = f.alpha(i);
  }
  std::vector<Vec3> u1(t.size()), g1(t.size()), u2(t.size()), g2(t.size());
  induced_velocity(f, t, u1, a, g1, 1);
  induced_velocity(f, t, u2, a, g2, 2);
  for (std::size_t i = 0; i < t.size(); ++i) {
    ASSERT_EQ(u1[i], u2[i]) << i;
    ASSERT_EQ(g1[i], g2[i]) << i;
  }
}

TEST(VpmKernel, CoreSpreadingFollowsTwoNuT) {
  ParticleField f;
  f.add(Vec3::Zero(), Vec3::UnitZ(), 0.1);
  ParticleStepper s(1e-3);
  for (int i = 0; i < 100; ++i) s.step(f, 0.01);
  // sigma^2 = sigma0^2 + 2 nu t
  EXPECT_NEAR(f.sigma[0] * f.sigma[0], 0.01 + 2.0 * 1e-3 * 1.0, 1e-12);
  // A lone particle induces nothing on itself: it stays put.
  EXPECT_EQ(f.position(0), Vec3::Zero());
}

TEST(VpmKernel, BadSizesAreProgrammingErrors) {
  const ParticleField f = random_field(3, 1);
  std::vector<Vec3> t(2), u(3);
  EXPECT_THROW(induced_velocity(f, t, u), std::invalid_argument);
  std::vector<char> keep(2, 1);
  ParticleField g = f;
  EXPECT_THROW(g.compact(keep), std::invalid_argument);
}

}  // namespace
}  // namespace evtol::vpm
