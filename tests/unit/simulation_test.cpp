// The deterministic core the node drives (sim_core/sim): scenarios from YAML, the
// initial conditions, integer time, controls at step boundaries, sensors at frame
// starts, faults, and bit-identical repeatability.

#include "sim_core/sim/simulation.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include <unistd.h>

#include <gtest/gtest.h>

#include "sim_core/math/units.h"
#include "sim_core/sim/divergence_guard.h"
#include "support/config_error.h"
#include "support/scenario_variant.h"

namespace evtol {
namespace {

namespace fs = std::filesystem;
const std::string kScenarios = std::string(EVTOL_SOURCE_DIR) + "/config/scenarios/";

// The shipped ground scenario with one line replaced (`from` -> `to`).
std::string ground_variant(const std::string& from, const std::string& to) {
  return test::scenario_variant("paper_ground.yaml", from, to);
}

TEST(Scenario, ShippedScenariosLoad) {
  for (const char* name : {"paper_ground.yaml", "paper_hover.yaml", "paper_cruise.yaml"}) {
    const Scenario s = load_scenario_file(kScenarios + name);
    EXPECT_EQ(s.vehicle_id, 1u);
    EXPECT_DOUBLE_EQ(s.frame_s, 0.02);
    EXPECT_EQ(s.steps_per_frame, 4);  // paper 5.1: 4 x 5 ms RK4 steps per 20 ms frame
    EXPECT_TRUE(fs::exists(s.aircraft_file));
  }
}

TEST(Scenario, ErrorsNameTheFileAndTheKey) {
  std::string f = ground_variant("timeout_policy: hold_last", "timeout_policy: hold_first");
  EXPECT_NE(test::config_error_of([&] { load_scenario_file(f); }).find(
                ".yaml: scenario.lockstep.timeout_policy: must be one of {hold_last, hold_trim, stop}, got 'hold_first'"),
            std::string::npos)
      << test::config_error_of([&] { load_scenario_file(f); });
  f = ground_variant("  seed: 42\n", "  seed: 42\n  speed: 3\n");
  EXPECT_NE(test::config_error_of([&] { load_scenario_file(f); }).find("scenario.speed: unknown key 'speed' (line 9)"), std::string::npos)
      << test::config_error_of([&] { load_scenario_file(f); });
  f = ground_variant("steps_per_frame: 4", "steps_per_frame: 3");  // 20 ms / 3 is not whole ns
  EXPECT_NE(test::config_error_of([&] { load_scenario_file(f); }).find("whole number of ns"), std::string::npos);
  f = ground_variant("frame_s: 0.02", "frame_s: 0.03");  // 50 Hz sensors do not divide 33.3 Hz frames
  EXPECT_NE(test::config_error_of([&] { load_scenario_file(f); }).find("must divide the frame rate"),
            std::string::npos)
      << test::config_error_of([&] { load_scenario_file(f); });
  f = ground_variant("  seed: 42\n", "  seed: 42\n  start_utc: 2026-02-30T00:00:00Z\n");
  EXPECT_NE(test::config_error_of([&] { load_scenario_file(f); }).find("scenario.start_utc: no such time"),
            std::string::npos)
      << test::config_error_of([&] { load_scenario_file(f); });
  f = ground_variant("  seed: 42\n", "  seed: 42\n  start_utc: 2026-06-21T10:00:00Z\n");
  EXPECT_EQ(load_scenario_file(f).start_utc_usec, 1782036000LL * 1000000);
  EXPECT_EQ(Simulation(load_scenario_file(f)).sensors().utc_start_usec, 1782036000LL * 1000000) << "every sample has it";
  fs::remove(f);
}

class GroundSim : public ::testing::Test {
 protected:
  Simulation sim{load_scenario_file(kScenarios + "paper_ground.yaml")};
};

TEST_F(GroundSim, RestsOnItsGearAndItsSensorsSayWhere) {
  const VehicleTruth& t = sim.truth();
  EXPECT_TRUE(t.loads.weight_on_wheels);
  // Static equilibrium after the settling: specific force (0, 0, -g), no motion.
  EXPECT_NEAR(t.specific_force_body_mps2.z(), -kGravity_mps2, 1e-3);
  EXPECT_NEAR(t.vel_body_mps.norm(), 0.0, 1e-3);
  EXPECT_NEAR(t.geodetic.latitude_deg, 48.1, 1e-6);  // within 0.1 m of the origin
  const SensorFrame& s = sim.sensors();
  EXPECT_EQ(s.frame, 0u);
  EXPECT_EQ(s.new_mask, kSensorImu | kSensorMag | kSensorBaro | kSensorAirData | kSensorGnss);
  // Origin 520 m MSL, CG 1.1 m above the ground; barometer bias 50 Pa 1-sigma (~4.3 m).
  EXPECT_NEAR(s.baro.pressure_altitude_m, 521.1, 15.0);
  EXPECT_NEAR(s.gnss.position.altitude_msl_m, 521.1, 8.0);
}

TEST_F(GroundSim, TimeIsCountedInWholeStepsAndFrames) {
  EXPECT_EQ(sim.frame_ns(), 20000000);
  sim.step();
  sim.step();
  sim.step();
  EXPECT_EQ(sim.frame(), 0u);
  EXPECT_EQ(sim.time_ns(), 15000000);
  EXPECT_THROW(sim.sensors(), std::logic_error);  // only at a frame start
  sim.step();
  EXPECT_EQ(sim.frame(), 1u);
  EXPECT_EQ(sim.time_ns(), 20000000);
  for (int k = 0; k < 49; ++k) sim.step_frame();
  EXPECT_EQ(sim.time_ns(), 1000000000);  // exactly 1 s after 50 frames
}

TEST_F(GroundSim, ControlsOfTheWrongSizeAreRefused) {
  AircraftControls c = sim.aircraft().make_controls();
  c.tilt_cmd_rad.pop_back();
  try {
    sim.set_controls(c);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "controls: tilt_rad: 5 entries, the aircraft 'paper_evtol' has 6");
  }
  c = sim.aircraft().make_controls();
  c.rotor_speed_radps[0] = -1.0;
  EXPECT_THROW(sim.set_controls(c), std::invalid_argument);
}

TEST_F(GroundSim, SameInputsGiveBitIdenticalStatesAndSamples) {
  Simulation other(load_scenario_file(kScenarios + "paper_ground.yaml"));
  AircraftControls c = sim.initial_controls();
  for (auto& coll : c.rotor_collective_rad) coll = deg_to_rad(11.0);  // lifts off
  for (Simulation* s : {&sim, &other}) s->set_controls(c);
  for (int k = 0; k < 100; ++k) {
    const SensorFrame a = sim.sensors();
    const SensorFrame& b = other.sensors();
    ASSERT_EQ(a.imu.specific_force_body_mps2, b.imu.specific_force_body_mps2) << k;
    ASSERT_EQ(a.baro.pressure_pa, b.baro.pressure_pa);
    sim.step_frame();
    other.step_frame();
  }
  EXPECT_EQ(sim.state(), other.state());
  EXPECT_FALSE(sim.truth().loads.weight_on_wheels) << "it flew";
  // Reset: back to frame 0 with the same first sample (the noise restarts).
  Simulation fresh(load_scenario_file(kScenarios + "paper_ground.yaml"));
  sim.reset();
  EXPECT_EQ(sim.frame(), 0u);
  EXPECT_EQ(sim.state(), fresh.state());
  EXPECT_EQ(sim.sensors().imu.angular_rate_body_radps, fresh.sensors().imu.angular_rate_body_radps);
}

TEST_F(GroundSim, AFailedRotorStopsAndProducesNoThrust) {
  AircraftControls c = sim.initial_controls();
  for (auto& coll : c.rotor_collective_rad) coll = deg_to_rad(8.0);
  sim.set_controls(c);
  sim.fail_rotor(3);
  for (int k = 0; k < 50; ++k) sim.step_frame();
  const VehicleTruth& t = sim.truth();
  EXPECT_EQ(t.rotor_speed_radps[3], 0.0);
  EXPECT_NEAR(t.rotor_thrust_n[3], 0.0, 1.0);
  EXPECT_GT(t.rotor_thrust_n[2], 1000.0);
  EXPECT_TRUE(sim.state().allFinite());
  ASSERT_EQ(sim.active_faults().size(), 1u);
  EXPECT_EQ(sim.active_faults()[0].rfind("rotor_failure:", 0), 0u);
  EXPECT_THROW(sim.fail_rotor(6), std::out_of_range);
  sim.clear_faults();
  EXPECT_TRUE(sim.active_faults().empty());
}

TEST_F(GroundSim, ATrimPointResetDoesNotReplaceTheScenariosInitialCondition) {
  Simulation fresh(load_scenario_file(kScenarios + "paper_ground.yaml"));
  sim.fail_rotor(1);
  sim.reset_to_trim(0.0, 50.0);
  EXPECT_NEAR(sim.truth().pos_ned_m.z(), -50.0, 1e-9);
  EXPECT_TRUE(sim.active_faults().empty()) << "a reset clears the faults";
  sim.reset();  // back to the scenario's: at rest on the gear
  EXPECT_EQ(sim.state(), fresh.state());
  EXPECT_EQ(sim.initial_controls().rotor_collective_rad, fresh.initial_controls().rotor_collective_rad);
}

// The truth's loads are the last RK4 stage's (simulation.h, truth()): at a step's end time,
// at x + h k3 instead of x_end, with the frame's held wake field. Against the loads of the
// end state itself (a derivative of its own, every wake evaluated at that state, as the
// truth was computed before), on the hover scenario's controls and after a collective step:
// specific force within kBound of it; before any step (frame 0) they are that evaluation.
TEST(HoverSim, TheTruthsLoadsAreTheLastStagesAndCloseToTheEndStatesOwn) {
  Simulation sim(load_scenario_file(kScenarios + "paper_hover.yaml"));
  const Aircraft& a = sim.aircraft();
  Aircraft::Workspace w = a.make_workspace();
  w.ideal_governor = false;
  const double m = a.params().body.mass_kg;
  Environment env;
  env.origin_altitude_m = sim.scenario().origin.altitude_msl_m;
  const auto own = [&](AircraftLoads& loads) {
    StateVector xdot = StateVector::Zero(a.state_size());
    a.derivative(sim.controls(), env, sim.state(), xdot, w, &loads);
    return Vec3(loads.total().force_body_n / m);
  };
  AircraftLoads loads;
  EXPECT_EQ(sim.truth().specific_force_body_mps2, own(loads)) << "frame 0: the state's own";
  EXPECT_EQ(sim.truth().rotor_thrust_n, w.rotor_thrust_n);
  constexpr double kBound = 0.02;  // m/s^2, of 9.8 carried by the rotors (measured: 0.009, after the step)
  double worst = 0.0, worst_thrust = 0.0;
  AircraftControls c = sim.controls();
  for (int k = 0; k < 100; ++k) {
    if (k == 50) {  // a collective step of 1 deg: the inflow and the drives move
      for (double& coll : c.rotor_collective_rad) coll += deg_to_rad(1.0);
      sim.set_controls(c);
    }
    sim.step_frame();
    // At frame 50's end the collective is still on its way (actuator_rates: 40 deg/s), so the
    // command is not what the last stage flew; from frame 51 on it is.
    if (k == 50) continue;
    const VehicleTruth& t = sim.truth();
    const Vec3 f = own(loads);
    worst = std::max(worst, (t.specific_force_body_mps2 - f).norm());
    for (std::size_t i = 0; i < t.rotor_thrust_n.size(); ++i) {
      worst_thrust = std::max(worst_thrust, std::abs(t.rotor_thrust_n[i] - w.rotor_thrust_n[i]));
    }
    EXPECT_EQ(t.loads.weight_on_wheels, loads.weight_on_wheels);
    // The acceleration is the same loads' (d(v_ned)/dt = R f + g).
    EXPECT_LT((t.accel_ned_mps2 - (t.q_ned_body * t.specific_force_body_mps2 + Vec3(0.0, 0.0, kGravity_mps2))).norm(),
              1e-12);
  }
  EXPECT_LT(worst, kBound);
  EXPECT_LT(worst_thrust, kBound * m / 6.0);
  std::printf("truth vs the end state's own loads: specific force within %.2g m/s^2, rotor thrust within %.3g N\n",
              worst, worst_thrust);
}

TEST(HoverSim, TheTrimmedInitialConditionHolds) {
  // The hover scenario starts in trim (analysis/trim.h: zero averaged accelerations),
  // so on its own controls it stays put for a second (the per-blade loads ripple).
  Simulation sim(load_scenario_file(kScenarios + "paper_hover.yaml"));
  const Vec3 p0 = sim.truth().pos_ned_m;
  EXPECT_NEAR(p0.z(), -100.0, 1e-9);
  for (int k = 0; k < 50; ++k) sim.step_frame();
  const VehicleTruth& t = sim.truth();
  EXPECT_LT((t.pos_ned_m - p0).norm(), 0.1);
  EXPECT_LT(t.vel_ned_mps.norm(), 0.2);
  EXPECT_FALSE(t.loads.weight_on_wheels);
  // Hover: the rotors carry the weight, about 3.27 kN each (DESIGN.md: ~3.3 kN).
  for (double T : t.rotor_thrust_n) EXPECT_NEAR(T, 2000.0 * kGravity_mps2 / 6.0, 300.0);
}

// No command the aircraft accepts crashes the physics (issue 21: 600 rad/s, then finite and
// non-negative, once ended in a SIGSEGV). From hover, each of 12 seeded commands with every
// value drawn from the ends and the inside of its command_limits range flies 25 frames (0.5 s):
// the steps either go on with a finite state or stop with DivergenceError; nothing else.
// Both shipped aircraft: the paper's (with its powertrain) and the quad (rotor speed as commanded).
TEST(CommandEnvelope, EveryCommandWithinTheLimitsFliesOrStopsCleanly) {
  for (const char* aircraft : {"paper_evtol.yaml", "quad_tiltrotor.yaml"}) {
    Scenario sc = load_scenario_file(kScenarios + "paper_hover.yaml");
    sc.aircraft_file = std::string(EVTOL_SOURCE_DIR) + "/config/aircraft/" + aircraft;
    Simulation sim(sc);
    const CommandLimits& l = sim.aircraft().params().command_limits;
    std::uint64_t state = 0x9E3779B97F4A7C15ull;  // SplitMix64 (Steele et al. 2014): seeded, portable
    auto uniform = [&] {
      state += 0x9E3779B97F4A7C15ull;
      std::uint64_t z = state;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    };
    auto pick = [&](const CommandRange& r) {  // an end a third of the time each, else inside
      const double u = uniform();
      return u < 1.0 / 3.0 ? r.min : u < 2.0 / 3.0 ? r.max : r.min + uniform() * (r.max - r.min);
    };
    int diverged = 0;
    for (int k = 0; k < 12; ++k) {
      sim.reset();
      AircraftControls c = sim.initial_controls();
      for (std::size_t i = 0; i < c.rotor_speed_radps.size(); ++i) {
        c.rotor_speed_radps[i] = pick(l.rotor_speed_radps);
        c.rotor_collective_rad[i] = pick(l.collective_rad);
        c.tilt_cmd_rad[i] = pick(l.tilt_rad[i]);
      }
      for (double& d : c.deflection_rad) d = pick(l.deflection_rad);
      ASSERT_NO_THROW(sim.set_controls(c));
      try {
        for (int f = 0; f < 25; ++f) sim.step_frame();
        EXPECT_TRUE(sim.state().allFinite()) << aircraft << " command " << k;
      } catch (const DivergenceError& e) {
        ++diverged;
        EXPECT_TRUE(sim.state().allFinite()) << "the state kept is the last good one: " << e.what();
      }
    }
    RecordProperty(std::string(aircraft) + "_diverged", diverged);
  }
}

// The fault catalogue's actuator modes (sim/actuator_faults.h), each on a ruddervator and a
// rotor's collective of the hovering paper aircraft: what the actuator does is what the mode
// says, whatever is commanded, reached at the actuator's own rate (the aircraft file's
// actuator_rates: surfaces 80 deg/s, collective 40 deg/s), and it shows in the truth (the
// surface's deflection, the rotor's thrust).
TEST(ActuatorFaults, EachModeDoesWhatItSays) {
  Simulation sim(load_scenario_file(kScenarios + "paper_hover.yaml"));
  const ActuatorFaultStage& stage = sim.actuator_faults();
  const int surface = *stage.channel_named("surface:ruddervator_left");
  const int collective = *stage.channel_named("collective:rear_left");
  ASSERT_EQ(surface, 3 * 6 + 3);
  ASSERT_EQ(collective, 6 + 5);
  const auto deflection = [&] { return sim.truth().surface_deflection_rad[3]; };
  const auto settle = [&] {  // 0.6 s: 48 deg of travel at 80 deg/s
    for (int k = 0; k < 30; ++k) sim.step_frame();
  };
  AircraftControls cmd = sim.initial_controls();
  const double trim = cmd.deflection_rad[3];
  cmd.deflection_rad[3] = trim + deg_to_rad(10.0);
  sim.set_controls(cmd);
  // The nominal rate: 80 deg/s, so 10 deg takes 0.125 s; after one frame it has moved 1.6 deg.
  sim.step_frame();
  EXPECT_NEAR(deflection(), trim + deg_to_rad(1.6), 1e-12);
  settle();
  EXPECT_NEAR(deflection(), trim + deg_to_rad(10.0), 1e-12);

  sim.set_actuator_fault(surface, ActuatorFaultMode::kStuck, deg_to_rad(-3.0));
  cmd.deflection_rad[3] = deg_to_rad(12.0);
  sim.set_controls(cmd);
  settle();
  EXPECT_NEAR(deflection(), deg_to_rad(-3.0), 1e-12) << "stuck whatever is commanded";

  sim.set_actuator_fault(surface, ActuatorFaultMode::kEffectiveness, 0.25);
  settle();
  EXPECT_NEAR(deflection(), 0.25 * deg_to_rad(12.0), 1e-12);
  sim.set_actuator_fault(surface, ActuatorFaultMode::kReversed, 0.0);
  settle();
  EXPECT_NEAR(deflection(), -deg_to_rad(12.0), 1e-12);
  sim.set_actuator_fault(surface, ActuatorFaultMode::kHardOver, -1.0);
  settle();
  EXPECT_NEAR(deflection(), deg_to_rad(-25.0), 1e-12) << "the command_limits' minimum";

  // A rate limit of 20 deg/s (below the nominal 80), from -25 deg to the 12 commanded: 37 deg
  // in 1.85 s.
  sim.set_actuator_fault(surface, ActuatorFaultMode::kRateLimit, deg_to_rad(20.0));
  EXPECT_NEAR(deflection(), deg_to_rad(-25.0), 1e-12);
  for (int k = 0; k < 50; ++k) sim.step_frame();  // 1 s
  EXPECT_NEAR(deflection(), deg_to_rad(-5.0), 1e-12);
  for (int k = 0; k < 50; ++k) sim.step_frame();
  EXPECT_NEAR(deflection(), deg_to_rad(12.0), 1e-12) << "arrived, and holds the command";

  // A collective stuck at 0 deg: that rotor's thrust goes, the others' stay.
  sim.clear_faults();
  const double before = sim.truth().rotor_thrust_n[5], other = sim.truth().rotor_thrust_n[4];
  sim.set_actuator_fault(collective, ActuatorFaultMode::kStuck, 0.0);
  for (int k = 0; k < 25; ++k) sim.step_frame();
  EXPECT_LT(sim.truth().rotor_thrust_n[5], 0.5 * before);
  EXPECT_GT(sim.truth().rotor_thrust_n[4], 0.8 * other);
  EXPECT_EQ(sim.active_faults(), std::vector<std::string>{"collective:rear_left:stuck:0"});

  EXPECT_THROW(sim.set_actuator_fault(0, ActuatorFaultMode::kReversed, 0.0), std::invalid_argument);  // a speed
  EXPECT_THROW(sim.set_actuator_fault(surface, ActuatorFaultMode::kEffectiveness, 1.5), std::invalid_argument);
  EXPECT_THROW(sim.set_actuator_fault(99, ActuatorFaultMode::kStuck, 0.0), std::invalid_argument);
  sim.reset();
  EXPECT_TRUE(sim.active_faults().empty()) << "a reset clears every fault";
}

// Faults scripted in the scenario act at their frame's start (a sensor fault on that frame's
// sample, not before), clear at `until`, and two runs are bit-identical.
TEST(FaultScript, ScriptedFaultsActAtTheirFrameAndRunsAreBitIdentical) {
  const std::string file = ground_variant("  status_period_frames: 10\n",
                                   "  status_period_frames: 10\n"
                                   "  faults:\n"
                                   "    - {at_s: 0.2, sensor: gyro, mode: bias, value: 0.05, until_frame: 20}\n"
                                   "    - {at_frame: 25, actuator: \"surface:aileron_right\", mode: stuck, value: 0.1}\n"
                                   "    - {at_s: 0.3, sensor: gnss, mode: dropout}\n");
  const auto run = [&] {
    Simulation sim(load_scenario_file(file));
    std::vector<SensorFrame> samples;
    std::vector<StateVector> states;
    for (int k = 0; k < 30; ++k) {
      samples.push_back(sim.sensors());
      states.push_back(sim.state());
      sim.step_frame();
    }
    return std::make_tuple(samples, states, sim.active_faults(), sim.truth().surface_deflection_rad[0]);
  };
  const auto [a, sa, faults, aileron] = run();
  const auto [b, sb, faults_b, aileron_b] = run();
  for (std::size_t k = 0; k < sa.size(); ++k) EXPECT_EQ(sa[k], sb[k]) << "frame " << k;
  // Until the aileron sticks (frame 25) the physics is the clean run's: the gyro shows the bias.
  Simulation clean(load_scenario_file(kScenarios + "paper_ground.yaml"));
  for (int k = 0; k < 25; ++k) {
    const SensorFrame& c = clean.sensors();
    const double d = a[static_cast<std::size_t>(k)].imu.angular_rate_body_radps.x() - c.imu.angular_rate_body_radps.x();
    if (k >= 10 && k < 20) {
      EXPECT_NEAR(d, 0.05, 1e-12) << "frame " << k;
    } else {
      EXPECT_EQ(d, 0.0) << "frame " << k;
    }
    if (k >= 15 && (a[static_cast<std::size_t>(k)].new_mask & kSensorGnss)) {
      EXPECT_EQ(a[static_cast<std::size_t>(k)].gnss.fix_type, 0) << "frame " << k;
    }
    clean.step_frame();
  }
  EXPECT_EQ(aileron, 0.1);
  EXPECT_EQ(faults, (std::vector<std::string>{"gnss:dropout", "surface:aileron_right:stuck:0.1"}));
}

TEST(FaultScript, AScriptTheAircraftCannotHaveIsRefusedNamingFileAndKey) {
  const std::string file = ground_variant("  status_period_frames: 10\n",
                                   "  status_period_frames: 10\n"
                                   "  faults:\n"
                                   "    - {at_s: 1, actuator: \"surface:flap\", mode: stuck, value: 0.1}\n");
  std::string e;
  try {
    Simulation sim(load_scenario_file(file));
  } catch (const std::invalid_argument& x) {
    e = x.what();
  }
  EXPECT_NE(e.find(": scenario.faults[0] (line 2"), std::string::npos) << e;
  EXPECT_NE(e.find("no actuator 'surface:flap' on aircraft 'paper_evtol' (its actuators: speed:outer_front_right"),
            std::string::npos)
      << e;
  const std::string bad_mode = ground_variant("  status_period_frames: 10\n",
                                       "  status_period_frames: 10\n  faults:\n    - {at_s: 1, sensor: gyro, mode: wobble, value: 1}\n");
  EXPECT_NE(test::config_error_of([&] { load_scenario_file(bad_mode); }).find("unknown sensor fault mode 'wobble'"),
            std::string::npos);
}

// The PX4 quad tilt-rotor (aircraft/quad_tiltrotor_px4.yaml): its rotors take throttle.
Simulation throttle_sim() { return Simulation(load_scenario_file(kScenarios + "quad_px4_ground.yaml")); }

TEST(ThrottleSim, AThrottleAircraftTakesThrottleAndRefusesASpeed) {
  Simulation sim = throttle_sim();
  AircraftControls c = sim.initial_controls();
  ASSERT_EQ(c.rotor_throttle.size(), 4u);
  EXPECT_NEAR(c.rotor_collective_rad[0], deg_to_rad(12.0), 1e-12);  // fixed pitch
  c.rotor_speed_radps[1] = 90.0;
  EXPECT_THROW(
      {
        try {
          sim.set_controls(c);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("rotor_speed_radps[1] = 90: the aircraft 'quad_tiltrotor_px4' takes "
                                               "rotor throttle, not speed"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      std::invalid_argument);
  c = sim.initial_controls();
  c.rotor_throttle[2] = 1.2;
  EXPECT_THROW(sim.set_controls(c), std::invalid_argument);
  c = sim.initial_controls();
  c.rotor_collective_rad[0] = deg_to_rad(14.0);  // not the fixed pitch
  EXPECT_THROW(sim.set_controls(c), std::invalid_argument);
  c = sim.initial_controls();
  c.rotor_speed_radps.clear();  // left out: zero
  EXPECT_NO_THROW(sim.set_controls(c));
  // The paper aircraft takes speed: a throttle is refused.
  Simulation paper(load_scenario_file(kScenarios + "paper_ground.yaml"));
  AircraftControls p = paper.initial_controls();
  p.rotor_throttle.assign(6, 0.0);
  p.rotor_throttle[0] = 0.5;
  EXPECT_THROW(paper.set_controls(p), std::invalid_argument);
  p.rotor_throttle.clear();
  EXPECT_NO_THROW(paper.set_controls(p));
}

TEST(ThrottleSim, ZeroThrottleRestsAndThrottleSpinsTheRotorsToTheMotorsBalance) {
  Simulation sim = throttle_sim();
  const double z0 = sim.truth().pos_ned_m.z();
  for (int k = 0; k < 250; ++k) sim.step_frame();  // 1 s at zero throttle
  EXPECT_NEAR(sim.truth().rotor_speed_radps[0], 0.0, 1e-6);
  EXPECT_NEAR(sim.truth().pos_ned_m.z(), z0, 1e-6);
  AircraftControls c = sim.initial_controls();
  std::fill(c.rotor_throttle.begin(), c.rotor_throttle.end(), 0.55);
  sim.set_controls(c);
  for (int k = 0; k < 750; ++k) sim.step_frame();  // 3 s: the rotors settle (tau ~ 0.03 s)
  const PowertrainOutput& p = *sim.powertrain();
  const ElectricDriveParams& d = sim.aircraft().powertrain()->drive(0).params();
  for (int i = 0; i < 4; ++i) {
    const DriveOutput& o = p.drives[static_cast<std::size_t>(i)];
    // The motor's balance (electric_drive.h): phase voltage = duty m V_bus = e + R i.
    EXPECT_NEAR(o.phase_voltage_v, 0.55 * d.max_modulation * p.bus_voltage_v, 1e-6 * p.bus_voltage_v);
    EXPECT_NEAR(o.phase_voltage_v, d.motor.kt_nm_per_a * o.motor_speed_radps + d.motor.resistance_ohm * o.current_a,
                1e-6 * p.bus_voltage_v);
    EXPECT_GT(o.rotor_speed_radps, 60.0);
  }
  // 0.55 is below the hover throttle (about 0.68): the aircraft is still on its gear.
  EXPECT_TRUE(sim.truth().loads.weight_on_wheels);
  std::fill(c.rotor_throttle.begin(), c.rotor_throttle.end(), 0.8);
  sim.set_controls(c);
  for (int k = 0; k < 500; ++k) sim.step_frame();
  EXPECT_LT(sim.truth().pos_ned_m.z(), z0 - 1.0) << "full power lifts it";
}

}  // namespace
}  // namespace evtol
