// A thin vortex ring of particles advances at the speed Kelvin's formula gives for
// its core (the vortex-particle issue's first validation).
//
// Kelvin (uniform core of radius a, Lamb, Hydrodynamics, 163):
//   U = Gamma / (4 pi R) [ln(8 R / a) - 1/4].
// A ring made of one line of particles moves with the velocity at its centreline. For
// a thin regularised filament that velocity is the local-induction result
//   U = Gamma / (4 pi R) [ln(4 R / sigma) + D],
//   D = int_0^inf (rho^2 F~(rho) - H(rho - 1) / rho) d rho,  F~ = sigma^3 F (particle_field.h),
// the first term being the singular Biot-Savart integral cut off at an arc length
// sigma on each side (int dtheta / sin(theta/2) = 4 ln cot(theta_c / 4)), D the
// kernel's correction to a sharp cut-off. For the high-order algebraic kernel
// D = ln 2 - 1/2 (quadrature to 1e-10; rho^2 F~ - 1/rho integrates to it in closed
// form), so
//   U = Gamma / (4 pi R) [ln(8 R / sigma) - 1/2],
// which is Kelvin's formula for the uniform core a = e^(1/4) sigma = 1.284 sigma.
// (Saffman's speed of a fully resolved core with the same 2-D vorticity,
// omega = Gamma (2/pi) sigma^4 / (sigma^2 + r^2)^3, is ln(8R/sigma) - 5/12: a single line
// of particles does not resolve its core, and moves 1/12 of the bracket slower; the
// test would see the difference, 2 % of the speed.)
// A second ring with half the core checks the logarithmic dependence on the core.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "sim_core/math/units.h"
#include "sim_core/vpm/particle_field.h"

namespace evtol::vpm {
namespace {

ParticleField ring(double radius, double gamma, double sigma, int n) {
  ParticleField f;
  const double h = 2.0 * kPi * radius / n;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * kPi * (i + 0.5) / n;
    // In the x-y plane, circulation such that the ring moves along +z.
    const Vec3 tangent(-std::sin(t), std::cos(t), 0.0);
    f.add(Vec3(radius * std::cos(t), radius * std::sin(t), 0.0), gamma * h * tangent, sigma);
  }
  return f;
}

double mean_z(const ParticleField& f) {
  double z = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) z += f.z[i];
  return z / static_cast<double>(f.size());
}

double mean_radius(const ParticleField& f) {
  double r = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) r += std::hypot(f.x[i], f.y[i]);
  return r / static_cast<double>(f.size());
}

struct RingRun {
  double speed = 0.0, radius_end = 0.0, strength_change = 0.0;
};

RingRun run_ring(double sigma) {
  const double R = 1.0, gamma = 1.0;
  ParticleField f = ring(R, gamma, sigma, 400);  // spacing 0.016 R: 0.16 and 0.08 of the cores
  double a0 = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) a0 += f.alpha(i).norm();
  ParticleStepper s(0.0, 1);  // inviscid: the core stays what the formula is for; one thread beside ctest -j2
  // A core turns at about Gamma / (2 pi sigma^2); a tenth of a radian per step keeps the
  // Adams-Bashforth step (weakly unstable for pure rotation) well behaved.
  const double dt = 0.1 * 2.0 * kPi * sigma * sigma / gamma;
  const int steps = static_cast<int>(std::lround(3.0 / dt));  // the ring travels about 1 R
  for (int i = 0; i < steps; ++i) s.step(f, dt);
  double a1 = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) a1 += f.alpha(i).norm();
  return {mean_z(f) / (dt * steps), mean_radius(f), a1 / a0 - 1.0};
}

double ring_speed(double R, double gamma, double sigma) {
  return gamma / (4.0 * kPi * R) * (std::log(8.0 * R / sigma) - 0.5);
}

TEST(VpmRing, AdvancesAtKelvinsSpeedForItsCore) {
  for (double sigma : {0.05, 0.1}) {
    const RingRun r = run_ring(sigma);
    const double theory = ring_speed(1.0, 1.0, sigma);
    std::printf("ring sigma/R %.2f: %.5f vs %.5f (%+.2f %%)\n", sigma, r.speed, theory, 100.0 * (r.speed / theory - 1.0));
    // Thin-core theory holds to O((sigma/R)^2 ln(R/sigma)): below 0.5 % here. Measured: -0.01 and -0.02 %.
    EXPECT_NEAR(r.speed / theory, 1.0, 0.005) << "sigma " << sigma << ": " << r.speed << " vs " << theory;
    // A ring neither grows nor shrinks, nor stretches its vorticity.
    EXPECT_NEAR(r.radius_end, 1.0, 1e-3) << sigma;
    EXPECT_NEAR(r.strength_change, 0.0, 1e-3) << sigma;
  }
}

TEST(VpmRing, ThinnerCoresMoveFasterByTheLogarithm) {
  const double u1 = run_ring(0.05).speed, u2 = run_ring(0.1).speed;
  // U(sigma/2) - U(sigma) = Gamma ln 2 / (4 pi R)
  EXPECT_NEAR(u1 - u2, std::log(2.0) / (4.0 * kPi), 0.01 * std::log(2.0) / (4.0 * kPi));
}

}  // namespace
}  // namespace evtol::vpm
