// The propeller slipstream (sim_core/interference/slipstream.h, paper 4.1): its limits
// against momentum theory and the vortex-cylinder development (../shared/refdata/
// formulas.md), and the conservation laws its parameters are derived from.

#include "sim_core/interference/slipstream.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace evtol {
namespace {

constexpr double kRho = 1.225;

SlipstreamInput slipstream_hover_input(double R = 1.5, double thrust = 3269.0) {
  SlipstreamInput in;
  in.radius_m = R;
  in.density_kgpm3 = kRho;
  in.induced_mps = std::sqrt(thrust / (2.0 * kRho * std::numbers::pi * R * R));  // momentum theory
  in.normal_body = Vec3::UnitZ();  // pushes air down (+z, NED-like body axes)
  in.spin_body = Vec3::UnitZ();
  in.torque_nm = 500.0;
  return in;
}

TEST(Slipstream, HoverContractionTendsToMomentumTheory) {
  // With a long contraction zone the vortex-cylinder development reaches the far-wake
  // limits: u -> 2 v_i, r -> R / sqrt(2) (formulas.md: momentum theory, vortex cylinder).
  SlipstreamParams p;
  p.contraction_length_over_r = 40.0;
  const SlipstreamModel m(p);
  const SlipstreamInput in = slipstream_hover_input();
  const Slipstream s(m, in);
  const double R = in.radius_m;
  double u, w;
  s.profile(39.0 * R, 0.0, u, w);
  EXPECT_NEAR(u / in.induced_mps, 2.0, 2e-3 * 2.0);
  EXPECT_NEAR(s.contracted_radius_m(39.0 * R) / R, 1.0 / std::sqrt(2.0), 1e-3);
  // The tabulated development at x/R = 1 and 2: v/v0 1.707, 1.894; r/R 0.765, 0.727.
  s.profile(1.0 * R, 0.0, u, w);
  EXPECT_NEAR(u / in.induced_mps, 1.707, 1e-3);
  EXPECT_NEAR(s.contracted_radius_m(1.0 * R) / R, 0.765, 1e-3);
  EXPECT_NEAR(s.contracted_radius_m(2.0 * R) / R, 0.727, 1e-3);
  s.profile(0.0, 0.5 * R, u, w);
  EXPECT_NEAR(u, in.induced_mps, 1e-6);  // at the disc: the disc's induced velocity
  s.profile(1.0 * R, 0.9 * R, u, w);
  EXPECT_LT(u, 0.01 * in.induced_mps) << "outside the contracted stream tube";
}

TEST(Slipstream, SpreadRateFollowsTheVelocityRatioInAMovingStream) {
  // Eq. 8's rate in hover (a jet into still air); in axial flight scaled by the mixing
  // layer's velocity ratio u_s0 / (u_s0 + 2 u_inf) (slipstream.h), with u_s0 = k_d(x0) v_i;
  // in edgewise flight weighted back towards eq. 8's by the excess's share across the axis.
  for (auto mode : {SlipstreamParams::CoflowSpread::kVelocityRatio, SlipstreamParams::CoflowSpread::kNone}) {
    SlipstreamParams p;
    p.coflow_spread = mode;
    const SlipstreamModel m(p);
    SlipstreamInput in = slipstream_hover_input();
    EXPECT_DOUBLE_EQ(Slipstream(m, in).spread_rate(), 0.2241);
    in.vel_air_hub_body_mps = Vec3(0.0, 0.0, 30.0);
    in.induced_mps = 3.0;
    const Slipstream s(m, in);
    const double us0 = (1.0 + 2.0 / std::sqrt(5.0)) * 3.0;  // x0 = 2 R
    const bool scaled = mode == SlipstreamParams::CoflowSpread::kVelocityRatio;
    EXPECT_NEAR(s.spread_rate(), scaled ? 0.2241 * us0 / (us0 + 60.0) : 0.2241, 1e-12);
    // Edgewise (the excess across the stream): mostly eq. 8's rate again.
    SlipstreamInput edge = in;
    edge.vel_air_hub_body_mps = Vec3(30.0, 0.0, 0.0);
    const Slipstream e(m, edge);
    const Vec3 axis = Vec3(30.0, 0.0, 3.0).normalized();
    const double c2 = axis.z() * axis.z(), u_along = 30.0 * axis.x();
    EXPECT_NEAR(e.spread_rate(), scaled ? 0.2241 * (c2 * us0 / (us0 + 2.0 * u_along) + 1.0 - c2) : 0.2241, 1e-12);
    if (scaled) {
      EXPECT_GT(e.spread_rate(), 0.97 * 0.2241);
    }
    // Slower growth keeps the wake narrower and faster on its axis far downstream.
    double u_axis, u_edge, w;
    s.profile(20.0 * in.radius_m, 0.0, u_axis, w);
    s.profile(20.0 * in.radius_m, 2.5 * in.radius_m, u_edge, w);
    if (scaled) {
      EXPECT_GT(u_axis, 1.5 * 3.0) << "still most of the far-wake excess 2 v_i";
      EXPECT_LT(u_edge, 0.01 * u_axis) << "nothing two and a half radii out";
    } else {
      EXPECT_LT(u_axis, 1.0 * 3.0) << "spread over several radii";
      EXPECT_GT(u_edge, 0.3 * u_axis);
    }
  }
}

class Conservation : public ::testing::TestWithParam<double> {};

TEST_P(Conservation, AxialAndAngularMomentumFluxesAreKeptDownstream) {
  // The ZFE and ZEF amplitudes are derived from conserving the axial-momentum excess
  // and the angular-momentum fluxes of the contraction's end (eq. 6 with F0 = 1,
  // F1 = 1/2), so the numerical fluxes must agree at every station.
  const double u_inf = GetParam();
  const SlipstreamModel m{SlipstreamParams{}};
  SlipstreamInput in = slipstream_hover_input();
  in.vel_air_hub_body_mps = Vec3(0.0, 0.0, u_inf);  // axial flight: air comes through the disc
  if (u_inf > 0.0) in.induced_mps = 3.0;
  const Slipstream s(m, in);
  ASSERT_TRUE(s.active());
  const double R = in.radius_m;
  // Reference: the top-hat flux at the contraction's end, (u_inf + u_s) u_s r0^2 / 2 per 2 pi rho.
  const double r0 = s.contracted_radius_m(s.x0_m());
  const double kd = 1.0 + 2.0 / std::sqrt(5.0);  // x0 = 2 R
  const double us = kd * in.induced_mps;
  const double ref = 2.0 * std::numbers::pi * kRho * 0.5 * (u_inf + us) * us * r0 * r0;
  // The smoothed stream-tube edge (2 % of r_s wide) costs a little of it in the contraction.
  EXPECT_NEAR(s.momentum_flux_n(s.x0_m() * 0.9999), ref, 0.03 * ref);
  // Exact at the ZFE's ends and everywhere in the ZEF; in between, the paper's linear
  // decay (eq. 3) with a linearly growing b is within a few per cent of it.
  for (double x : {s.x0_m() * 1.0001, s.xd_m() * 0.9999, s.xd_m() * 1.0001, 3.0 * s.xd_m(), std::max(10.0 * R, 1.5 * s.xd_m())}) {
    EXPECT_NEAR(s.momentum_flux_n(x), ref, 0.005 * ref) << "x/R " << x / R;
  }
  EXPECT_NEAR(s.momentum_flux_n(0.5 * (s.x0_m() + s.xd_m())), ref, 0.05 * ref);
  const double h0 = s.angular_momentum_flux_nm(s.x0_m() * 1.0001);
  EXPECT_NEAR(h0, in.torque_nm, 0.005 * in.torque_nm) << "the swirl carries the shaft torque";
  EXPECT_NEAR(s.angular_momentum_flux_nm(s.xd_m() * 0.9999), in.torque_nm, 0.005 * in.torque_nm);
  EXPECT_NEAR(s.angular_momentum_flux_nm(s.x0_m() * 0.9999), in.torque_nm, 0.03 * in.torque_nm);
  // Hover: the flux at the contraction's end is rho A v_i^2 k_d(x0) = T k_d / 2.
  if (u_inf == 0.0) {
    EXPECT_NEAR(ref, 3269.0 * kd / 2.0, 1e-6 * 3269.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Slipstream, Conservation, ::testing::Values(0.0, 30.0, 80.0));

TEST(Slipstream, TwoAxialPeaksMergeAtTheEndOfTheZfe) {
  // Paper 4.1, assumption 1: bimodal in the ZFE, single-peaked from x_d on.
  const SlipstreamModel m{SlipstreamParams{}};
  const Slipstream s(m, slipstream_hover_input());
  auto u_at = [&](double x, double r) {
    double u, w;
    s.profile(x, r, u, w);
    return u;
  };
  const double x_mid = 0.5 * (s.x0_m() + s.xd_m());
  const double r0 = s.contracted_radius_m(s.x0_m());
  EXPECT_LT(u_at(x_mid, 0.0), u_at(x_mid, 0.5 * r0)) << "a dip on the axis in the ZFE";
  const double x_after = s.xd_m() + 0.5 * 1.5;
  for (double r = 0.05; r < 3.0; r += 0.05) EXPECT_LE(u_at(x_after, r), u_at(x_after, 0.0) + 1e-12) << r;
  // The swirl decays downstream (c2 > 0) and the axial peak too (c1 > 0).
  double u1, w1, u2, w2;
  s.profile(s.x0_m() * 1.001, 0.5 * r0, u1, w1);
  s.profile(s.xd_m() * 0.999, 0.5 * r0, u2, w2);
  EXPECT_LT(u2, u1);
}

TEST(Slipstream, GeometryUpstreamOutsideAndSwirlSense) {
  const SlipstreamModel m{SlipstreamParams{}};
  SlipstreamInput in = slipstream_hover_input();
  in.hub_body_m = Vec3(1.0, 2.0, -1.0);
  const Slipstream s(m, in);
  EXPECT_EQ(s.velocity_body(in.hub_body_m + Vec3(0.0, 0.0, -0.5)), Vec3::Zero()) << "upstream of the disc";
  EXPECT_EQ(s.velocity_body(in.hub_body_m + Vec3(10.0, 0.0, 1.0)), Vec3::Zero()) << "far outside";
  // Below the disc at half radius: axial along the normal (+z), swirl with the rotor:
  // spin +z, point at +x from the axis -> swirl along +y.
  const Vec3 v = s.velocity_body(in.hub_body_m + Vec3(0.6, 0.0, 0.5));
  EXPECT_GT(v.z(), 0.9 * in.induced_mps);
  EXPECT_GT(v.y(), 0.0);
  EXPECT_NEAR(v.x(), 0.0, 1e-12);
  in.spin_body = -Vec3::UnitZ();
  EXPECT_LT(Slipstream(m, in).velocity_body(in.hub_body_m + Vec3(0.6, 0.0, 0.5)).y(), 0.0);
}

TEST(Slipstream, ObliqueFlowSkewsTheWakeAxis) {
  // Edgewise flow: the wake leaves along the free stream plus the induced velocity
  // (Glauert's skew, tan chi = mu / lambda); the axial increment stays along the normal.
  const SlipstreamModel m{SlipstreamParams{}};
  SlipstreamInput in = slipstream_hover_input();
  in.induced_mps = 4.0;
  in.vel_air_hub_body_mps = Vec3(-20.0, 0.0, 2.0);  // air from +x, slightly through the disc
  const Slipstream s(m, in);
  const Vec3 axis = Vec3(-20.0, 0.0, 6.0).normalized();
  EXPECT_NEAR((s.axis_body() - axis).norm(), 0.0, 1e-12);
  EXPECT_NEAR(std::atan2(20.0, 6.0), std::acos(s.axis_body().dot(Vec3::UnitZ())), 1e-12);
  const Vec3 on_axis = s.velocity_body(in.hub_body_m + 2.0 * axis);
  EXPECT_GT(on_axis.z(), 0.0);
  EXPECT_EQ(s.velocity_body(in.hub_body_m + Vec3(2.0, 0.0, 0.6)), Vec3::Zero()) << "the upwind side is clear";
}

TEST(Slipstream, NoInducedVelocityNoWake) {
  const SlipstreamModel m{SlipstreamParams{}};
  SlipstreamInput in = slipstream_hover_input();
  in.induced_mps = 0.0;
  EXPECT_FALSE(Slipstream(m, in).active());
  in.induced_mps = 5.0;
  in.vel_air_hub_body_mps = Vec3(0.0, 0.0, -20.0);  // fast descent: the air comes up through the disc
  EXPECT_FALSE(Slipstream(m, in).active()) << "no slipstream model in the windmill state";
}

TEST(Slipstream, TorqueEstimateIsMomentumPowerPlusProfilePower) {
  // Hover: P = T v_i + rho A (Omega R)^3 sigma cd0 / 8 with T = 2 rho A v_i^2.
  const double R = 1.5, vi = 13.9, omega = 100.0, sigma = 0.2417, cd0 = 0.01;
  const double A = std::numbers::pi * R * R;
  const double T = 2.0 * kRho * A * vi * vi;
  const double P = T * vi + kRho * A * std::pow(omega * R, 3) * sigma * cd0 / 8.0;
  EXPECT_NEAR(slipstream_torque_estimate(vi, Vec3::Zero(), Vec3::UnitZ(), omega, R, sigma, kRho, cd0), P / omega,
              1e-9 * P);
}

}  // namespace
}  // namespace evtol
