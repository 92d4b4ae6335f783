#include "sim_core/components/vortex_lattice.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "sim_core/math/units.h"

namespace evtol {
namespace {

LiftingSurfaceParams rectangular(double aspect_ratio, int n_span, int n_chord) {
  LiftingSurfaceParams s;
  s.name = "wing";
  s.root_chord_m = 1.0;
  s.span_m = aspect_ratio;
  s.panels_spanwise = n_span;
  s.panels_chordwise = n_chord;
  return s;
}

VortexLatticeInput at_alpha(double alpha_rad, double V = 50.0) {
  VortexLatticeInput in;
  in.vel_air_body_mps = -V * Vec3(std::cos(alpha_rad), 0.0, std::sin(alpha_rad));
  in.density_kgpm3 = 1.225;
  return in;
}

double lift_coefficient(const VortexLatticeOutput& o, double alpha, double area, double V = 50.0) {
  const Vec3 e_lift(std::sin(alpha), 0.0, -std::cos(alpha));
  return o.force_body_n.dot(e_lift) / (0.5 * 1.225 * V * V * area);
}

TEST(VortexLattice, StraightWingLiftSlopeFollowsHelmbold) {
  // Helmbold/DATCOM (refdata/formulas.md), kappa = 1, no sweep:
  // CL_alpha = 2 pi A / (2 + sqrt(A^2 + 4)), a semi-empirical fit of lifting-surface
  // results. Reached with 20 x 4 panels per half: 4.5-5.7 % below it for
  // rectangular wings of A 4-12 (uniform spanwise spacing converges from above,
  // slowly; at A = 100 the lattice gives 6.09 against 6.16).
  for (double ar : {4.0, 6.0, 8.0, 12.0}) {
    const VortexLattice vl({rectangular(ar, 20, 4)});
    auto out = vl.make_output();
    auto ws = vl.make_workspace();
    const double a = deg_to_rad(4.0);
    vl.evaluate(at_alpha(a), ws, out);
    const double slope = lift_coefficient(out, a, vl.reference_area_m2(0)) / a;
    const double helmbold = 2.0 * kPi * ar / (2.0 + std::sqrt(ar * ar + 4.0));
    EXPECT_NEAR(slope / helmbold, 0.95, 0.01) << "AR " << ar << ": " << slope << " vs " << helmbold;
  }
}

TEST(VortexLattice, DeflectedControlsSolveExactlyByWoodbury) {
  // The low-rank update must equal a dense solve with the rotated normals.
  LiftingSurfaceParams s = rectangular(7.5, 20, 2);
  s.control_chord_fraction = 0.3;
  s.controls = {{"aileron_right", 0.6, 0.9, ControlSurfaceParams::Side::kRight},
                {"aileron_left", 0.6, 0.9, ControlSurfaceParams::Side::kLeft},
                {"flap", 0.1, 0.5, ControlSurfaceParams::Side::kBoth}};
  const VortexLattice vl({s});
  ASSERT_EQ(vl.control_count(), 3);
  const double defl[3] = {deg_to_rad(12.0), deg_to_rad(-7.0), deg_to_rad(20.0)};
  VortexLatticeInput in = at_alpha(deg_to_rad(5.0));
  in.omega_body_radps = Vec3(0.1, -0.05, 0.02);
  in.deflection_rad = defl;
  auto out = vl.make_output();
  auto ws = vl.make_workspace();
  vl.evaluate(in, ws, out);

  const int n = vl.panel_count();
  Eigen::MatrixXd A(n, n);
  Eigen::VectorXd r(n);
  for (int i = 0; i < n; ++i) {
    const VortexPanel& p = vl.panels()[static_cast<std::size_t>(i)];
    Vec3 normal = p.normal;
    if (p.control >= 0) {
      const double d = defl[p.control];
      normal = std::cos(d) * p.normal + std::sin(d) * p.normal_rate;
    }
    for (int j = 0; j < n; ++j) A(i, j) = vl.horseshoe_velocity(j, p.control_point).dot(normal);
    r[i] = -(in.vel_air_body_mps - in.omega_body_radps.cross(p.control_point)).dot(normal);
  }
  const Eigen::VectorXd direct = A.partialPivLu().solve(r);
  EXPECT_LT((out.gamma - direct).cwiseAbs().maxCoeff(), 1e-10 * direct.cwiseAbs().maxCoeff());
}

TEST(VortexLattice, ControlSignsLiftAndRoll) {
  LiftingSurfaceParams s = rectangular(7.5, 20, 2);
  s.control_chord_fraction = 0.3;
  s.controls = {{"aileron_right", 0.6, 0.9, ControlSurfaceParams::Side::kRight},
                {"aileron_left", 0.6, 0.9, ControlSurfaceParams::Side::kLeft}};
  const VortexLattice vl({s});
  auto out = vl.make_output();
  auto ws = vl.make_workspace();
  const double zero[2] = {0.0, 0.0};
  VortexLatticeInput in = at_alpha(deg_to_rad(4.0));
  in.deflection_rad = zero;
  vl.evaluate(in, ws, out);
  const double lift0 = -out.force_body_n.z();
  // Right aileron trailing edge down: more lift on the right, rolls left (-x moment).
  const double right_down[2] = {deg_to_rad(10.0), 0.0};
  in.deflection_rad = right_down;
  vl.evaluate(in, ws, out);
  EXPECT_GT(-out.force_body_n.z(), lift0);
  EXPECT_LT(out.moment_body_nm.x(), 0.0);
  // Symmetric wing, no deflection: no roll, no side force.
  in.deflection_rad = zero;
  vl.evaluate(in, ws, out);
  EXPECT_NEAR(out.moment_body_nm.x(), 0.0, 1e-9 * lift0);
  EXPECT_NEAR(out.force_body_n.y(), 0.0, 1e-9 * lift0);
}

}  // namespace
}  // namespace evtol

namespace evtol {
namespace {

TEST(VortexLattice, UniformExternalVelocityEqualsAChangedFreeStream) {
  // The interference hook: the same velocity added at every control point is the
  // same flow as a free stream changed by it (forces use the hook too).
  const VortexLattice vl({rectangular(6.0, 10, 2)});
  auto a = vl.make_output(), b = vl.make_output();
  auto ws = vl.make_workspace();
  const Vec3 u(2.0, -1.0, -3.0);
  VortexLatticeInput in = at_alpha(deg_to_rad(3.0));
  std::vector<Vec3> ext(static_cast<std::size_t>(vl.panel_count()), u);
  in.vel_external_body_mps = ext;
  vl.evaluate(in, ws, a);
  VortexLatticeInput changed = at_alpha(deg_to_rad(3.0));
  changed.vel_air_body_mps += u;
  vl.evaluate(changed, ws, b);
  EXPECT_LT((a.gamma - b.gamma).cwiseAbs().maxCoeff(), 1e-12 * b.gamma.cwiseAbs().maxCoeff());
  EXPECT_LT((a.force_body_n - b.force_body_n).norm(), 1e-9 * b.force_body_n.norm());
  // A local upwash on a few panels raises only the lift near them.
  std::vector<Vec3> local(ext.size(), Vec3::Zero());
  for (int i = 0; i < 4; ++i) local[static_cast<std::size_t>(i)] = Vec3(0.0, 0.0, -5.0);
  VortexLatticeInput l = at_alpha(deg_to_rad(3.0));
  l.vel_external_body_mps = local;
  auto c = vl.make_output();
  vl.evaluate(l, ws, c);
  auto d = vl.make_output();
  vl.evaluate(at_alpha(deg_to_rad(3.0)), ws, d);
  EXPECT_GT(-c.force_body_n.z(), -d.force_body_n.z());
  EXPECT_GT(c.gamma[0], d.gamma[0]);
}

}  // namespace
}  // namespace evtol

#include "sim_core/config/airfoil_loader.h"

namespace evtol {
namespace {

// A high-aspect-ratio wing with the paper's wing section, so the strips behave
// nearly two-dimensionally and the section correction can be checked against the
// table itself.
struct SectionWing {
  std::shared_ptr<const AirfoilTable> af =
      load_airfoil(std::string(EVTOL_SOURCE_DIR) + "/config/airfoils/naca64a223.yaml");
  VortexLattice vl;
  SectionWing() : vl({[this] {
      LiftingSurfaceParams s = rectangular(20.0, 20, 2);
      s.airfoil = af;
      return s;
    }()}) {}
  double cl(double alpha_deg, double* cd = nullptr) const {
    auto out = vl.make_output();
    auto ws = vl.make_workspace();
    const double a = deg_to_rad(alpha_deg);
    vl.evaluate(at_alpha(a), ws, out);
    if (cd) *cd = out.force_body_n.dot(Vec3(-std::cos(a), 0.0, -std::sin(a))) / (0.5 * 1.225 * 2500.0 * vl.reference_area_m2(0));
    return lift_coefficient(out, a, vl.reference_area_m2(0));
  }
};

TEST(VortexLatticeSections, ZeroLiftAngleIsTheSections) {
  const SectionWing w;
  const double a0 = w.vl.zero_lift_alpha_rad(0);
  EXPECT_NEAR(w.af->lookup(a0, 0.0).cl, 0.0, 1e-9);
  EXPECT_LT(a0, deg_to_rad(-1.0));  // cambered: about -1.55 deg (PROVENANCE.md)
  EXPECT_NEAR(w.cl(rad_to_deg(a0)), 0.0, 1e-9);
  // At zero lift there is no induced drag: the drag is the section's profile drag.
  double cd = 0.0;
  w.cl(rad_to_deg(a0), &cd);
  EXPECT_NEAR(cd / w.af->lookup(a0, 0.0).cd, 1.0, 0.01);
}

TEST(VortexLatticeSections, StallCapsLiftAtTheSectionsMaximum) {
  // CL rises, peaks no higher than the section's CLmax, and falls past stall.
  const SectionWing w;
  double cl_max = 0.0, alpha_at_max = 0.0;
  for (double a = 0.0; a <= 40.0; a += 1.0) {
    const double c = w.cl(a);
    if (c > cl_max) {
      cl_max = c;
      alpha_at_max = a;
    }
  }
  double section_max = 0.0;
  for (double a = 0.0; a <= 30.0; a += 0.1) section_max = std::max(section_max, w.af->lookup(deg_to_rad(a), 0.0).cl);
  EXPECT_LE(cl_max, section_max + 1e-9);
  EXPECT_GT(cl_max, 0.95 * section_max);  // a 2-D-like wing reaches it
  EXPECT_LT(w.cl(40.0), 0.9 * cl_max);
  EXPECT_GT(alpha_at_max, 15.0);
}

}  // namespace
}  // namespace evtol

namespace evtol {
namespace {

TEST(VortexLattice, EllipticWingHasTheMinimumInducedDrag) {
  // Prandtl's lifting-line result: an elliptic planform (untwisted) has elliptic
  // loading, CDi = CL^2 / (pi A), span efficiency e = 1 (Anderson, Fundamentals of
  // Aerodynamics, 5.3.1). Reached with 20 x 2 panels per half: e = 1.023 (1.014 with
  // 40 per half), from the near-field Kutta-Joukowski forces. The rectangular wing of
  // the same A comes out at e = 0.998, above lifting-line theory's ~0.95 (Anderson
  // Fig. 5.20): near-field induced drag is known to converge slowly at the tips; a
  // Trefftz-plane evaluation is the better estimator (not done yet).
  auto span_efficiency = [](bool elliptic) {
    LiftingSurfaceParams s = rectangular(8.0, 20, 2);
    s.elliptic = elliptic;
    const VortexLattice vl({s});
    auto out = vl.make_output();
    auto ws = vl.make_workspace();
    const double a = deg_to_rad(5.0), V = 50.0;
    vl.evaluate(at_alpha(a, V), ws, out);
    const double q = 0.5 * 1.225 * V * V, S = vl.reference_area_m2(0);
    const double cl = out.force_body_n.dot(Vec3(std::sin(a), 0.0, -std::cos(a))) / (q * S);
    const double cdi = out.force_body_n.dot(Vec3(-std::cos(a), 0.0, -std::sin(a))) / (q * S);
    const double ar = 8.0 * 8.0 / S;
    return cl * cl / (kPi * ar * cdi);
  };
  const double e_elliptic = span_efficiency(true), e_rect = span_efficiency(false);
  std::printf("  span efficiency: elliptic %.4f, rectangular %.4f\n", e_elliptic, e_rect);
  // Near-field drag comes out low, so e slightly above 1: bound it on both sides.
  EXPECT_GT(e_elliptic, 0.995);
  EXPECT_LT(e_elliptic, 1.025);
  EXPECT_LT(e_rect, e_elliptic);
}

}  // namespace
}  // namespace evtol

#include "sim_core/config/lifting_surface_config.h"

namespace evtol {
namespace {

TEST(VortexLatticeSections, VerticalAndReversedFlowFallBackToStripTheory) {
  // A wing in vertical climb (air from above) is a flat plate across the flow: its
  // force is the plate's normal force, tilted from the vertical only by the wing's 8 deg
  // incidence (horizontal part about tan 8 deg = 0.14 of the vertical). The paper's wing (8.54 m^2, nearly normal to
  // the flow) and V-tail (4.5 m^2 at 38 deg dihedral, which sees cos^2(38 deg) of the
  // dynamic pressure across its span) with the Viterna CDmax of their tables (1.25,
  // 1.29): about q (8.54 x 1.2 + 4.5 x 0.62 x 1.2 x 0.79) = 220 N at 5 m/s.
  const VortexLattice vl(load_lifting_surfaces_file(std::string(EVTOL_SOURCE_DIR) +
                                                    "/config/wings/paper_wing_vtail.yaml"));
  auto out = vl.make_output();
  auto ws = vl.make_workspace();
  const double zero[4] = {0.0, 0.0, 0.0, 0.0};
  VortexLatticeInput in;
  in.density_kgpm3 = 1.225;
  in.deflection_rad = zero;
  in.vel_air_body_mps = Vec3(0.0, 0.0, 5.0);  // climbing: the air moves down past the body
  vl.evaluate(in, ws, out);
  EXPECT_GT(out.force_body_n.z(), 170.0);
  EXPECT_LT(out.force_body_n.z(), 270.0);
  EXPECT_LT(std::abs(out.force_body_n.x()), (std::tan(deg_to_rad(8.0)) + 0.05) * out.force_body_n.z());
  // Flying backwards at 20 m/s: the air comes from the trailing edge and the drag
  // pushes the aircraft forward (against its motion), not back.
  in.vel_air_body_mps = Vec3(20.0, 0.0, 0.0);
  vl.evaluate(in, ws, out);
  EXPECT_GT(out.force_body_n.x(), 0.0);
}

TEST(VortexLatticeSections, LiftEnvelopeIsContinuousInMach) {
  // CLmax differs between the Mach tables; the strip cap must not jump with alpha.
  const SectionWing w;
  double prev = w.cl(23.0);
  for (double a = 23.1; a <= 26.0; a += 0.1) {
    const double c = w.cl(a);
    EXPECT_LT(std::abs(c - prev), 0.02) << a;
    prev = c;
  }
}

}  // namespace
}  // namespace evtol

namespace evtol {
namespace {

// Direct reference for one evaluation: the deflected dense system, and the
// Kutta-Joukowski force of each panel with the full (three-component) induced
// velocity of the output circulations at its bound midpoint.
struct DirectLattice {
  Eigen::VectorXd gamma;
  std::vector<Vec3> panel_force;
};
DirectLattice direct_solution(const VortexLattice& vl, const VortexLatticeInput& in,
                              const Eigen::VectorXd& gamma_out) {
  const int n = vl.panel_count();
  Eigen::MatrixXd A(n, n);
  Eigen::VectorXd r(n);
  auto onset = [&](const Vec3& p, int i) {
    Vec3 u = in.vel_air_body_mps - in.omega_body_radps.cross(p);
    if (!in.vel_external_body_mps.empty()) u += in.vel_external_body_mps[static_cast<std::size_t>(i)];
    return u;
  };
  for (int i = 0; i < n; ++i) {
    const VortexPanel& p = vl.panels()[static_cast<std::size_t>(i)];
    Vec3 normal = p.normal;
    if (p.control >= 0) {
      const double d = in.deflection_rad[static_cast<std::size_t>(p.control)];
      normal = std::cos(d) * p.normal + std::sin(d) * p.normal_rate;
    }
    for (int j = 0; j < n; ++j) A(i, j) = vl.horseshoe_velocity(j, p.control_point).dot(normal);
    r[i] = -onset(p.control_point, i).dot(normal);
  }
  DirectLattice d;
  d.gamma = A.partialPivLu().solve(r);
  for (int i = 0; i < n; ++i) {
    const VortexPanel& p = vl.panels()[static_cast<std::size_t>(i)];
    const Vec3 mid = 0.5 * (p.a + p.b);
    Vec3 v = onset(mid, i);
    for (int j = 0; j < n; ++j) v += gamma_out[j] * vl.horseshoe_velocity(j, mid);
    d.panel_force.push_back((in.density_kgpm3 * gamma_out[i]) * v.cross(p.b - p.a));
  }
  return d;
}

TEST(VortexLattice, KeptPartsFollowTheirInputsAndEqualADirectSolve) {
  // The workspace keeps the external field's part and the capacitance
  // factorisation between evaluations (header, "Cost per evaluation"). Whatever
  // came before, an evaluation must equal a fresh workspace's to the bit, and the
  // direct dense solve and Biot-Savart sum to rounding.
  LiftingSurfaceParams s = rectangular(7.5, 12, 2);
  s.control_chord_fraction = 0.3;
  s.dihedral_rad = deg_to_rad(5.0);
  s.controls = {{"aileron_right", 0.6, 0.9, ControlSurfaceParams::Side::kRight},
                {"aileron_left", 0.6, 0.9, ControlSurfaceParams::Side::kLeft}};
  const VortexLattice vl({s});
  const std::size_t n = static_cast<std::size_t>(vl.panel_count());
  std::vector<Vec3> ext_a(n), ext_b(n, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) { const double t = static_cast<double>(i); ext_a[i] = Vec3(0.3 * std::sin(0.7 * t), 0.1, -2.0 * std::cos(0.3 * t)); }
  ext_b[3] = Vec3(0.0, 0.0, -4.0);  // one panel only: the sparse path
  const double d1[2] = {deg_to_rad(8.0), deg_to_rad(-3.0)}, d2[2] = {deg_to_rad(-5.0), 0.0};
  struct Case {
    const std::vector<Vec3>* ext;
    const double* defl;
    Vec3 omega;
  };
  const std::vector<Case> cases = {{&ext_a, d1, Vec3(0.1, -0.05, 0.02)}, {&ext_a, d1, Vec3(0.0, 0.2, 0.0)},
                                   {&ext_b, d1, Vec3(0.1, -0.05, 0.02)}, {nullptr, d2, Vec3::Zero()},
                                   {&ext_a, d2, Vec3(-0.1, 0.0, 0.1)},   {&ext_a, d1, Vec3(0.1, -0.05, 0.02)}};
  auto ws = vl.make_workspace();
  auto kept = vl.make_output();
  for (std::size_t c = 0; c < cases.size(); ++c) {
    VortexLatticeInput in = at_alpha(deg_to_rad(4.0 + static_cast<double>(c)));
    in.omega_body_radps = cases[c].omega;
    in.deflection_rad = std::span<const double>(cases[c].defl, 2);
    if (cases[c].ext) in.vel_external_body_mps = *cases[c].ext;
    vl.evaluate(in, ws, kept);
    auto fresh_ws = vl.make_workspace();
    auto fresh = vl.make_output();
    vl.evaluate(in, fresh_ws, fresh);
    EXPECT_TRUE(kept.gamma == fresh.gamma) << "case " << c;
    EXPECT_TRUE(kept.force_body_n == fresh.force_body_n) << "case " << c;
    const DirectLattice d = direct_solution(vl, in, kept.gamma);
    EXPECT_LT((kept.gamma - d.gamma).cwiseAbs().maxCoeff(), 1e-10 * d.gamma.cwiseAbs().maxCoeff()) << "case " << c;
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_LT((kept.panel_force_body_n[i] - d.panel_force[i]).norm(), 1e-9 * kept.force_body_n.norm())
          << "case " << c << " panel " << i;
    }
  }
}

// A linear wind over the wing given as the gradient input (solved through nine precomputed
// columns) is the same air as the external velocities G p_i at the control points (the
// n x n external part): equal to rounding, with and without deflections and a further
// external field, whatever the workspace kept from the calls before (gradient on, off,
// changed).
TEST(VortexLattice, AWindGradientIsTheSameAirAsItsExternalVelocities) {
  LiftingSurfaceParams s = rectangular(7.5, 12, 2);
  s.control_chord_fraction = 0.3;
  s.dihedral_rad = deg_to_rad(5.0);
  s.controls = {{"aileron_right", 0.6, 0.9, ControlSurfaceParams::Side::kRight},
                {"aileron_left", 0.6, 0.9, ControlSurfaceParams::Side::kLeft}};
  const VortexLattice vl({s});
  const std::size_t n = static_cast<std::size_t>(vl.panel_count());
  std::vector<Vec3> other(n);
  for (std::size_t i = 0; i < n; ++i) other[i] = Vec3(0.2, -0.1 * std::sin(0.5 * static_cast<double>(i)), -1.0);
  Mat3 G1, G2;
  G1 << 0.01, -0.02, 0.0, 0.03, 0.0, 0.01, 0.2, -0.15, 0.05;
  G2 << 0.0, 0.0, 0.0, -0.1, 0.0, 0.0, 0.05, 0.3, 0.0;
  const double d1[2] = {deg_to_rad(6.0), deg_to_rad(-2.0)}, d0[2] = {0.0, 0.0};
  struct Case {
    Mat3 G;
    const double* defl;
    bool other;
  };
  // The last three: deflected in one field, undeflected in another, deflected again in that
  // other with the same deflections (the deflected rows' kept part must follow the field).
  const std::vector<Case> cases = {{G1, d1, false}, {G1, d1, false}, {G2, d1, true}, {Mat3::Zero(), d1, true},
                                   {G1, d0, false}, {G2, d0, true},  {Mat3::Zero(), d1, false}, {G2, d1, false},
                                   {Mat3::Zero(), d1, true}, {Mat3::Zero(), d0, false}, {Mat3::Zero(), d1, false}};
  auto ws_g = vl.make_workspace();
  auto ws_e = vl.make_workspace();
  auto out_g = vl.make_output();
  auto out_e = vl.make_output();
  std::vector<Vec3> ext(n);
  for (std::size_t c = 0; c < cases.size(); ++c) {
    VortexLatticeInput in = at_alpha(deg_to_rad(3.0 + static_cast<double>(c)));
    in.omega_body_radps = Vec3(0.05, -0.02, 0.01);
    in.deflection_rad = std::span<const double>(cases[c].defl, 2);
    VortexLatticeInput by_ext = in;
    for (std::size_t i = 0; i < n; ++i) {
      ext[i] = cases[c].G * vl.panels()[i].control_point + (cases[c].other ? other[i] : Vec3::Zero());
    }
    by_ext.vel_external_body_mps = ext;
    if (cases[c].other) in.vel_external_body_mps = other;
    in.wind_gradient_body_per_s = cases[c].G;
    vl.evaluate(in, ws_g, out_g);
    vl.evaluate(by_ext, ws_e, out_e);
    auto fresh_ws = vl.make_workspace();
    auto fresh = vl.make_output();
    vl.evaluate(by_ext, fresh_ws, fresh);
    EXPECT_TRUE(out_e.gamma == fresh.gamma) << "case " << c << ": the kept parts are another call's";
    EXPECT_LT((out_g.gamma - out_e.gamma).cwiseAbs().maxCoeff(), 1e-10 * out_e.gamma.cwiseAbs().maxCoeff()) << "case " << c;
    EXPECT_LT((out_g.force_body_n - out_e.force_body_n).norm(), 1e-10 * out_e.force_body_n.norm()) << "case " << c;
    EXPECT_LT((out_g.moment_body_nm - out_e.moment_body_nm).norm(), 1e-10 * out_e.moment_body_nm.norm() + 1e-9)
        << "case " << c;
  }
}

TEST(VortexLatticeSections, ScaledStripsInduceWithTheirScaledCirculation) {
  // Past the section's CLmax the strip correction scales circulations; the induced
  // velocity at the other panels must be that of the scaled ones. The aft panel of
  // each strip carries the Kutta-Joukowski force alone (profile drag and the
  // strip-theory blend go to the first), so it compares with the direct sum.
  const SectionWing w;
  const double a = deg_to_rad(17.0);
  VortexLatticeInput in = at_alpha(a);
  auto out = w.vl.make_output();
  auto ws = w.vl.make_workspace();
  w.vl.evaluate(in, ws, out);
  const DirectLattice d = direct_solution(w.vl, in, out.gamma);
  int scaled = 0;
  for (const VortexStrip& st : w.vl.strips()) {
    const int j = st.first_panel;
    if (std::abs(out.gamma[j] / d.gamma[j] - 1.0) > 1e-6) ++scaled;
    const std::size_t aft = static_cast<std::size_t>(j + 1);
    EXPECT_LT((out.panel_force_body_n[aft] - d.panel_force[aft]).norm(), 1e-9 * out.force_body_n.norm());
  }
  EXPECT_GT(scaled, 0) << "no strip past CLmax at 17 deg: the case tests nothing";
}

}  // namespace
}  // namespace evtol
