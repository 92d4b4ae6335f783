#pragma once
// Time-averaged propeller slipstream (paper 4.1, equations 1-8): the air velocity a
// rotor adds behind itself, in three zones along the wake axis (x from the disc,
// r from the axis):
//
//  contraction, 0 <= x < x0 (eqs. 1-2, after Stone's stream-tube picture):
//    axial   u = k_d(x) v_i inside the contracted radius r_s(x) (smoothed edge), with the
//            vortex-cylinder development k_d = 1 + x / sqrt(x^2 + R^2) (1 at the disc,
//            -> 2 far downstream: momentum theory) and r_s from continuity,
//            (u_inf + v_i) R^2 = (u_inf + k_d v_i) r_s^2;
//    swirl   w = w_s exp(-(r/d)^2) as eq. 2 prints it, d = swirl_width * r_s, w_s from the
//            shaft torque by angular-momentum flux conservation.
//  flow establishment (ZFE), x0 <= x < x_d (eqs. 3-4):
//    axial   u = (1 - c1 xi) u0 [exp(-(r-r_u)^2/b^2) + exp(-(r+r_u)^2/b^2)],
//    swirl   w = w0 exp(-c2 xi) [(r/kb) exp(1-(r/kb)^2) + exp(-((r-r_w)/kb)^2) - exp(-((r+r_w)/kb)^2)],
//            xi = (x - x0)/(x_d - x0), b = b0 + beta (x - x0).
//  established flow (ZEF), x >= x_d (eqs. 5-8): b = b_d + beta (x - x_d) (eq. 8 with
//    beta = 0.2241 in still air; in a moving stream below), the eq.-3 profile, amplitude
//    from axial momentum conservation.
//
// The spread rate in a moving stream. Eq. 8's 0.2241 is a jet's into still fluid (the
// ship-propeller jet the profiles come from), and the paper's own eq. 7 (b ~ x) is
// derived from eq. 6 for a strong jet, u_m / u_inf >> 1; a cruise propeller's wake is a
// weak one (u_m / u_inf ~ 0.2). A slipstream that convects with the free
// stream is a co-flowing jet, whose shear layer grows more slowly, in proportion to the
// velocity difference across it over the sum of the velocities (Abramovich's mixing
// layer: db/dx ~ (1 - m) / (1 + m), m = u_outer / u_inner), here
//    r = u_s0 / (u_s0 + 2 u_inf),   u_s0 = k_d(x0) v_i,
// with the jet's excess over the free stream at the end of the contraction. That holds
// for the part of the excess along the wake axis; an edgewise rotor pushes its excess
// across the stream (the disc normal nearly square to the skewed axis), a jet in
// cross-flow, which mixes at least as fast as a free jet. With `coflow_spread:
// velocity_ratio` the two are weighted by the excess's share along the axis,
//    beta = spread_rate * (c^2 r + 1 - c^2),   c = n . axis,
// so eq. 8's rate in hover and edgewise flight, a tenth of it for PROWIM's propeller
// (u_s0 / u_inf = 0.18), and 1/200-1/300 of it for the paper aircraft's lightly loaded
// rotors in cruise (v_i 0.3 m/s at 55 m/s): their wakes stay tubes in the ZFE over the
// whole airframe (x_d 100-230 R). Nothing here adds the spreading of the rotor's own
// wake turbulence (tip-vortex wandering), which would set a floor under the rate. `none` keeps eq. 8's rate everywhere (the paper as printed). The
// weighting is a modelling choice, not a fit; the propeller-pair validation shows what
// it changes.
// Where the paper leaves numbers open we derive them instead of fitting them:
//  - u0 and w0 match the axial-momentum and angular-momentum fluxes at the end of the
//    contraction (so eqs. 3-4 continue eqs. 1-2 without a jump in either flux);
//  - x_d is where the two axial peaks merge (paper's assumption 1): the sum of two
//    Gaussians at +-r_u is single-peaked once b >= sqrt(2) r_u;
//  - c1 and c2 follow from conserving the two fluxes between x0 and x_d (eq. 6 with
//    F0 = 1, F1 = 1/2 for these profiles); in the ZEF the momentum balance gives the
//    axial amplitude point by point; the swirl keeps decaying as exp(-c2 xi).
// What stays a parameter (SlipstreamParams, config `interference.slipstream`): x0/R, the
// peak offset r_u = r_w and the initial spread b0 as fractions of r0, k, beta, d, the
// profile-drag coefficient of the swirl estimate and the co-flow spread (below). Every one has its default documented in
// config/aircraft/*.yaml and here.
//
// Geometry: positions are measured along the skewed wake axis (the direction of the air
// through the disc, free stream plus induced velocity: Glauert's skew, the same chi as
// the inflow model); the axial increment points along the disc normal (momentum theory),
// the swirl turns with the rotor.

#include "sim_core/math/frames.h"

namespace evtol {

struct SlipstreamParams {
  double contraction_length_over_r = 2.0;  // x0 / R (k_d(2R) = 1.894, r_s = 0.727 R in hover)
  double peak_offset_over_r0 = 0.5;        // r_u / r0 = r_w / r0 (peaks at mid-blade)
  double initial_spread_over_r0 = 0.5;     // b0 / r0
  double tangential_spread_ratio = 1.0;    // k in eq. 4
  double spread_rate = 0.2241;             // db/dx, eq. 8 (used in the ZFE too)
  double swirl_width_over_rs = 0.6;        // d / r_s in eq. 2
  double profile_drag_coefficient = 0.01;  // c_d0 of the profile torque in the swirl estimate
  enum class CoflowSpread { kNone, kVelocityRatio };
  CoflowSpread coflow_spread = CoflowSpread::kVelocityRatio;  // spread_rate in a moving stream (above)
};

// What a rotor's wake needs from the rotor at one instant, body axes.
struct SlipstreamInput {
  Vec3 hub_body_m = Vec3::Zero();
  Vec3 normal_body = Vec3::UnitZ();  // +z_hub: the direction the rotor pushes the air
  Vec3 spin_body = Vec3::UnitZ();    // unit vector of the rotor's angular velocity
  Vec3 vel_air_hub_body_mps = Vec3::Zero();  // free air relative to the hub (no induced part)
  double induced_mps = 0.0;          // mean induced velocity at the disc, along normal (v_i >= 0)
  double torque_nm = 0.0;            // shaft torque (sets the swirl)
  double density_kgpm3 = 1.225;
  double radius_m = 1.0;
  double axial_scale = 1.0;       // VPM correction factors (paper 4.4); 1 = plain model
  double tangential_scale = 1.0;
};

// The parameter set and the profile integrals that depend on it only (computed once).
class SlipstreamModel {
 public:
  explicit SlipstreamModel(const SlipstreamParams& p);
  const SlipstreamParams& params() const { return p_; }
  // The eq.-4 swirl profile's angular-momentum integrals at the ZFE start and end,
  // per b^3: int h r^2 dr and int g h r^2 dr (g: eq.-3 shape, h: eq.-4 shape).
  double j1_start = 0.0, j2_start = 0.0, j1_end = 0.0, j2_end = 0.0;
  // Axial-momentum integrals of the eq.-3 shape per b^2 against t = r_u / b, tabulated
  // on [0, 1/sqrt(2)] for the ZEF's point-by-point amplitude (closed forms in the .cpp).
  static constexpr int kTable = 129;
  double t_max = 0.0;
  double i1_table[kTable] = {}, i2_table[kTable] = {};
  void integrals(double t, double& i1, double& i2) const;

 private:
  SlipstreamParams p_;
};

class Slipstream {
 public:
  Slipstream() = default;
  Slipstream(const SlipstreamModel& model, const SlipstreamInput& in);

  // Air velocity added at `point_body_m` (body axes); zero upstream of the disc, outside
  // the wake, or when the rotor does not push air (v_i = 0).
  Vec3 velocity_body(const Vec3& point_body_m) const;

  // Along-axis and radial coordinates of a point (for tests and plots).
  void wake_coordinates(const Vec3& point_body_m, double& x_m, double& r_m) const;
  // Axial and tangential magnitudes at wake coordinates.
  void profile(double x_m, double r_m, double& axial_mps, double& swirl_mps) const;
  // Axial momentum excess flux int rho (u_inf + u) u dA at station x (numerical, for tests).
  double momentum_flux_n(double x_m) const;
  double angular_momentum_flux_nm(double x_m) const;

  bool active() const { return active_; }
  const SlipstreamInput& input() const { return in_; }  // what the wake was made from
  double x0_m() const { return x0_; }
  double xd_m() const { return xd_; }
  double free_stream_mps() const { return uinf_; }
  double spread_rate() const { return beta_; }  // db/dx in use (after the co-flow scaling)
  double contracted_radius_m(double x_m) const;  // r_s in the contraction zone
  const Vec3& axis_body() const { return axis_; }
  // Wake radius beyond which nothing is added, at station x.
  double reach_m(double x_m) const;

 private:
  double kd(double x) const;
  double axial_amplitude(double b) const;  // ZFE end / ZEF: from axial momentum

  SlipstreamInput in_;
  const SlipstreamModel* m_ = nullptr;
  const SlipstreamParams* p_ = nullptr;
  bool active_ = false;
  Vec3 hub_ = Vec3::Zero(), axis_ = Vec3::UnitZ(), normal_ = Vec3::UnitZ(), spin_ = Vec3::UnitZ();
  double R_ = 1.0, vi_ = 0.0, uinf_ = 0.0, rho_ = 1.225, H_ = 0.0, ka_ = 1.0, kt_ = 1.0;
  double x0_ = 0.0, xd_ = 0.0, r0_ = 0.0, b0_ = 0.0, bd_ = 0.0, ru_ = 0.0, beta_ = 0.2241, k_ = 1.0;
  double u0_ = 0.0, w0_ = 0.0, c1_ = 0.0, c2_ = 0.0;
  double momentum_ = 0.0;  // axial momentum excess flux / (2 pi rho), conserved downstream
  double cone_r_ = 0.0, cone_a_ = 0.0, cone_b_ = 0.0, kappa_in_ = 0.0;  // reach <= max(cone_r, cone_a + cone_b x)
};

// Torque estimate of a rotor from momentum theory and a profile-drag term, for the
// swirl (the inflow state gives v_i; this gives Q without evaluating the blades):
//   T = 2 rho A v_i |V' |,  V' = free stream through the disc plus v_i along the normal;
//   P = T (V_n + v_i) + rho A (Omega R)^3 sigma c_d0 / 8 (1 + 4.65 mu^2);  Q = P / Omega.
double slipstream_torque_estimate(double induced_mps, const Vec3& vel_air_hub_body_mps, const Vec3& normal_body,
                                  double omega_radps, double radius_m, double solidity, double density_kgpm3,
                                  double profile_drag_coefficient);

}  // namespace evtol
