// A frozen turbulence field over a flight (sim_core/environment/field_turbulence.h): carried
// with the mean wind, its intensity by height, read by each blade element, hub and lattice
// control point (aircraft.cpp) as the already-checked linear gradient would be where the
// field is linear; the scenario's `turbulence: {field: ...}` block; bit-identical repeats.

#include "sim_core/environment/field_turbulence.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "sim_core/aircraft/aircraft_config.h"
#include "sim_core/analysis/trim.h"
#include "sim_core/sim/scenario.h"
#include "sim_core/sim/simulation.h"
#include "sim_core/sim/state_log.h"
#include "support/config_error.h"
#include "support/scenario_variant.h"

namespace evtol {
namespace {

std::string fmt(const Vec3& v) {
  char b[80];
  std::snprintf(b, sizeof b, "(%.1f, %.1f, %.1f)", v.x(), v.y(), v.z());
  return b;
}

AirframeTurbulenceParams field_params(std::uint64_t seed) {
  AirframeTurbulenceParams p;
  p.form = TurbulenceForm::kVonKarman;
  p.level = TurbulenceLevel::kModerate;
  p.wing_span_m = 12.0;
  p.seed = seed;
  TurbulenceFieldGrid g;
  g.reference_height_m = 50.0;
  g.cells = {128, 16, 16};
  g.spacing_m = 1.0;
  g.line_cells = 4096;
  p.field = g;
  return p;
}

// Frozen: a point drifting with the mean wind (10 m/s from the west, so box x is east)
// sees the same turbulence at every step; a fixed point sees the field pass at the wind.
TEST(FieldTurbulence, TheFieldMovesWithTheMeanWind) {
  const Vec3 wind(0.0, 10.0, 0.0);  // blowing toward the east
  FieldTurbulence drifting(field_params(3), wind), fixed(field_params(3), wind);
  EXPECT_NEAR((drifting.view().R_box_ned * Vec3(0, 1, 0) - Vec3(1, 0, 0)).norm(), 0.0, 1e-12) << "box x east";
  const double dt = 0.005, h = 50.0;
  const Vec3 p0(3.0, -7.0, -h);
  Vec3 first = Vec3::Zero();
  for (int k = 0; k < 400; ++k) {
    const Vec3 at = drifting.step(dt, h, p0 + wind * (k * dt), wind).wind_ned_mps;
    if (k == 0) first = at;
    ASSERT_NEAR((at - first).norm(), 0.0, 1e-5) << "step " << k;
    const Vec3 still = fixed.step(dt, h, p0, wind).wind_ned_mps;
    const Vec3 expected = fixed.view().R_box_ned.transpose() *
                          fixed.field().velocity_box_mps(fixed.view().R_box_ned * (p0 - wind * (k * dt)));
    ASSERT_NEAR((still - expected).norm(), 0.0, 1e-5) << "step " << k;
  }
  EXPECT_GT(first.norm(), 0.1);
  // The field is drawn with 8785C's scales at the reference height; each component's
  // intensity follows 8785C's by height.
  const TurbulenceScales ref = mil_f_8785c_scales(50.0, TurbulenceForm::kVonKarman, TurbulenceLevel::kModerate);
  const TurbulenceScales low = mil_f_8785c_scales(12.0, TurbulenceForm::kVonKarman, TurbulenceLevel::kModerate);
  EXPECT_EQ(fixed.field().params().scales.length_u_m, ref.length_u_m);
  fixed.step(dt, 12.0, p0, wind);
  EXPECT_NEAR(fixed.view().intensity_scale.x(), low.sigma_u_mps / ref.sigma_u_mps, 1e-12);
  EXPECT_NEAR(fixed.view().intensity_scale.z(), low.sigma_w_mps / ref.sigma_w_mps, 1e-12);
  // In calm air the field still passes, at min_speed_mps along box x (north).
  FieldTurbulence calm(field_params(3), Vec3::Zero());
  calm.step(1.0, h, p0, Vec3::Zero());
  calm.step(1.0, h, p0, Vec3::Zero());
  EXPECT_NEAR((calm.view().air_displacement_ned_m - Vec3(2.0, 0.0, 0.0)).norm(), 0.0, 1e-12);
}

// Where the field is linear over the airframe, reading it at every element, hub and control
// point loads the aircraft as the linear gradient path does (Environment's
// wind_gradient_ned_per_s, checked against the equivalent body rates in
// airframe_turbulence_test.cpp). A field of 256 m cells with the aircraft in the middle of
// one is trilinear there: linear but for cross terms, which change the gradient across the
// airframe by about its half-span over the cell, 7.5 m / 256 m = 3 %.
TEST(FieldTurbulence, EveryComponentReadsTheFieldWhereItIs) {
  const Aircraft a(load_aircraft_file(std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/paper_evtol.yaml"));
  TurbulenceFieldParams fp;
  fp.form = TurbulenceForm::kVonKarman;
  fp.scales = {4000.0, 4000.0, 4000.0, 25.0, 25.0, 25.0};
  fp.cells = {16, 16, 16};
  fp.spacing_m = 256.0;
  fp.line_cells = 256;
  fp.seed = 4;
  const auto field = std::make_shared<const FrozenTurbulenceField>(fp);
  for (double speed : {0.0, 60.0}) {
    TrimRequest r;
    r.airspeed_mps = speed;
    r.altitude_m = 500.0;
    r.tilt_rad = a.params().scheduled_tilt_rad(speed);
    r.rotor_speed_radps = 100.0;
    const TrimResult t = trim_level_flight(a, r);
    ASSERT_TRUE(t.converged) << speed;
    const Vec3 cg = RigidBody::read(a.body_slice().data(t.state)).pos_ned_m;
    TurbulenceFieldView view;
    view.field = field;
    view.air_displacement_ned_m = cg - Vec3(128.0 + 5 * 256.0, 128.0 + 3 * 256.0, 128.0 + 7 * 256.0);  // a cell's middle
    view.reference_wind_ned_mps = view.wind_ned_mps(cg);
    Mat3 G;  // the field's gradient at the centre of gravity, by central differences
    for (int j = 0; j < 3; ++j) {
      const Vec3 e = 1.0 * Vec3::Unit(j);
      G.col(j) = (view.wind_ned_mps(cg + e) - view.wind_ned_mps(cg - e)) / 2.0;
    }
    auto loads = [&](const Environment& env) {
      auto ws = a.make_workspace();
      StateVector xd = StateVector::Zero(a.state_size());
      AircraftLoads l;
      a.derivative(t.controls, env, t.state, xd, ws, &l);
      return l;
    };
    Environment uniform;
    uniform.wind_ned_mps = view.reference_wind_ned_mps;
    Environment graded = uniform;
    graded.wind_gradient_ned_per_s = G;
    Environment fielded = uniform;
    fielded.turbulence_field = view;
    const AircraftLoads l0 = loads(uniform), lg = loads(graded), lf = loads(fielded);
    std::printf("  %.0f m/s, |G| %.3f 1/s: rotors' moment change field %s vs gradient %s N m; surfaces' %s vs %s\n", speed,
                G.norm(), fmt(lf.rotors.moment_body_nm - l0.rotors.moment_body_nm).c_str(),
                fmt(lg.rotors.moment_body_nm - l0.rotors.moment_body_nm).c_str(),
                fmt(lf.surfaces.moment_body_nm - l0.surfaces.moment_body_nm).c_str(),
                fmt(lg.surfaces.moment_body_nm - l0.surfaces.moment_body_nm).c_str());
    const Vec3 dmr_g = lg.rotors.moment_body_nm - l0.rotors.moment_body_nm;
    const Vec3 dmr_f = lf.rotors.moment_body_nm - l0.rotors.moment_body_nm;
    const Vec3 dfr_g = lg.rotors.force_body_n - l0.rotors.force_body_n;
    const Vec3 dfr_f = lf.rotors.force_body_n - l0.rotors.force_body_n;
    EXPECT_GT(dmr_g.norm(), 50.0) << speed;
    EXPECT_LT((dmr_f - dmr_g).norm(), 0.05 * dmr_g.norm()) << speed;
    EXPECT_LT((dfr_f - dfr_g).norm(), 0.05 * dfr_g.norm() + 1.0) << speed;
    if (speed > 0.0) {
      const Vec3 dms_g = lg.surfaces.moment_body_nm - l0.surfaces.moment_body_nm;
      const Vec3 dms_f = lf.surfaces.moment_body_nm - l0.surfaces.moment_body_nm;
      EXPECT_GT(dms_g.norm(), 20.0);
      EXPECT_LT((dms_f - dms_g).norm(), 0.05 * dms_g.norm());
    }
  }
}

// The simulation's step holds the field at the lattice's control points from the step's
// start (Aircraft::prepare_turbulence_step) while the blades read it at every stage: one
// 5 ms step at 60 m/s (0.3 m of flight in 0.5 m cells) against a step whose every stage
// reads its own. The field's part of the step's velocity and rate changes differs by 0.6 %
// and 3.3 % (bound 5 %).
TEST(FieldTurbulence, TheLatticesFieldHeldOverAStepIsTheStagesOwnToAFewPercent) {
  const Aircraft a(load_aircraft_file(std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/paper_evtol.yaml"));
  TurbulenceFieldParams fp;
  fp.form = TurbulenceForm::kVonKarman;
  fp.scales = {20.0, 20.0, 20.0, 3.0, 3.0, 3.0};
  fp.cells = {128, 32, 32};
  fp.spacing_m = 0.5;
  fp.line_cells = 1024;
  fp.seed = 8;
  const auto field = std::make_shared<const FrozenTurbulenceField>(fp);
  TrimRequest r;
  r.airspeed_mps = 60.0;
  r.altitude_m = 500.0;
  r.tilt_rad = a.params().scheduled_tilt_rad(60.0);
  r.rotor_speed_radps = 100.0;
  const TrimResult t = trim_level_flight(a, r);
  ASSERT_TRUE(t.converged);
  const Vec3 cg = RigidBody::read(a.body_slice().data(t.state)).pos_ned_m;
  Environment env;
  env.turbulence_field.field = field;
  env.turbulence_field.reference_wind_ned_mps = env.turbulence_field.wind_ned_mps(cg);
  env.wind_ned_mps = env.turbulence_field.reference_wind_ned_mps;
  struct PerStage {  // no pre_step: each stage reads the field itself
    const Aircraft& a;
    const AircraftControls& c;
    Environment env;
    Aircraft::Workspace& ws;
    void derivative(double, const StateVector& x, StateVector& xd) const { a.derivative(c, env, x, xd, ws); }
  };
  struct LatticeHeld : PerStage {  // only the lattice's field held from the step's start
    void pre_step(const StateVector& x) const { a.prepare_turbulence_step(env, x, ws); }
  };
  // The field's part of the step, each way (the simulation's step also holds the wakes: the
  // same step in uniform air is taken off each).
  Environment calm;
  calm.wind_ned_mps = env.wind_ned_mps;
  auto ws1 = a.make_workspace(), ws2 = a.make_workspace(), ws3 = a.make_workspace(), ws4 = a.make_workspace();
  Rk4 rk(a.state_size());
  StateVector held = t.state, held_calm = t.state, stage = t.state, stage_calm = t.state;
  rk.step(LatticeHeld{{a, t.controls, env, ws1}}, 0.0, 0.005, held);
  rk.step(LatticeHeld{{a, t.controls, calm, ws2}}, 0.0, 0.005, held_calm);
  rk.step(PerStage{a, t.controls, env, ws3}, 0.0, 0.005, stage);
  rk.step(PerStage{a, t.controls, calm, ws4}, 0.0, 0.005, stage_calm);
  const auto vel = [&](const StateVector& x) { return RigidBody::read(a.body_slice().data(x)).vel_body_mps; };
  const auto rate = [&](const StateVector& x) { return RigidBody::read(a.body_slice().data(x)).omega_body_radps; };
  const Vec3 v_held = vel(held) - vel(held_calm), v_stage = vel(stage) - vel(stage_calm);
  const Vec3 q_held = rate(held) - rate(held_calm), q_stage = rate(stage) - rate(stage_calm);
  const double dv = (v_held - v_stage).norm(), v_field = v_stage.norm();
  const double dq = (q_held - q_stage).norm(), q_field = q_stage.norm();
  std::printf("  the field's part of one step: velocity %.2e m/s (held - per stage %.2e), rate %.2e rad/s (%.2e)\n",
              v_field, dv, q_field, dq);
  EXPECT_GT(v_field, 1e-4);
  EXPECT_GT(q_field, 1e-4);
  EXPECT_LT(dv, 0.05 * v_field);
  EXPECT_LT(dq, 0.05 * q_field);
}

const std::string kFieldBlock =
    "turbulence:\n"
    "    model: von_karman\n"
    "    level: moderate\n"
    "    seed: 5\n"
    "    field: {reference_height_m: 100, spacing_m: 1.0, cells: [128, 16, 16], line_cells: 8192}\n"
    "  temperature_offset_k";

// The hover in a frozen field: the same seed flies the same air bit for bit, a reset flies
// it again, and the air is not still.
TEST(FieldTurbulence, TheScenariosFieldIsSeededAndRepeatsBitForBit) {
  const std::string file = test::scenario_variant("paper_hover.yaml", "temperature_offset_k", kFieldBlock);
  const Scenario sc = load_scenario_file(file);
  ASSERT_TRUE(sc.turbulence && sc.turbulence->field);
  EXPECT_EQ(sc.turbulence->field->cells[1], 16);
  EXPECT_EQ(sc.turbulence->field->line_cells, 8192);
  Simulation one(sc), two(sc);
  Simulation still(load_scenario_file(std::string(EVTOL_SOURCE_DIR) + "/config/scenarios/paper_hover.yaml"));
  double moved = 0.0;
  for (int k = 0; k < 100; ++k) {
    one.step_frame();
    two.step_frame();
    still.step_frame();
    ASSERT_EQ(one.truth().pos_ned_m, two.truth().pos_ned_m) << "frame " << k;
    ASSERT_EQ(one.truth().omega_body_radps, two.truth().omega_body_radps) << "frame " << k;
    moved = std::max(moved, (one.truth().omega_body_radps - still.truth().omega_body_radps).norm());
  }
  EXPECT_GT(moved, 1e-3);
  EXPECT_GT(one.turbulent_air().wind_ned_mps.norm(), 0.0);
  const Vec3 after_100 = one.truth().pos_ned_m;
  one.reset();
  for (int k = 0; k < 100; ++k) one.step_frame();
  EXPECT_EQ(one.truth().pos_ned_m, after_100);
  // A field set at run time (the same grid, another seed) is not the scenario's: a reset
  // flies the scenario's again.
  AirframeTurbulenceParams other = *sc.turbulence;
  other.seed = 6;
  two.set_turbulence(other);
  for (int k = 0; k < 20; ++k) two.step_frame();
  two.reset();
  for (int k = 0; k < 100; ++k) two.step_frame();
  EXPECT_EQ(two.truth().pos_ned_m, after_100);
}

// The reproducibility: the same seed writes the same state log, byte for byte, with
// either turbulence model (the node's CSV, sim/state_log.h); another seed another log.
TEST(FieldTurbulence, TheSameSeedWritesTheSameStateLogByteForByte) {
  const std::string point = "turbulence: {model: dryden, level: moderate, seed: SEED}\n  temperature_offset_k";
  const std::string field =
      "turbulence: {model: von_karman, level: moderate, seed: SEED,"
      " field: {reference_height_m: 100, cells: [64, 16, 16], line_cells: 4096}}\n  temperature_offset_k";
  auto log_of = [](std::string block, const std::string& seed, const std::string& tag) {
    block.replace(block.find("SEED"), 4, seed);
    const Scenario sc = load_scenario_file(test::scenario_variant("paper_hover.yaml", "temperature_offset_k", block));
    Simulation sim(sc);
    const std::string path = ::testing::TempDir() + "field_turbulence_log_" + tag + ".csv";
    std::FILE* f = std::fopen(path.c_str(), "w");
    write_state_log_header(f, sim.aircraft());
    for (int k = 0; k < 100; ++k) {
      sim.step_frame();
      write_state_log_row(f, sim, sim.controls());
    }
    std::fclose(f);
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  for (const auto& [name, block] : {std::pair{"point", point}, std::pair{"field", field}}) {
    const std::string a = log_of(block, "3", std::string(name) + "_a"), b = log_of(block, "3", std::string(name) + "_b");
    const std::string c = log_of(block, "4", std::string(name) + "_c");
    EXPECT_GT(a.size(), 10000u) << name;
    EXPECT_TRUE(a == b) << name << ": the same seed wrote another log";
    EXPECT_FALSE(a == c) << name << ": another seed wrote the same log";
  }
}

// The shipped scenario: its field is the one its header describes, and it flies.
TEST(FieldTurbulence, TheShippedScenarioFlies) {
  const Scenario sc =
      load_scenario_file(std::string(EVTOL_SOURCE_DIR) + "/config/scenarios/paper_hover_turbulence_field.yaml");
  ASSERT_TRUE(sc.turbulence && sc.turbulence->field);
  Simulation sim(sc);
  for (int k = 0; k < 25; ++k) sim.step_frame();
  const TurbulenceScales s = sim.turbulent_air().scales;
  EXPECT_NEAR(s.length_u_m, 262.0, 1.0);
  EXPECT_NEAR(s.length_w_m, 100.0, 0.5);
  EXPECT_NEAR(s.sigma_w_mps, 1.54, 0.01);
  EXPECT_GT(sim.turbulent_air().wind_ned_mps.norm(), 0.0);
  EXPECT_LT(std::abs(sim.truth().pos_ned_m.z() + 100.0), 5.0);
}

TEST(FieldTurbulence, TheScenariosFieldBlockNamesWhatIsWrong) {
  auto error = [](const std::string& field) {
    return test::config_error_of([&] {
      load_scenario_file(test::scenario_variant(
          "paper_hover.yaml", "temperature_offset_k",
          "turbulence: {model: dryden, level: light, seed: 1, field: " + field + "}\n  temperature_offset_k"));
    });
  };
  EXPECT_NE(error("{spacing_m: 1}").find("reference_height_m"), std::string::npos);
  EXPECT_NE(error("{reference_height_m: 30, cells: [128, 15, 16]}").find("cells"), std::string::npos);
  EXPECT_NE(error("{reference_height_m: 30, cells: [128, 16]}").find("three"), std::string::npos);
  EXPECT_NE(error("{reference_height_m: 30, cells: [4096, 4096, 16]}").find("2^24"), std::string::npos);
  EXPECT_NE(error("{reference_height_m: 30, spacing_m: -1}").find("spacing_m"), std::string::npos);
  EXPECT_NE(error("{reference_height_m: 30, line_cells: 64}").find("line_cells"), std::string::npos);
  EXPECT_NE(error("{reference_height_m: 30, size: 3}").find("size"), std::string::npos);
}

}  // namespace
}  // namespace evtol
