// The flight-control stub's library: the mixer against the aircraft model (each axis
// command moves the aircraft the way it says, and only that way), the estimator
// against truth, the mission and config checks.

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "flight_control_stub/controller_config.h"
#include "flight_control_stub/flight_controller.h"
#include "flight_control_stub/mission.h"
#include "sim_core/aircraft/aircraft_config.h"
#include "sim_core/analysis/averaged_dynamics.h"
#include "sim_core/analysis/trim.h"
#include "common/config_node.h"
#include "sim_core/math/units.h"
#include "sim_core/sim/simulation.h"
#include "support/config_error.h"
#include "support/data_file.h"
#include "support/in_process_flight.h"

#include <filesystem>
#include <fstream>

namespace evtol::fcs {
namespace {

ControllerConfig paper_config() {
  return load_controller_config(test::source_path("config/controllers/paper_evtol_stub.yaml"));
}

// Azimuth-averaged body angular accelerations (p, q, r dot) and vertical acceleration
// after adding `collective` per rotor, `tilt` per rotor and `deflection` per surface
// to a trim.
Eigen::Vector4d response(const Aircraft& a, const TrimResult& t, const std::vector<double>& collective,
                         const std::vector<double>& tilt, const std::vector<double>& deflection) {
  AircraftControls c = t.controls;
  for (std::size_t i = 0; i < collective.size(); ++i) c.rotor_collective_rad[i] += collective[i];
  for (std::size_t i = 0; i < tilt.size(); ++i) c.tilt_cmd_rad[i] += tilt[i];
  for (std::size_t i = 0; i < deflection.size(); ++i) c.deflection_rad[i] += deflection[i];
  auto ws = a.make_workspace();
  const RigidBodyState s = RigidBody::read(a.body_slice().data(t.state));
  const AveragedDynamics d = averaged_dynamics(a, c, s, ws);  // joints at their commands
  return Eigen::Vector4d(d.accel[3], d.accel[4], d.accel[5], d.accel[2]);
}

TrimResult trim_at(const Aircraft& a, double v) {
  TrimRequest r;
  r.airspeed_mps = v;
  r.altitude_m = 100.0;
  r.tilt_rad = a.params().scheduled_tilt_rad(v);
  r.rotor_speed_radps = 100.0;
  const TrimResult t = trim_level_flight(a, r);
  EXPECT_TRUE(t.converged);
  return t;
}

TEST(ControllerConfig, TheFeedforwardIsTheAircraftsTrim) {
  // The shipped feedforward table is data derived from the aircraft model (its comment
  // says how: evtol_analyze trim at sea level, 150 m/s tip speed, scheduled tilt, with
  // interference). A change to the model must come with a new table: each entry equals
  // the trim within 0.005 deg (the table prints 0.001 deg; the trim converges to a
  // residual, not exactly).
  const ControllerConfig cfg = paper_config();
  const Aircraft a(load_aircraft_file(cfg.aircraft_file));
  const Feedforward& ff = cfg.feedforward;
  for (std::size_t i = 0; i < ff.speed_mps.size(); ++i) {
    TrimRequest r;
    r.airspeed_mps = ff.speed_mps[i];
    r.tilt_rad = a.params().scheduled_tilt_rad(r.airspeed_mps);
    r.rotor_speed_radps = 150.0 / a.rotor(0).params().radius_m;
    const TrimResult t = trim_level_flight(a, r);
    ASSERT_TRUE(t.converged) << r.airspeed_mps;
    const double tol = deg_to_rad(0.005);
    EXPECT_NEAR(ff.collective_rad[i], t.collective_rad, tol) << r.airspeed_mps << " m/s";
    EXPECT_NEAR(ff.pitch_rad[i], t.pitch_rad, tol) << r.airspeed_mps << " m/s";
    EXPECT_NEAR(ff.pitch_control_rad[i], t.pitch_control_rad, tol) << r.airspeed_mps << " m/s";
  }
}

TEST(FlightControllerMixer, EachRotorAxisMovesOnlyItsAxisInHover) {
  const ControllerConfig c = paper_config();
  const Aircraft a(load_aircraft_file(c.aircraft_file));
  const TrimResult t = trim_at(a, 0.0);
  const double d = deg_to_rad(1.0);
  const Eigen::Vector4d base = response(a, t, {}, {}, {});
  for (int axis = 0; axis < 3; ++axis) {  // roll, pitch, yaw
    std::vector<double> coll;
    for (const MixerAxes& m : c.rotor_mix) coll.push_back(d * (axis == 0 ? m.roll : axis == 1 ? m.pitch : m.yaw));
    const Eigen::Vector4d r = response(a, t, coll, {}, {}) - base;
    std::printf("  axis %d: pdot %.4f qdot %.4f rdot %.4f rad/s^2, wdot %.4f m/s^2\n", axis, r[0], r[1], r[2], r[3]);
    EXPECT_GT(r[axis], 0.0) << "a positive axis command accelerates that axis positively";
    // Cross-coupling in moments (I * accel): the allocation assumes torque proportional
    // to thrust, which holds to about 20 % for the yaw axis.
    const Eigen::Vector3d inertia(a.params().body.inertia_body_kgm2(0, 0), a.params().body.inertia_body_kgm2(1, 1),
                                  a.params().body.inertia_body_kgm2(2, 2));
    for (int other = 0; other < 3; ++other) {
      if (other != axis) {
        EXPECT_LT(inertia[other] * std::abs(r[other]), 0.25 * inertia[axis] * std::abs(r[axis]))
            << "axis " << axis << " -> " << other;
      }
    }
    EXPECT_LT(std::abs(r[3]), 0.05) << "no change of total thrust";
  }
  // Differential tilt for yaw: nose right, little roll or pitch.
  std::vector<double> tilt;
  for (double k : c.rotor_yaw_tilt) tilt.push_back(d * k);
  const Eigen::Vector4d r = response(a, t, {}, tilt, {}) - base;
  std::printf("  yaw tilt: pdot %.4f qdot %.4f rdot %.4f\n", r[0], r[1], r[2]);
  EXPECT_GT(r[2], 0.0);
  EXPECT_LT(std::abs(r[0]), 0.2 * r[2]);
}

TEST(FlightControllerMixer, SurfaceAxesAtCruise) {
  const ControllerConfig c = paper_config();
  const Aircraft a(load_aircraft_file(c.aircraft_file));
  const TrimResult t = trim_at(a, 80.0);
  const double d = deg_to_rad(1.0);
  const Eigen::Vector4d base = response(a, t, {}, {}, {});
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> defl;
    for (const MixerAxes& m : c.surface_mix) defl.push_back(d * (axis == 0 ? m.roll : axis == 1 ? -m.pitch : m.yaw));
    const Eigen::Vector4d r = response(a, t, {}, {}, defl) - base;
    std::printf("  surfaces axis %d: pdot %.4f qdot %.4f rdot %.4f rad/s^2\n", axis, r[0], r[1], r[2]);
    // The surfaces' pitch axis is the trim's pitch control: + is nose up, deflection -1.
    EXPECT_GT(axis == 1 ? -r[1] : r[axis], 0.0) << "axis " << axis;
  }
}


std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / (name + std::to_string(::getpid()) + ".yaml")).string();
  std::ofstream(path) << text;
  return path;
}

std::string mission_error(const std::string& legs) {
  const std::string path = write_temp("mission_", "mission:\n  name: m\n  start: ground\n  legs:\n" + legs);
  const std::string e = test::config_error_of([&] { validate_mission(load_mission_file(path), paper_config()); });
  std::filesystem::remove(path);
  return e;
}

TEST(Mission, BadMissionsAreRefusedWithTheLegAndKey) {
  EXPECT_EQ(mission_error("    - {takeoff: {height_m: 30}}\n    - {fly: {speed_mps: 80}}\n    - {land: {}}\n"),
            "(no error)");
  EXPECT_NE(mission_error("    - {fly: {speed_mps: 10}}\n").find("must begin with a takeoff"), std::string::npos);
  EXPECT_NE(mission_error("    - {takeoff: {height_m: 30}}\n    - {fly: {speed_mps: 86}}\n").find(
                "legs[1] (fly, line 6): speed_mps 86"),
            std::string::npos);
  EXPECT_NE(mission_error("    - {takeoff: {height_m: 30}}\n    - {fly: {height_m: 10}}\n").find("below the lowest"),
            std::string::npos);
  EXPECT_NE(mission_error("    - {takeoff: {height_m: 30}}\n    - {fly: {heading_deg: 400}}\n").find("[0, 360)"),
            std::string::npos);
  EXPECT_NE(mission_error("    - {takeoff: {height_m: 30}}\n    - {fly: {sped_mps: 10}}\n").find("sped_mps"),
            std::string::npos);
  EXPECT_NE(mission_error("    - {takeoff: {height_m: 30}}\n    - {land: {}}\n    - {fly: {speed_mps: 10}}\n")
                .find("land must be the last leg"),
            std::string::npos);
  EXPECT_NE(mission_error("    - {takeoff: {height_m: 30}}\n    - {hover: {}}\n").find("takeoff, fly or land"),
            std::string::npos);
}

TEST(ControllerConfig, AMixerEntryTheAircraftDoesNotHaveIsAnError) {
  std::ifstream in(test::source_path("config/controllers/paper_evtol_stub.yaml"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string from = "      aileron_left: {pitch: 0, roll: 1, yaw: 0}\n";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), from + "      flap: {pitch: 0, roll: 0, yaw: 0}\n");
  // Keep the relative aircraft path valid: write next to the shipped file.
  const std::string path = test::source_path("config/controllers/.test_bad_mixer.yaml");
  std::ofstream(path) << text;
  const std::string e = test::config_error_of([&] { load_controller_config(path); });
  std::filesystem::remove(path);
  EXPECT_NE(e.find("flap"), std::string::npos) << e;
}

using test_support::InProcess;

TEST(FlightController, TheEstimateFollowsTruthInATransition) {
  InProcess f("config/scenarios/paper_ground.yaml", paper_config(), "config/missions/paper_profile.yaml");
  double tilt = 0.0, heading = 0.0, vel = 0.0, height = 0.0;
  const double h0 = -f.sim.truth().pos_ned_m.z();
  for (int s = 0; s < 140; ++s) {  // take-off, climb, hover, transition to fixed-wing flight
    f.run(1.0);
    const VehicleTruth& t = f.sim.truth();
    const Estimate& e = f.fc.estimate();
    tilt = std::max({tilt, std::abs(e.euler.roll_rad - t.euler.roll_rad), std::abs(e.euler.pitch_rad - t.euler.pitch_rad)});
    heading = std::max(heading, std::abs(std::remainder(e.euler.yaw_rad - t.euler.yaw_rad, 2.0 * kPi)));
    vel = std::max(vel, (t.vel_ned_mps - e.vel_ned_mps).norm());
    height = std::max(height, std::abs((-t.pos_ned_m.z() - h0) - e.height_m));
  }
  std::printf("  over 140 s: roll/pitch error max %.3f deg, heading %.3f deg, velocity %.3f m/s, height %.3f m\n",
              rad_to_deg(tilt), rad_to_deg(heading), vel, height);
  EXPECT_GT(f.sim.truth().true_airspeed_mps, 50.0) << "the flight got to fixed-wing speed";
  // Sensor-level bounds (config/sensors/hil_default.yaml): accelerometer bias 0.02 m/s^2
  // (0.12 deg of tilt) and the GNSS-derived acceleration's lag (0.1 s latency plus a
  // 0.3 s filter, while the acceleration changes by 1 m/s^2 in the transition) give up
  // to 0.7 deg of tilt here; a tilt error turns into tan(inclination) = 2 times as much heading
  // error through the 64 deg inclined field; GNSS velocity noise 0.05 m/s, baro 0.12 m.
  EXPECT_LT(rad_to_deg(tilt), 1.0);
  EXPECT_LT(rad_to_deg(heading), 1.5);
  EXPECT_LT(vel, 0.5);
  EXPECT_LT(height, 1.0);
}

// The modes a bench operator reads through the paper profile (issue 23): each entered once
// in its leg and in the flight's order, none flapping (they did: hover and transition three
// times between 17 and 29 m/s, descent printed in the climb leg, deceleration / hover /
// transition in the last legs). The whole-flight tests over DDS assert the same sequence.
TEST(FlightController, ThePaperProfilesModesComeOnceEachInOrder) {
  InProcess f("config/scenarios/paper_ground.yaml", paper_config(), "config/missions/paper_profile.yaml");
  std::vector<std::string> modes{to_string(f.fc.output().mode)};
  for (long k = 0; k < std::lround(700.0 / 0.02) && !f.fc.telemetry().finished; ++k) {
    f.frame();
    const std::string m = to_string(f.fc.output().mode);
    if (m != modes.back()) {
      modes.push_back(m);
      std::printf("  t %6.1f s  %-15s leg %d  height %6.1f m  airspeed %5.1f m/s  tilt %4.1f deg\n", f.fc.estimate().time_s,
                  m.c_str(), f.fc.telemetry().leg, f.fc.estimate().height_m, f.fc.estimate().airspeed_mps,
                  rad_to_deg(f.fc.telemetry().tilt_cmd_rad));
    }
  }
  EXPECT_TRUE(f.fc.telemetry().finished);
  const std::vector<std::string> expected{"on_ground", "takeoff", "climb", "hover", "transition", "fixed_wing",
                                          "deceleration", "back_transition", "hover", "descent", "landing", "on_ground"};
  EXPECT_EQ(modes, expected);
}

// The paper profile in MIL-F-8785C moderate turbulence (Dryden, W20 = 30 kt: sigma_w
// 1.54 m/s below 1000 ft; `deploy/run_main.sh --turbulence moderate`), seed 1, with the whole
// flight's acceptance relaxed (docs/model/turbulence.md, "Flying in it"): it finishes and
// lands without an abort; cruise 80 +- 4 m/s and height within 12 m once there (still air:
// +-2 m/s, 5 m); |q| in the transitions under 12 deg/s (still air: 5); the heading hold in
// the cruise leg within 8 deg (still air: 3.5); the touchdown under 1 m/s of sink.
TEST(FlightController, ThePaperProfileFliesInModerateTurbulence) {
  Scenario sc = load_scenario_file(test::source_path("config/scenarios/paper_ground.yaml"));
  set_turbulence(sc, "moderate", 1);
  InProcess f(sc, paper_config(), "config/missions/paper_profile.yaml");
  bool reached = false, airborne = false, touched = false;
  double cruise_min = 1e9, cruise_max = 0.0, band = 0.0, q_max = 0.0, sink = 0.0, hold = 0.0;
  for (long k = 0; k < std::lround(700.0 / 0.02) && !f.fc.telemetry().finished; ++k) {
    f.frame();
    const VehicleTruth& t = f.sim.truth();
    const Telemetry& tel = f.fc.telemetry();
    const Mode m = f.fc.output().mode;
    if (m == Mode::kFixedWing && tel.target_speed_mps == 80.0) {
      if (t.true_airspeed_mps > 79.0) reached = true;
      if (reached) {
        cruise_min = std::min(cruise_min, t.true_airspeed_mps);
        cruise_max = std::max(cruise_max, t.true_airspeed_mps);
        band = std::max(band, std::abs(f.fc.estimate().height_m - tel.target_height_m));
      }
    }
    if (tel.leg == 2 && m == Mode::kFixedWing) hold = std::max(hold, std::abs(std::remainder(t.euler.yaw_rad, 2.0 * kPi)));
    if (m == Mode::kTransition || m == Mode::kBackTransition) q_max = std::max(q_max, std::abs(t.omega_body_radps.y()));
    const bool wow = t.loads.weight_on_wheels;
    if (f.fc.estimate().height_m > 2.0) airborne = true;  // not a bounce at lift-off
    if (airborne && wow && !touched) {
      touched = true;
      sink = t.vel_ned_mps.z();
    }
  }
  std::printf("  moderate turbulence: cruise %.2f-%.2f m/s, height within %.2f m; transition |q| max %.2f deg/s; "
              "heading hold within %.2f deg; touchdown sink %.2f m/s\n",
              cruise_min, cruise_max, band, rad_to_deg(q_max), rad_to_deg(hold), sink);
  EXPECT_TRUE(f.fc.telemetry().finished);
  EXPECT_FALSE(f.fc.telemetry().abort_reason.has_value());
  EXPECT_TRUE(reached);
  EXPECT_GT(cruise_min, 76.0);
  EXPECT_LT(cruise_max, 84.0);
  EXPECT_LT(band, 12.0);
  EXPECT_LT(rad_to_deg(q_max), 12.0);
  EXPECT_LT(rad_to_deg(hold), 8.0);
  EXPECT_TRUE(touched);
  EXPECT_LT(sink, 1.0);
}

TEST(FlightController, ALegThatOverrunsAbortsToAHoverWithTheReason) {
  ControllerConfig c = paper_config();
  c.envelope.max_leg_s = 8.0;  // the take-off to 30 m needs about 20 s
  InProcess f("config/scenarios/paper_ground.yaml", c, "config/missions/paper_profile.yaml");
  f.run(60.0);
  ASSERT_TRUE(f.fc.telemetry().abort_reason.has_value());
  EXPECT_NE(f.fc.telemetry().abort_reason->find("leg 0 (takeoff) not done in 8 s"), std::string::npos)
      << *f.fc.telemetry().abort_reason;
  // A hover at the envelope's lowest height, not the rest of the mission.
  const VehicleTruth& t = f.sim.truth();
  EXPECT_NEAR(-t.pos_ned_m.z(), c.envelope.min_height_m, 2.0);
  EXPECT_LT(t.vel_ned_mps.norm(), 0.5);
  EXPECT_EQ(f.fc.output().mode, Mode::kHover);
  EXPECT_TRUE(f.fc.output().armed);
}

// Joining in the air (issue 21): the stub flying the paper profile is replaced at `join_s` by
// a new controller with the same mission, as a killed and restarted process would be. The
// new one never takes off in the air: it finds its height above home from GNSS, resumes the
// leg that fits, and lands the aircraft within the whole flight's acceptance (touchdown sink
// under 1 m/s, at rest near home, mission finished without an abort).
struct JoinCase {
  double join_s;
  const char* phase;
  int resumed_leg;
};

void PrintTo(const JoinCase& c, std::ostream* os) { *os << c.phase << " at " << c.join_s << " s"; }

class JoinInTheAir : public ::testing::TestWithParam<JoinCase> {};

TEST_P(JoinInTheAir, TheReplacementResumesTheMissionAndLands) {
  const JoinCase jc = GetParam();
  InProcess f("config/scenarios/paper_ground.yaml", paper_config(), "config/missions/paper_profile.yaml");
  f.run(jc.join_s);
  const double true_height = -f.sim.truth().pos_ned_m.z() - 1.05;  // above the ground, as the stub counts
  FlightController joined(paper_config(), load_mission_file(test::source_path("config/missions/paper_profile.yaml")));
  double max_sink = 0.0, min_height = 1e9;
  bool finished = false, took_off = false;
  for (long k = 0; k < std::lround(600.0 / 0.02) && !finished; ++k) {
    const ControllerOutput& out = joined.step(f.sim.sensors());
    if (out.mode == Mode::kTakeoff) took_off = true;
    AircraftControls u = out.controls;
    if (!out.armed) std::fill(u.rotor_speed_radps.begin(), u.rotor_speed_radps.end(), 0.0);
    f.sim.set_controls(u);
    f.sim.step_frame();
    const VehicleTruth& t = f.sim.truth();
    min_height = std::min(min_height, -t.pos_ned_m.z());
    if (-t.pos_ned_m.z() < 1.3) max_sink = std::max(max_sink, t.vel_ned_mps.z());
    finished = joined.telemetry().finished;
  }
  const Telemetry& tel = joined.telemetry();
  ASSERT_TRUE(tel.join_message.has_value());
  std::printf("  %s at %.0f s (true height %.1f m): %s\n", jc.phase, jc.join_s, true_height, tel.join_message->c_str());
  EXPECT_NE(tel.join_message->find("resuming mission paper_profile at leg " + std::to_string(jc.resumed_leg)),
            std::string::npos)
      << *tel.join_message;
  EXPECT_TRUE(joined.estimate().joined_in_air);
  EXPECT_FALSE(took_off) << "a take-off in the air";
  EXPECT_FALSE(tel.abort_reason.has_value()) << *tel.abort_reason;
  EXPECT_TRUE(finished) << "the mission did not finish in 600 s";
  EXPECT_FALSE(joined.output().armed);
  EXPECT_GT(min_height, 0.5) << "the aircraft went into the ground";
  EXPECT_LT(max_sink, 1.0) << "touchdown sink";
  const VehicleTruth& t = f.sim.truth();
  EXPECT_LT(t.vel_ned_mps.norm(), 0.1) << "at rest";
}

INSTANTIATE_TEST_SUITE_P(PaperProfile, JoinInTheAir,
                         ::testing::Values(JoinCase{47.0, "hover", 2}, JoinCase{90.0, "transition", 2},
                                           JoinCase{150.0, "cruise", 3}),
                         [](const ::testing::TestParamInfo<JoinCase>& i) { return std::string(i.param.phase); });

// Without the mission's home altitude a controller cannot tell a hover from the ground: it
// says so at its first sample (and keeps today's take-off point: the first sample).
TEST(JoinInTheAir, AMissionWithoutHomeSaysWhatTheControllerCannotKnow) {
  Mission m = load_mission_file(test::source_path("config/missions/hover_hop.yaml"));
  m.home_altitude_msl_m.reset();
  InProcess f("config/scenarios/paper_ground.yaml", paper_config(), "config/missions/hover_hop.yaml");
  FlightController fc(paper_config(), m);
  fc.step(f.sim.sensors());
  ASSERT_TRUE(fc.telemetry().join_message.has_value());
  EXPECT_NE(fc.telemetry().join_message->find("states no home_altitude_msl_m"), std::string::npos);
  EXPECT_FALSE(fc.estimate().joined_in_air);
}

}  // namespace
}  // namespace evtol::fcs
