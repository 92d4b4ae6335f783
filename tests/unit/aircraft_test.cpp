// The paper's aircraft assembled from config/aircraft/paper_evtol.yaml.

#include "sim_core/aircraft/aircraft.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

#include <gtest/gtest.h>

#include "idl/contract/actuator_layout.h"
#include "sim_core/aircraft/aircraft_config.h"
#include "sim_core/aircraft/cg_shift.h"
#include "sim_core/components/rotor_steady.h"
#include "sim_core/config/rotor_config.h"
#include "sim_core/dynamics/rk4.h"
#include "sim_core/environment/atmosphere.h"
#include "sim_core/math/units.h"
#include "support/config_error.h"

namespace evtol {
namespace {

const std::string kPaper = std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/paper_evtol.yaml";

AircraftParams paper_params(bool interference) {
  AircraftParams p = load_aircraft_file(kPaper);
  if (!interference) p.interference.propeller_wing = p.interference.propeller_tail = p.interference.propeller_propeller = false;
  return p;
}

struct Hover {
  Aircraft aircraft;
  AircraftControls controls = aircraft.make_controls();
  StateVector x = StateVector::Zero(aircraft.state_size());
  double l0 = 0.0;

  // All rotors at 150 m/s tip speed, collective for weight/6 each, inflow steady,
  // the aircraft 100 m up in still air.
  explicit Hover(bool interference = true) : aircraft(paper_params(interference)) {
    const AtmosphereSample air = isa(100.0);
    SteadyCondition c{100.0, 0.0, Vec3::Zero(), air.density_kgpm3, air.speed_of_sound_mps};
    double coll = 0.0;
    const SteadyResult r = trim_thrust(aircraft.rotor(0), c, 2000.0 * kGravity_mps2 / 6.0, &coll);
    l0 = r.inflow.l0;
    for (int i = 0; i < aircraft.rotor_count(); ++i) {
      controls.rotor_speed_radps[static_cast<std::size_t>(i)] = 100.0;
      controls.rotor_collective_rad[static_cast<std::size_t>(i)] = coll;
      aircraft.rotor(i).copy_inflow(r.state.data(), aircraft.rotor_slice(i).data(x));
    }
    RigidBodyState s;
    s.pos_ned_m = Vec3(0.0, 0.0, -100.0);
    RigidBody::write(s, aircraft.body_slice().data(x));
  }
};

TEST(Aircraft, PaperAircraftAssemblesFromConfig) {
  const Aircraft a(load_aircraft_file(kPaper));
  EXPECT_EQ(a.rotor_count(), 6);
  EXPECT_EQ(a.control_surface_count(), 4);
  // Body; per rotor azimuth, 3 inflow states, two per annulus (inflow, swirl), tilt angle and rate; the
  // powertrain: per rotor speed and speed-loop integral, the pack's SOC and one RC
  // voltage, the energy.
  ASSERT_NE(a.powertrain(), nullptr);
  const int annuli = a.rotor(0).element_count();
  EXPECT_EQ(a.state_size(), 13 + 6 * (4 + 2 * annuli + 2) + 6 * 2 + 2 + 1);
}

TEST(Aircraft, TrimmedHoverIsInBalance) {
  // Equal thrusts whose centroid is on the CG and alternating directions: no net
  // force or moment beyond the small per-blade ripple and the surfaces' zero loads
  // (interference off: with it the slipstreams load the wing and tail, trim_test).
  Hover h(false);
  auto ws = h.aircraft.make_workspace();
  StateVector xd(h.aircraft.state_size());
  AircraftLoads loads;
  h.aircraft.derivative(h.controls, {}, h.x, xd, ws, &loads);
  const double weight = 2000.0 * kGravity_mps2;
  EXPECT_NEAR(-loads.rotors.force_body_n.z() / weight, 1.0, 2e-3);
  EXPECT_LT(std::abs(xd[5]), 0.02 * kGravity_mps2);                // vertical acceleration
  EXPECT_LT(xd.segment<3>(10).norm(), 0.05);                         // rad/s^2
  EXPECT_FALSE(loads.weight_on_wheels);
  EXPECT_EQ(loads.surfaces.force_body_n.norm(), 0.0);                // still air
}

TEST(Aircraft, StepsAreBitReproducible) {
  auto run = [] {
    Hover h;
    auto ws = h.aircraft.make_workspace();
    AircraftSystem sys{h.aircraft, h.controls, {}, ws};
    Rk4 rk4(h.aircraft.state_size());
    for (int i = 0; i < 100; ++i) rk4.step(sys, i * 0.005, 0.005, h.x);
    return h.x;
  };
  const StateVector a = run(), b = run();
  for (int i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << i;
  EXPECT_LT(std::abs(a[2] + 100.0), 0.05);  // still hovering near 100 m after 0.5 s
}

TEST(Aircraft, RestsOnItsLandingGear) {
  // Rotors stopped, on the ground: the gear carries the weight, nothing moves.
  Aircraft a(load_aircraft_file(kPaper));
  const AircraftControls c = a.make_controls();
  StateVector x = StateVector::Zero(a.state_size());
  RigidBodyState s;
  s.pos_ned_m = Vec3(0.0, 0.0, -1.1);
  RigidBody::write(s, a.body_slice().data(x));
  auto ws = a.make_workspace();
  AircraftSystem sys{a, c, {}, ws};
  Rk4 rk4(a.state_size());
  for (int i = 0; i < 600; ++i) rk4.step(sys, i * 0.005, 0.005, x);  // 3 s
  const RigidBodyState e = RigidBody::read(a.body_slice().data(x));
  EXPECT_NEAR(e.pos_ned_m.z(), -1.1 + 2000.0 * kGravity_mps2 / 4.0e5, 0.01);
  EXPECT_LT(e.vel_body_mps.norm(), 1e-3);
  StateVector xd(a.state_size());
  AircraftLoads loads;
  a.derivative(c, {}, x, xd, ws, &loads);
  EXPECT_TRUE(loads.weight_on_wheels);
}

TEST(Aircraft, TiltCommandMovesAllNacelles) {
  Hover h;
  for (auto& t : h.controls.tilt_cmd_rad) t = deg_to_rad(90.0);
  auto ws = h.aircraft.make_workspace();
  StateVector xd(h.aircraft.state_size());
  h.aircraft.derivative(h.controls, {}, h.x, xd, ws);
  for (int i = 0; i < h.aircraft.rotor_count(); ++i) {
    EXPECT_NEAR(xd[h.aircraft.joint_slice(i).offset], deg_to_rad(10.0), 1e-12);  // at the rate limit
  }
}

TEST(Aircraft, UnknownComponentTypeIsNamed) {
  const auto path = std::filesystem::temp_directory_path() / "evtol_aircraft_bad.yaml";
  std::ofstream(path) << "aircraft:\n  name: x\n  mass_kg: 1\n  inertia_kgm2: {xx: 1, yy: 1, zz: 1, xz: 0}\n"
                         "  command_limits: {rotor_speed_radps: [0, 1], collective_deg: [0, 1], surface_deflection_deg: [0, 1]}\n"
                         "  tilt_schedule: {speed_mps: [0, 50], tilt_deg: [0, 90]}\n"
                         "  components:\n    - type: jet_engine\n";
  EXPECT_NE(test::config_error_of([&] { load_aircraft_file(path.string()); })
                .find("aircraft.components[0].type: unknown component type 'jet_engine', expected one of "
                      "{fuselage, landing_gear, lifting_surfaces, rotor}"),
            std::string::npos);
}

// The loader's error for the paper aircraft's file with `key` replaced by `bad`; the
// file sits in a copy of config/aircraft so its relative paths still resolve.
// One folder per test (ctest runs them in parallel processes).
std::string error_with_replaced(const std::string& key, const std::string& bad) {
  const std::filesystem::path src = std::filesystem::path(EVTOL_SOURCE_DIR) / "config";
  const auto root = std::filesystem::temp_directory_path() /
                    ("evtol_bad_aircraft_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "aircraft");
  for (const char* d : {"rotors", "wings", "fuselages", "airfoils", "interference", "motors", "batteries"}) {
    std::filesystem::create_directory_symlink(src / d, root / d);
  }
  std::ifstream in(src / "aircraft/paper_evtol.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(key), std::string::npos) << key;
  if (text.find(key) == std::string::npos) return {};
  text.replace(text.find(key), key.size(), bad);
  const auto path = root / "aircraft/bad.yaml";
  std::ofstream(path) << text;
  const std::string err = test::config_error_of([&] { load_aircraft_file(path.string()); });
  std::filesystem::remove_all(root);
  EXPECT_NE(err.find("bad.yaml"), std::string::npos) << err;
  return err;
}

TEST(Aircraft, UnknownGroundEffectIsNamed) {
  const std::string err = error_with_replaced("rotors: hayden", "rotors: prouty");
  EXPECT_NE(err.find("aircraft.ground_effect.rotors: must be one of {hayden, cheeseman_bennett, off}, got 'prouty'"),
            std::string::npos)
      << err;
  const std::string wing = error_with_replaced("wing: image", "wing: mirror");
  EXPECT_NE(wing.find("aircraft.ground_effect.wing: must be one of {image, off}, got 'mirror'"), std::string::npos)
      << wing;
}

// Ground effect (components/ground_effect.h) in the paper aircraft: on the gear every
// rotor's inflow factor is Hayden's at its hub's height (hubs 1.1-2.36 m above the CG);
// 30 m up, or with the nacelles at 90 deg (wakes parallel to the ground), none.
TEST(Aircraft, RotorGroundEffectFromHubHeightAndTilt) {
  Hover h;
  ASSERT_EQ(h.aircraft.params().ground_effect.rotors, RotorGroundEffect::kHayden);
  auto ws = h.aircraft.make_workspace();
  StateVector xd(h.aircraft.state_size());
  auto at = [&](double cg_height_m, double tilt_deg) {
    RigidBodyState s = RigidBody::read(h.aircraft.body_slice().data(h.x));
    s.pos_ned_m = Vec3(0.0, 0.0, -cg_height_m);
    RigidBody::write(s, h.aircraft.body_slice().data(h.x));
    for (int i = 0; i < h.aircraft.rotor_count(); ++i) h.aircraft.joint_slice(i).data(h.x)[0] = deg_to_rad(tilt_deg);
    h.aircraft.derivative(h.controls, {}, h.x, xd, ws);
  };
  at(1.1, 0.0);
  for (int i = 0; i < h.aircraft.rotor_count(); ++i) {
    const RotorParams& r = h.aircraft.rotor(i).params();
    const double z = 1.1 - r.hub_pos_body_m.z();
    EXPECT_NEAR(ws.rotor_ground_factor[static_cast<std::size_t>(i)],
                rotor_ground_inflow_factor_hover(RotorGroundEffect::kHayden, z / r.radius_m), 1e-12)
        << i;
    EXPECT_GT(ws.rotor_ground_factor[static_cast<std::size_t>(i)], 0.02) << i;
  }
  at(30.0, 0.0);
  for (double k : ws.rotor_ground_factor) EXPECT_EQ(k, 0.0);
  at(1.1, 90.0);
  for (double k : ws.rotor_ground_factor) EXPECT_EQ(k, 0.0);
}

TEST(Aircraft, UnknownFieldUpdateIsNamed) {
  const std::string err = error_with_replaced("field_update: frame", "field_update: hourly");
  EXPECT_NE(err.find("aircraft.interference.field_update: must be one of {step, frame}, got 'hourly'"),
            std::string::npos)
      << err;
}

TEST(Aircraft, UnknownCoflowSpreadIsNamed) {
  const std::string err = error_with_replaced("coflow_spread: velocity_ratio", "coflow_spread: fast");
  EXPECT_NE(err.find("aircraft.interference.slipstream.coflow_spread: must be one of {velocity_ratio, none}, got 'fast'"),
            std::string::npos)
      << err;
}

}  // namespace
}  // namespace evtol

namespace evtol {
namespace {

TEST(Aircraft, TakesOffAndLandsOnItsGear) {
  // Open loop on collective only: from rest on the ground, 1.5 deg above the hover
  // collective lifts off (weight on wheels clears), 1.5 deg below brings it back
  // down onto the gear, where it comes to rest.
  Hover h;  // hover collective and steady inflow, but placed on the ground
  Aircraft& a = h.aircraft;
  RigidBodyState s;
  s.pos_ned_m = Vec3(0.0, 0.0, -1.1 + 2000.0 * kGravity_mps2 / 4.0e5);
  RigidBody::write(s, a.body_slice().data(h.x));
  const double hover = h.controls.rotor_collective_rad[0];
  auto ws = a.make_workspace();
  AircraftSystem sys{a, h.controls, {}, ws};
  Rk4 rk4(a.state_size());
  StateVector xd(a.state_size());
  AircraftLoads loads;
  auto wow = [&] {
    a.derivative(h.controls, {}, h.x, xd, ws, &loads);
    return loads.weight_on_wheels;
  };
  EXPECT_TRUE(wow());
  for (auto& c : h.controls.rotor_collective_rad) c = hover + deg_to_rad(1.5);
  int n = 0;
  for (; n < 2000 && wow(); ++n) rk4.step(sys, n * 0.005, 0.005, h.x);
  EXPECT_LT(n, 400) << "lift-off within 2 s";
  for (int i = 0; i < 400; ++i) rk4.step(sys, 0.0, 0.005, h.x);  // climb 2 s
  EXPECT_LT(h.x[2], -1.5);                                          // above the ground
  for (auto& c : h.controls.rotor_collective_rad) c = hover - deg_to_rad(1.5);
  for (n = 0; n < 4000 && !wow(); ++n) rk4.step(sys, n * 0.005, 0.005, h.x);
  EXPECT_LT(n, 4000) << "touch-down within 20 s";
  for (auto& c : h.controls.rotor_collective_rad) c = 0.0;  // settle on the gear
  for (int i = 0; i < 600; ++i) rk4.step(sys, 0.0, 0.005, h.x);
  const RigidBodyState e = RigidBody::read(a.body_slice().data(h.x));
  EXPECT_TRUE(wow());
  EXPECT_LT(e.vel_body_mps.norm(), 0.05);
  EXPECT_LT(std::abs(euler_from_quat(e.q_ned_body).roll_rad), deg_to_rad(3.0));
  EXPECT_LT(std::abs(euler_from_quat(e.q_ned_body).pitch_rad), deg_to_rad(3.0));
}

}  // namespace
}  // namespace evtol

namespace evtol {
namespace {

// Lattice points (bound-vortex ends and control points) within a rotor's disc:
// within 0.1 m of the disc plane and inside the radius.
int points_in_discs(const Aircraft& a, double tilt_rad) {
  const VortexLattice lattice(a.params().surfaces);
  int n = 0;
  for (int i = 0; i < a.rotor_count(); ++i) {
    const TiltJoint joint(a.params().rotors[static_cast<std::size_t>(i)].joint);
    TiltJointOutput j;
    const double x[2] = {tilt_rad, 0.0};
    joint.evaluate({tilt_rad, 0.0}, x, j, nullptr);
    const double R = a.rotor(i).params().radius_m;
    for (const VortexPanel& p : lattice.panels()) {
      for (const Vec3& q : {p.a, p.b, p.control_point}) {
        const Vec3 h = j.q_body_hub.conjugate() * (q - j.hub_pos_body_m);
        if (std::abs(h.z()) < 0.1 && h.head<2>().norm() < R) ++n;
      }
    }
  }
  return n;
}

TEST(Aircraft, NoLiftingSurfaceCutsARotorDisc) {
  // The paper layout clears in cruise only: its V-tail cuts the rear discs below 90 deg
  // of tilt (the known, open layout problem in its YAML header; this test records it
  // so a fix shows up). The quad tilt-rotor clears at every tilt.
  const Aircraft paper(load_aircraft_file(std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/paper_evtol.yaml"));
  EXPECT_EQ(points_in_discs(paper, deg_to_rad(90.0)), 0);
  EXPECT_GT(points_in_discs(paper, 0.0), 0);
  const Aircraft quad(load_aircraft_file(std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/quad_tiltrotor.yaml"));
  for (double tilt = 0.0; tilt <= 95.0; tilt += 5.0) EXPECT_EQ(points_in_discs(quad, deg_to_rad(tilt)), 0) << tilt;
}


// The actuator layout read from the file (what adapters and controllers take) is the built
// aircraft's: the same rotor and surface counts, the same command sizes, names in file order.
TEST(ActuatorLayout, IsTheBuiltAircraftsForEveryShippedAircraft) {
  for (const char* file : {"paper_evtol.yaml", "quad_tiltrotor.yaml"}) {
    const std::string path = std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/" + file;
    const ActuatorLayout layout = load_actuator_layout(path);
    const Aircraft aircraft(load_aircraft_file(path));
    EXPECT_EQ(layout.rotor_count(), aircraft.rotor_count()) << file;
    EXPECT_EQ(layout.control_surface_count(), aircraft.control_surface_count()) << file;
    const AircraftControls a = layout.make_controls(), b = aircraft.make_controls();
    EXPECT_EQ(a.rotor_speed_radps.size(), b.rotor_speed_radps.size()) << file;
    EXPECT_EQ(a.rotor_collective_rad.size(), b.rotor_collective_rad.size()) << file;
    EXPECT_EQ(a.tilt_cmd_rad.size(), b.tilt_cmd_rad.size()) << file;
    EXPECT_EQ(a.deflection_rad.size(), b.deflection_rad.size()) << file;
    EXPECT_EQ(layout, actuator_layout(aircraft.params())) << file;
  }
  const ActuatorLayout paper = load_actuator_layout(std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/paper_evtol.yaml");
  EXPECT_EQ(paper.rotor_names.front(), "outer_front_right");
  EXPECT_EQ(paper.rotor_names.back(), "rear_left");
  EXPECT_EQ(paper.surface_names,
            (std::vector<std::string>{"aileron_right", "aileron_left", "ruddervator_right", "ruddervator_left"}));
}

TEST(ActuatorLayout, ABadAircraftFileIsRefusedNamingIt) {
  const std::string e = test::config_error_of(
      [] { load_actuator_layout(std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/no_such_aircraft.yaml"); });
  EXPECT_NE(e.find("no_such_aircraft.yaml"), std::string::npos) << e;
}

// Issue 21: the answers a wrong file gets name the file, the key and what was expected.
TEST(Aircraft, AnInertiaNoRigidBodyHasIsNamed) {
  const std::string pd = error_with_replaced("xz: 0.0}", "xz: 7000.0}");
  EXPECT_NE(pd.find("aircraft.inertia_kgm2: not positive definite: xx zz = 43050000.000000 must exceed xz^2 = "
                    "49000000.000000"),
            std::string::npos)
      << pd;
  const std::string triangle = error_with_replaced("{xx: 4100.0,", "{xx: 100.0,");
  EXPECT_NE(triangle.find("aircraft.inertia_kgm2: no rigid body has these moments"), std::string::npos) << triangle;
}

// actuator_rates: a rotor speed rate is the drives' business on an aircraft with a powertrain.
TEST(Aircraft, ActuatorRatesAreCheckedAgainstThePowertrain) {
  const std::string e = error_with_replaced("actuator_rates: {collective_deg_s: 40.0, surface_deflection_deg_s: 80.0}",
                                            "actuator_rates: {collective_deg_s: 40.0, surface_deflection_deg_s: 80.0, "
                                            "rotor_speed_radps_s: 10}");
  EXPECT_NE(e.find("aircraft.actuator_rates.rotor_speed_radps_s: an aircraft with a powertrain: its drives set how fast "
                   "the rotor speed changes"),
            std::string::npos)
      << e;
  const AircraftParams quad = load_aircraft_file(std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/quad_tiltrotor.yaml");
  EXPECT_DOUBLE_EQ(quad.actuator_rates.rotor_speed_radps2, 50.0);
  EXPECT_DOUBLE_EQ(quad.actuator_rates.deflection_radps, deg_to_rad(80.0));
}

TEST(Aircraft, AKeyGivenTwiceIsAnErrorNotTheFirstValue) {
  const std::string e = error_with_replaced("  mass_kg: 2000.0\n", "  mass_kg: 2000.0\n  mass_kg: 20.0\n");
  EXPECT_NE(e.find("aircraft.mass_kg: the key is given twice (lines "), std::string::npos) << e;
  // The case: a rotor file with radius_m twice.
  const auto dir = std::filesystem::temp_directory_path() / ("evtol_dup_rotor_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ifstream in(std::filesystem::path(EVTOL_SOURCE_DIR) / "config/rotors/paper_rotor.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "  radius_m: 1.5\n";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), key + "  radius_m: 3.0\n");
  std::ofstream((dir / "rotor.yaml").string()) << text;
  const std::string r = test::config_error_of([&] { load_rotor_file((dir / "rotor.yaml").string()); });
  std::filesystem::remove_all(dir);
  EXPECT_NE(r.find("rotor.yaml: rotor.radius_m: the key is given twice (lines 9 and 10); each key may appear once"),
            std::string::npos)
      << r;
}

// A campaign's CG shift (aircraft/cg_shift.h): every position moves by -d, so the same state
// gives the same force and, about the new CG, the moment M - d x F (exact: no geometry is
// rebuilt differently). Interference off, still air: the hover's loads are the rotors'.
TEST(Aircraft, ACentreOfGravityShiftMovesTheMomentByDCrossF) {
  Hover h(false);
  AircraftParams shifted = paper_params(false);
  const Vec3 d(0.05, -0.02, 0.03);
  shift_centre_of_gravity(shifted, d);
  EXPECT_EQ(shifted.rotors[0].rotor.hub_pos_body_m, h.aircraft.params().rotors[0].rotor.hub_pos_body_m - d);
  EXPECT_EQ(shifted.gear.contacts[0].pos_body_m, h.aircraft.params().gear.contacts[0].pos_body_m - d);
  const Aircraft b(shifted);
  auto ws_a = h.aircraft.make_workspace();
  auto ws_b = b.make_workspace();
  StateVector xd(h.aircraft.state_size());
  AircraftLoads la, lb;
  h.aircraft.derivative(h.controls, {}, h.x, xd, ws_a, &la);
  b.derivative(h.controls, {}, h.x, xd, ws_b, &lb);
  const RigidBodyLoads ta = la.total(), tb = lb.total();
  EXPECT_LT((tb.force_body_n - ta.force_body_n).norm(), 1e-9 * ta.force_body_n.norm());
  const Vec3 expected = ta.moment_body_nm - d.cross(ta.force_body_n);
  // |d x F| is about 600 N m here (0.03 m x 19.6 kN); the check is to 1e-9 of it.
  EXPECT_LT((tb.moment_body_nm - expected).norm(), 1e-9 * d.cross(ta.force_body_n).norm()) << tb.moment_body_nm.transpose();
}

}  // namespace
}  // namespace evtol
