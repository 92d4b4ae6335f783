// The lateral-directional derivatives of the paper's aircraft in fixed-wing flight (issue
// 23, item 4), part by part, against estimates that share nothing with the model's
// lattice, blade elements or fuselage table but the geometry. Interference off: the
// estimates are of isolated parts (with it on, every derivative here moves by under 3 %
// except the rotors' Y_r and the wing's L_r, which are small). Each derivative is
// dimensional (N per m/s of v, N m per m/s, N m per rad/s), from central differences of
// the azimuth-averaged model about the level trim at 90 deg tilt, sea level.
//
// Estimates (sources, and what they leave out):
// - V-tail: Purser & Campbell's simplified vee-tail theory (NACA Report 823, 1945): each
//   panel's normal force follows the flow angle normal to it, so the side-force slope is
//   the flat tail's lift slope times sin^2(dihedral). The flat tail's slope for the
//   antisymmetric (sideslip) loading: Helmbold's relation (DATCOM 4.1.3.2) at the aspect
//   ratio of one panel, (b/2)^2 / (S/2), since the loading vanishes at the root of a vee
//   with no body to reflect it (our reading; the report's side-force correction chart is
//   not reproduced). Arms: the panels' mean-aerodynamic-chord quarter point; the rolling
//   moment also has the panels' normal forces about the root (arm s_mac / sin(dihedral)).
//   No sidewash (the model has no wing-body sidewash either).
// - Fuselage side force: DATCOM 4.2.1.1, C_Y_beta = -2 S_0 / S_ref at the station x_0 =
//   (0.378 + 0.527 x_1 / l) l behind the nose, x_1 where dS/dx is most negative (no wing-body
//   factor K_i: the model has none). Yaw moment: Raymer's empirical fuselage term (Aircraft
//   Design, 5th ed., eq. 16.50), C_n_beta = -1.3 Vol / (S b) (D/W), i.e. N_beta = -1.3 q Vol.
// - Rotors at 90 deg tilt, each a propeller in yaw: De Young's normal-force slope (J.
//   Aircraft 2(3), 1965, a fit of Ribner's NACA Reports 819/820), per rad on the disc and
//   free-stream dynamic pressure, C_N_alpha = 4.25 s_e / (1 + 2 s_e) sin(beta_0.75 + 8 deg)
//   (1 + a), s_e = 2/3 the solidity, beta_0.75 the blade angle at 0.75 R, (1 + a) the
//   momentum inflow's mass-flow gain (a under 1 % at cruise). Each rotor's hub sees
//   v - r z... from the body rates (omega x r_hub): Y_v, N_v = x Y_v, L_v = -z Y_v, and the
//   rate terms from the same slope with the hub's lateral and vertical velocity; the yaw
//   damping's axial part (a hub at y sees u - r y) uses the rotors' own thrust change with
//   speed from the model (X_u of the rotors, printed): kinematics, not an independent slope.
// - Wing roll damping: strip theory over the trapezoidal planform, C_l_p = -(a/12)(1 + 3 lambda)
//   / (1 + lambda) (Etkin & Reid, Dynamics of Flight, 3rd ed., 5.x), with the lift slope of
//   the antisymmetric loading from lifting-line theory, a = 2 pi A / (A + 4) (exact for the
//   elliptic wing in roll).

#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "sim_core/aircraft/aircraft_config.h"
#include "sim_core/analysis/averaged_dynamics.h"
#include "sim_core/analysis/modes.h"
#include "sim_core/components/vortex_lattice.h"
#include "sim_core/environment/atmosphere.h"
#include "sim_core/math/units.h"
#include "support/data_file.h"
#include "support/fixed_wing_trim.h"

namespace evtol {
namespace {

enum Part { kRotors, kWing, kTail, kFuselage, kParts };

struct Loads {
  Vec3 f[kParts], m[kParts];  // force (N), moment about the CG (N m), body axes
};

struct Model {
  AircraftParams params;
  Aircraft aircraft;
  VortexLattice lattice;
  int tail = -1;
  explicit Model(AircraftParams p) : params(std::move(p)), aircraft(params), lattice(params.surfaces) {
    for (std::size_t k = 0; k < params.surfaces.size(); ++k) {
      if (params.surfaces[k].name == "vtail") tail = static_cast<int>(k);
    }
  }
};

AircraftParams without_interference() {
  AircraftParams p = load_aircraft_file(test::source_path("config/aircraft/paper_evtol.yaml"));
  p.interference.propeller_wing = p.interference.propeller_tail = p.interference.propeller_propeller = false;
  return p;
}

Loads loads_at(const Model& m, const TrimResult& t, const Vec3& dv_body, const Vec3& domega_body) {
  Aircraft::Workspace ws = m.aircraft.make_workspace();
  RigidBodyState s = RigidBody::read(m.aircraft.body_slice().data(t.state));
  s.vel_body_mps += dv_body;
  s.omega_body_radps += domega_body;
  const AveragedDynamics d = averaged_dynamics(m.aircraft, t.controls, s, ws);
  Loads l;
  l.f[kRotors] = d.loads.rotors.force_body_n;
  l.m[kRotors] = d.loads.rotors.moment_body_nm;
  // The tail's share of the lattice: its panels' forces (lift and induced drag) at their
  // bound vortices' midpoints (the lattice does not depend on the azimuth without
  // interference, so the last sample's panel forces are the average's).
  l.f[kTail] = l.m[kTail] = Vec3::Zero();
  for (int i = 0; i < m.lattice.panel_count(); ++i) {
    const VortexPanel& pan = m.lattice.panels()[static_cast<std::size_t>(i)];
    if (pan.surface != m.tail) continue;
    const Vec3 f = ws.lattice_out.panel_force_body_n[static_cast<std::size_t>(i)];
    l.f[kTail] += f;
    l.m[kTail] += (0.5 * (pan.a + pan.b)).cross(f);
  }
  l.f[kWing] = d.loads.surfaces.force_body_n - l.f[kTail];
  l.m[kWing] = d.loads.surfaces.moment_body_nm - l.m[kTail];
  l.f[kFuselage] = d.loads.fuselage.force_body_n;
  l.m[kFuselage] = d.loads.fuselage.moment_body_nm;
  return l;
}

// d(loads)/d(perturbation) by central differences.
struct Derivative {
  Vec3 f[kParts], m[kParts];
};

Derivative derivative(const Model& m, const TrimResult& t, const Vec3& dv, const Vec3& dw, double h) {
  const Loads a = loads_at(m, t, dv * h, dw * h), b = loads_at(m, t, -dv * h, -dw * h);
  Derivative d;
  for (int k = 0; k < kParts; ++k) {
    d.f[k] = (a.f[k] - b.f[k]) / (2.0 * h);
    d.m[k] = (a.m[k] - b.m[k]) / (2.0 * h);
  }
  return d;
}

// Helmbold's lift slope (DATCOM 4.1.3.2, incompressible, section slope 2 pi), per rad.
double helmbold(double aspect, double tan_half_chord_sweep) {
  return 2.0 * kPi * aspect /
         (2.0 + std::sqrt(aspect * aspect * (1.0 + tan_half_chord_sweep * tan_half_chord_sweep) + 4.0));
}

// The ROBIN-like body of tools/fuselage/robin_like_table.py (its radius law, length
// 7.5 m, nose at x = +3 m): volume and DATCOM's S_0.
struct Body {
  double volume_m3 = 0.0, s0_m2 = 0.0;
};

Body robin_like_body() {
  const double L = 7.5, r_max = 0.75;
  auto radius = [&](double s) {
    if (s < 1.5) return r_max * std::sqrt(std::max(0.0, 1.0 - std::pow((1.5 - s) / 1.5, 2)));
    if (s < 3.5) return r_max;
    return r_max + (0.125 - r_max) * (s - 3.5) / (L - 3.5);
  };
  Body b;
  const int n = 4000;
  double x1 = 0.0, most_negative = 0.0;
  for (int i = 0; i < n; ++i) {
    const double s = (i + 0.5) * L / n, r = radius(s);
    b.volume_m3 += kPi * r * r * L / n;
    const double ds = 1e-4, dsdx = kPi * (std::pow(radius(s + ds), 2) - std::pow(radius(s - ds), 2)) / (2 * ds);
    if (dsdx < most_negative - 1e-9) most_negative = dsdx, x1 = s;
  }
  const double x0 = (0.378 + 0.527 * x1 / L) * L;
  b.s0_m2 = kPi * std::pow(radius(x0), 2);
  return b;
}

struct DerivativeCase {
  const char* name;
  double model, estimate, tolerance;  // tolerance on |model / estimate - 1|
};

void check(const std::vector<DerivativeCase>& cases, double v) {
  for (const DerivativeCase& c : cases) {
    const double err = c.model / c.estimate - 1.0;
    std::printf("  %2.0f m/s %-34s model %10.1f  estimate %10.1f  error %+6.1f %%\n", v, c.name, c.model, c.estimate,
                100.0 * err);
    EXPECT_LT(std::abs(err), c.tolerance) << c.name << " at " << v << " m/s";
  }
}

class LateralDerivatives : public ::testing::TestWithParam<double> {};

TEST_P(LateralDerivatives, AgainstStripTheoryDatcomAndPropellerNormalForce) {
  const double v = GetParam();
  const Model m(without_interference());
  const TrimResult t = test::fixed_wing_trim(m.aircraft, v);
  ASSERT_TRUE(t.converged);
  const double rho = isa(0.0).density_kgpm3, q = 0.5 * rho * v * v;

  const Derivative dv = derivative(m, t, Vec3::UnitY(), Vec3::Zero(), 0.5);   // per m/s of v
  const Derivative du = derivative(m, t, Vec3::UnitX(), Vec3::Zero(), 0.5);   // per m/s of u
  const Derivative dp = derivative(m, t, Vec3::Zero(), Vec3::UnitX(), 0.02);  // per rad/s of p
  const Derivative dr = derivative(m, t, Vec3::Zero(), Vec3::UnitZ(), 0.02);  // per rad/s of r

  // --- V-tail (Purser & Campbell) ---
  const LiftingSurfaceParams& vt = m.params.surfaces[static_cast<std::size_t>(m.tail)];
  const double s_tail = m.lattice.reference_area_m2(m.tail), half = 0.5 * vt.span_m, lam = vt.taper;
  const double panel_aspect = half * half / (0.5 * s_tail);
  const double tan_half = std::tan(vt.sweep_quarter_chord_rad) - (1.0 / panel_aspect) * (1.0 - lam) / (1.0 + lam);
  const double a_panel = helmbold(panel_aspect, tan_half);
  const double sin_g = std::sin(vt.dihedral_rad);
  const double yv_tail = -q * s_tail * a_panel * sin_g * sin_g / v;
  const double eta_mac = (1.0 + 2.0 * lam) / (3.0 * (1.0 + lam));  // of the half span, along the panel
  const Vec3 mac_qc = vt.root_quarter_chord_body_m +
                      Vec3(-eta_mac * half * std::tan(vt.sweep_quarter_chord_rad), 0.0, 0.0) +
                      eta_mac * half * Vec3(0.0, 0.0, -sin_g);  // the side force's line (y cancels)
  const double x_t = mac_qc.x();
  const double roll_arm = -vt.root_quarter_chord_body_m.z() + eta_mac * half / sin_g;  // above the CG, + up

  // --- Fuselage (DATCOM, Raymer) ---
  const Body body = robin_like_body();
  const double yv_fus = -2.0 * q * body.s0_m2 / v;
  const double nv_fus = -1.3 * q * body.volume_m3 / v;

  // --- Rotors (De Young / Ribner), each at its hub ---
  double yv_rot = 0.0, nv_rot = 0.0, lv_rot = 0.0, lp_rot = 0.0, nr_rot = 0.0;
  const double xu_rot_each = du.f[kRotors].x() / m.aircraft.rotor_count();
  Aircraft::Workspace ws = m.aircraft.make_workspace();  // its rotor_thrust_n: each rotor's trim thrust
  averaged_dynamics(m.aircraft, t.controls, RigidBody::read(m.aircraft.body_slice().data(t.state)), ws);
  for (int i = 0; i < m.aircraft.rotor_count(); ++i) {
    const RotorParams& rp = m.aircraft.rotor(i).params();
    const double sigma_e = 2.0 / 3.0 * rp.solidity();
    double pitch75 = 0.0;  // built-in pitch at 0.75 R, linear between elements
    for (std::size_t k = 0; k + 1 < rp.elements.size(); ++k) {
      const BladeElement &e0 = rp.elements[k], &e1 = rp.elements[k + 1];
      const double r75 = 0.75 * rp.radius_m;
      if (e0.r_m <= r75 && r75 <= e1.r_m) pitch75 = e0.pitch_rad + (e1.pitch_rad - e0.pitch_rad) * (r75 - e0.r_m) / (e1.r_m - e0.r_m);
    }
    const double beta75 = pitch75 + t.controls.rotor_collective_rad[static_cast<std::size_t>(i)];
    const double thrust = ws.rotor_thrust_n[static_cast<std::size_t>(i)];
    const double area = rp.disc_area_m2();
    // Momentum: T = 2 rho A V^2 a (1 + a).
    const double a_in = 0.5 * (-1.0 + std::sqrt(1.0 + 2.0 * thrust / (rho * area * v * v)));
    const double cna = 4.25 * sigma_e / (1.0 + 2.0 * sigma_e) * std::sin(beta75 + deg_to_rad(8.0)) * (1.0 + a_in);
    const double y_v = -q * area * cna / v;  // N per m/s of hub lateral (or vertical) velocity
    const Vec3 hub = m.params.rotors[static_cast<std::size_t>(i)].rotor.hub_pos_body_m;
    yv_rot += y_v;
    nv_rot += hub.x() * y_v;
    lv_rot += -hub.z() * y_v;
    // p: the hub moves with (0, -p z, p y): side force -z p Y_v (roll -z), normal force y p Z_w
    // (roll y), Z_w = Y_v for a disc facing the flow.
    lp_rot += (hub.z() * hub.z() + hub.y() * hub.y()) * y_v;
    // r: the hub moves with (-r y, r x, 0): side force x r Y_v (yaw x), axial -r y X_u (yaw -y).
    nr_rot += hub.x() * hub.x() * y_v + hub.y() * hub.y() * xu_rot_each;
    if (i == 0) {
      std::printf("  %2.0f m/s rotor 0: thrust %.0f N, beta_0.75 %.1f deg, sigma_e %.3f, a %.4f, C_N_alpha %.3f /rad\n", v,
                  thrust, rad_to_deg(beta75), sigma_e, a_in, cna);
    }
  }

  // --- Wing roll damping (strip theory) ---
  const LiftingSurfaceParams& wing = m.params.surfaces[0];
  const double s_wing = m.lattice.reference_area_m2(0), b = wing.span_m, aspect = b * b / s_wing;
  const double clp = -(2.0 * kPi * aspect / (aspect + 4.0)) / 12.0 * (1.0 + 3.0 * wing.taper) / (1.0 + wing.taper);
  const double lp_wing = q * s_wing * b * b * clp / (2.0 * v);

  std::printf("  %2.0f m/s: V-tail S %.2f m2, panel aspect %.2f, slope %.2f /rad, arm x %.2f m, roll arm %.2f m; "
              "body Vol %.2f m3, S_0 %.3f m2; wing A %.2f, C_l_p %.3f; rotors' X_u %.1f N/(m/s) each\n",
              v, s_tail, panel_aspect, a_panel, x_t, roll_arm, body.volume_m3, body.s0_m2, aspect, clp, xu_rot_each);

  const double yv_total = dv.f[kRotors].y() + dv.f[kWing].y() + dv.f[kTail].y() + dv.f[kFuselage].y();
  const double nv_total = dv.m[kRotors].z() + dv.m[kWing].z() + dv.m[kTail].z() + dv.m[kFuselage].z();
  check({
            {"V-tail Y_v", dv.f[kTail].y(), yv_tail, 0.25},
            {"V-tail N_v", dv.m[kTail].z(), x_t * yv_tail, 0.25},
            {"V-tail L_v", dv.m[kTail].x(), roll_arm * yv_tail, 0.20},
            {"V-tail N_r", dr.m[kTail].z(), x_t * x_t * yv_tail, 0.20},
            {"fuselage Y_v", dv.f[kFuselage].y(), yv_fus, 0.45},
            {"fuselage N_v", dv.m[kFuselage].z(), nv_fus, 0.35},
            // With the annular inflow (radial loading, swirl) the rotors' errors are at
            // 80 m/s (55): Y_v +6.3 % (+3.3), L_v +6.4 % (+3.6), L_p +25.7 % (+22.9), N_r
            // +10.5 % (+12.6); with the uniform 3-state inflow they were +1.5, +1.6, +16, +6 %.
            // De Young's slope knows only the solidity and blade angle (a uniform disc).
            {"rotors Y_v", dv.f[kRotors].y(), yv_rot, 0.08},
            {"rotors L_v", dv.m[kRotors].x(), lv_rot, 0.08},
            {"rotors L_p", dp.m[kRotors].x(), lp_rot, 0.30},
            {"rotors N_r", dr.m[kRotors].z(), nr_rot, 0.15},
            {"wing L_p", dp.m[kWing].x(), lp_wing, 0.15},
            {"whole aircraft Y_v", yv_total, yv_tail + yv_fus + yv_rot, 0.10},
        },
        v);
  // The rotors' yaw moments in sideslip nearly cancel (front and rear hubs' arms sum to
  // zero: 2 (0.8 + 3.05 - 3.85) m), so the estimate is of the order of the model's rotor
  // moments from rotor to rotor differences and is compared in absolute terms: within 10 % of
  // the V-tail's moment.
  std::printf("  %2.0f m/s rotors N_v: model %.1f, estimate %.1f N m/(m/s); whole aircraft N_v %.1f (estimate %.1f)\n", v,
              dv.m[kRotors].z(), nv_rot, nv_total, x_t * yv_tail + nv_fus + nv_rot);
  EXPECT_LT(std::abs(dv.m[kRotors].z() - nv_rot), 0.1 * std::abs(x_t * yv_tail));
  // The directional stability is marginal: the fuselage's Munk moment (the model's table,
  // 30 % above Raymer's empirical body term) cancels the V-tail (22 % below the vee-tail
  // theory), so the model is neutral to slightly unstable (N_v < 0) where the estimates
  // make the aircraft weathercock-stable. Both stated here, so a change shows.
  EXPECT_GT(x_t * yv_tail + nv_fus + nv_rot, 0.0);
  EXPECT_LT(std::abs(nv_total), 0.25 * dv.m[kTail].z());
}

INSTANTIATE_TEST_SUITE_P(PaperAircraftCruise, LateralDerivatives, ::testing::Values(55.0, 80.0),
                         [](const ::testing::TestParamInfo<double>& i) {
                           return "At" + std::to_string(static_cast<int>(i.param)) + "mps";
                         });

}  // namespace
}  // namespace evtol
