// Level-flight trim of the paper's aircraft (issue 3, "physical checks as tests").

#include "sim_core/analysis/trim.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "sim_core/aircraft/aircraft_config.h"
#include "sim_core/components/rotor_steady.h"
#include "sim_core/environment/atmosphere.h"
#include "sim_core/math/units.h"
#include "support/data_file.h"

namespace evtol {
namespace {

const Aircraft& paper() {
  static const Aircraft a(load_aircraft_file(test::source_path("config/aircraft/paper_evtol.yaml")));
  return a;
}

// The same aircraft with every interference class off (the isolated-rotor checks).
const Aircraft& paper_isolated() {
  static const Aircraft a = [] {
    AircraftParams p = load_aircraft_file(test::source_path("config/aircraft/paper_evtol.yaml"));
    p.interference.propeller_wing = p.interference.propeller_tail = p.interference.propeller_propeller = false;
    return Aircraft(p);
  }();
  return a;
}

TrimResult trim_at(double v, double tilt_deg, double coll_guess_deg, const Aircraft& a = paper()) {
  TrimRequest r;
  r.airspeed_mps = v;
  r.altitude_m = 100.0;
  r.tilt_rad = deg_to_rad(tilt_deg);
  r.rotor_speed_radps = 100.0;  // 150 m/s tip speed
  r.collective_guess_rad = deg_to_rad(coll_guess_deg);
  return trim_level_flight(a, r);
}

TEST(Trim, HoverMatchesTheSingleRotorTrim) {
  // Six equal rotors with their thrust centroid on the CG: each carries W/6 at the
  // collective the rotor model alone needs for it (paper_rotor_test), no pitch, when
  // the rotors do not interfere with anything.
  const TrimResult t = trim_at(0.0, 0.0, 9.0, paper_isolated());
  ASSERT_TRUE(t.converged) << t.residual_mps2;
  const AtmosphereSample air = isa(100.0);
  SteadyCondition c{100.0, 0.0, Vec3::Zero(), air.density_kgpm3, air.speed_of_sound_mps};
  double coll = 0.0;
  trim_thrust(paper().rotor(0), c, 2000.0 * kGravity_mps2 / 6.0, &coll);
  EXPECT_NEAR(t.collective_rad, coll, deg_to_rad(0.01));
  EXPECT_NEAR(t.pitch_rad, 0.0, deg_to_rad(0.01));
  EXPECT_NEAR(-t.loads.rotors.force_body_n.z(), 2000.0 * kGravity_mps2, 1.0);
  // With interference the slipstreams press on the wing and the V-tail below the
  // rotors (hover download): the rotors carry more than the weight. Reached: 3.1 %
  // (620 N on wing and tail); tiltrotor downloads are a few to about 10 % of the
  // thrust (the V-22's wing, fully immersed, about 10 %), so 1-10 % here.
  const TrimResult w = trim_at(0.0, 0.0, 9.0);
  ASSERT_TRUE(w.converged);
  const double download = -w.loads.rotors.force_body_n.z() - 2000.0 * kGravity_mps2;
  EXPECT_GT(download, 0.01 * 2000.0 * kGravity_mps2);
  EXPECT_LT(download, 0.10 * 2000.0 * kGravity_mps2);
  EXPECT_NEAR(w.loads.surfaces.force_body_n.z(), download, 0.1 * download) << "the download acts on the surfaces";
}

TEST(Trim, FixedWingPitchFallsWithSpeedAndIsNegativeAt80) {
  // Paper 5.2: "as the forward speed increases, the pitch angle of the aircraft
  // decreases to below 0 deg" (8 deg wing incidence).
  double prev = 1e9;
  for (double v : {50.0, 55.0, 65.0, 80.0}) {
    const TrimResult t = trim_at(v, 90.0, 30.0);
    ASSERT_TRUE(t.converged) << v << ": " << t.residual_mps2;
    std::printf("  %2.0f m/s: pitch %+.2f deg, collective %.2f deg, pitch control %+.2f deg\n", v,
                rad_to_deg(t.pitch_rad), rad_to_deg(t.collective_rad), rad_to_deg(t.pitch_control_rad));
    EXPECT_LT(t.pitch_rad, prev);
    prev = t.pitch_rad;
  }
  EXPECT_LT(prev, 0.0);
}

TEST(Trim, WingLiftAt50IsUnderCLmax) {
  // At the minimum fixed-wing speed (Table 1) no wing strip needs more than the
  // section's CLmax (the paper: CL about 1.5 at 50 m/s, under CLmax 1.75; our
  // XFOIL section's CLmax is 1.57): the lattice's uncapped strip lift 2 pi alpha_e
  // stays below the table's maximum on every strip of the wing.
  const TrimResult t = trim_at(50.0, 90.0, 30.0);
  ASSERT_TRUE(t.converged);
  const Aircraft& a = paper();
  auto ws = a.make_workspace();
  StateVector xd(a.state_size());
  Environment free_flight;
  free_flight.ground_z_ned_m = 1e9;
  a.derivative(t.controls, free_flight, t.state, xd, ws);
  const auto& af = *a.params().surfaces[0].airfoil;
  double section_max = 0.0;
  for (double al = 0.0; al <= 30.0; al += 0.1) section_max = std::max(section_max, af.lookup(deg_to_rad(al), 0.15).cl);
  double strip_max = 0.0;
  const VortexLattice lattice(a.params().surfaces);
  for (std::size_t i = 0; i < lattice.strips().size(); ++i) {
    if (lattice.strips()[i].surface != 0) continue;
    strip_max = std::max(strip_max, 2.0 * kPi * ws.lattice_out.strip_alpha_e_rad[i]);
  }
  const double q = 0.5 * isa(100.0).density_kgpm3 * 50.0 * 50.0;
  std::printf("  50 m/s: highest wing strip cl %.2f (section CLmax %.2f); surfaces' CL %.2f\n", strip_max,
              section_max, -t.loads.surfaces.force_body_n.z() / (q * 8.0 * 1.36 * 1.57 / 2.0));
  EXPECT_GT(strip_max, 1.0);
  EXPECT_LT(strip_max, section_max);
}

}  // namespace
}  // namespace evtol

namespace evtol {
namespace {

TEST(Trim, SecondConfigurationQuadTiltRotorPassesTheSameChecks) {
  // Issue 3: a second, different configuration assembled by the same code.
  AircraftParams qp = load_aircraft_file(test::source_path("config/aircraft/quad_tiltrotor.yaml"));
  qp.interference.propeller_wing = qp.interference.propeller_tail = qp.interference.propeller_propeller = false;
  const Aircraft quad(qp);  // isolated rotors: hover thrust = weight exactly
  EXPECT_EQ(quad.rotor_count(), 4);
  EXPECT_EQ(quad.control_surface_count(), 4);
  auto trim = [&](double v, double tilt_deg, double guess_deg) {
    TrimRequest r;
    r.airspeed_mps = v;
    r.altitude_m = 100.0;
    r.tilt_rad = deg_to_rad(tilt_deg);
    r.rotor_speed_radps = 100.0;
    r.collective_guess_rad = deg_to_rad(guess_deg);
    return trim_level_flight(quad, r);
  };
  const TrimResult hover = trim(0.0, 0.0, 8.0);
  ASSERT_TRUE(hover.converged);
  EXPECT_NEAR(-hover.loads.rotors.force_body_n.z(), 1400.0 * kGravity_mps2, 1.0);
  EXPECT_NEAR(hover.pitch_rad, 0.0, deg_to_rad(0.01));
  const TrimResult slow = trim(50.0, 90.0, 30.0), fast = trim(70.0, 90.0, 30.0);
  ASSERT_TRUE(slow.converged && fast.converged);
  EXPECT_LT(fast.pitch_rad, slow.pitch_rad);
}

}  // namespace
}  // namespace evtol

namespace evtol {
namespace {

TEST(Trim, WholeEnvelopeAlongTheTiltSchedule) {
  // Issue 3: hover and 10-80 m/s along the aircraft's tilt schedule (multi-rotor,
  // transition, fixed wing), interference on. Reached: every point trims from one
  // initial guess; pitch -0.6 deg (10 m/s) to +10.1 deg (30 m/s, wing loaded early in
  // the transition), -1.4 deg at 80 m/s.
  const Aircraft& a = paper();
  for (double v : {0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 55.0, 65.0, 80.0}) {
    TrimRequest r;
    r.airspeed_mps = v;
    r.altitude_m = 100.0;
    r.tilt_rad = a.params().scheduled_tilt_rad(v);
    r.rotor_speed_radps = 100.0;
    r.collective_guess_rad = deg_to_rad(15.0);
    const TrimResult t = trim_level_flight(a, r);
    ASSERT_TRUE(t.converged) << v;
    EXPECT_LT(std::abs(t.pitch_rad), deg_to_rad(12.0)) << v;
  }
}

}  // namespace
}  // namespace evtol
