// SimControl requests applied to a Simulation and the frame policy, without DDS entities
// (sim_core/node/sim_control_handler.h).
#include "sim_core/node/sim_control_handler.h"

#include <limits>

#include <gtest/gtest.h>

namespace evtol {
namespace {

namespace msg = evtol_msgs::msg;

class SimControlHandler : public ::testing::Test {
 protected:
  SimControlHandler()
      : sim_(load_scenario_file(std::string(EVTOL_SOURCE_DIR) + "/config/scenarios/paper_ground.yaml")),
        policy_(FramePolicyParams{}) {}

  static msg::SimControl request(msg::SimCommand c) {
    msg::SimControl r;
    r.command(c);
    return r;
  }

  Simulation sim_;
  FramePolicy policy_;
};

TEST_F(SimControlHandler, ResetGoesBackToFrameZeroAndForgetsEarlierAnswers) {
  sim_.step_frame();
  sim_.step_frame();
  ASSERT_EQ(sim_.frame(), 2u);
  msg::SimControl r = request(msg::SIM_COMMAND_RESET);
  r.reset_trim_airspeed_mps(-1.0);  // the scenario's own initial condition
  const ControlEffect e = apply_sim_control(r, sim_, policy_);
  EXPECT_EQ(sim_.frame(), 0u);
  EXPECT_TRUE(e.reset);
  EXPECT_TRUE(e.clear_pacing);
  EXPECT_EQ(e.message, "reset to frame 0");
}

TEST_F(SimControlHandler, ABadResetIsRefusedAndChangesNothing) {
  sim_.step_frame();
  msg::SimControl r = request(msg::SIM_COMMAND_RESET);
  r.reset_trim_airspeed_mps(40.0);
  r.reset_altitude_m(-5.0);
  EXPECT_THROW(apply_sim_control(r, sim_, policy_), std::invalid_argument);
  r.reset_trim_airspeed_mps(std::numeric_limits<double>::quiet_NaN());
  EXPECT_THROW(apply_sim_control(r, sim_, policy_), std::invalid_argument);
  EXPECT_EQ(sim_.frame(), 1u);
}

TEST_F(SimControlHandler, PauseStepResumeDriveThePolicy) {
  policy_.next(true, true);
  EXPECT_EQ(apply_sim_control(request(msg::SIM_COMMAND_STEP), sim_, policy_).message,
            "STEP ignored: the sim is not paused");
  apply_sim_control(request(msg::SIM_COMMAND_PAUSE), sim_, policy_);
  EXPECT_EQ(policy_.state(), RunState::kPaused);
  msg::SimControl step = request(msg::SIM_COMMAND_STEP);
  step.step_frames(4);
  const ControlEffect e = apply_sim_control(step, sim_, policy_);
  EXPECT_EQ(e.message, "stepping 4 frames");
  EXPECT_EQ(policy_.step_budget(), 4u);
  const ControlEffect r = apply_sim_control(request(msg::SIM_COMMAND_RESUME), sim_, policy_);
  EXPECT_TRUE(r.restart_clock);
  EXPECT_EQ(policy_.state(), RunState::kRunning);
  EXPECT_EQ(policy_.step_budget(), 0u);
}

TEST_F(SimControlHandler, SetModeAndStop) {
  msg::SimControl m = request(msg::SIM_COMMAND_SET_MODE);
  m.mode(msg::SIM_MODE_REALTIME);
  EXPECT_EQ(apply_sim_control(m, sim_, policy_).message, "mode realtime");
  EXPECT_EQ(policy_.mode(), SimModeKind::kRealtime);
  apply_sim_control(request(msg::SIM_COMMAND_STOP), sim_, policy_);
  EXPECT_EQ(policy_.state(), RunState::kStopped);
}

TEST_F(SimControlHandler, FaultsAreInjectedAndCleared) {
  msg::SimControl f = request(msg::SIM_COMMAND_INJECT_FAULT);
  f.fault(msg::FAULT_GNSS_OUTAGE);
  apply_sim_control(f, sim_, policy_);
  ASSERT_EQ(sim_.active_faults().size(), 1u);
  EXPECT_EQ(sim_.active_faults()[0], "gnss:dropout");
  EXPECT_FALSE(sim_.active_faults().empty());
  f.fault(msg::FAULT_ROTOR_FAILURE);
  f.fault_index(99);  // the aircraft has 6
  EXPECT_THROW(apply_sim_control(f, sim_, policy_), std::out_of_range);
  f.fault(static_cast<msg::FaultKind>(77));
  EXPECT_THROW(apply_sim_control(f, sim_, policy_), std::invalid_argument);
  f.fault(msg::FAULT_GYRO_BIAS);
  f.fault_value(std::numeric_limits<double>::infinity());
  EXPECT_THROW(apply_sim_control(f, sim_, policy_), std::invalid_argument);
  EXPECT_EQ(apply_sim_control(request(msg::SIM_COMMAND_CLEAR_FAULTS), sim_, policy_).message, "faults cleared");
  EXPECT_TRUE(sim_.active_faults().empty());
}

// The catalogue's sensor and actuator kinds: fault_index the channel, fault_value the value.
TEST_F(SimControlHandler, CatalogueFaultsAreInjectedByChannel) {
  msg::SimControl f = request(msg::SIM_COMMAND_INJECT_FAULT);
  f.fault(msg::FAULT_SENSOR_DRIFT);
  f.fault_index(3);  // barometer
  f.fault_value(2.5);
  apply_sim_control(f, sim_, policy_);
  f.fault(msg::FAULT_SENSOR_SPIKES);
  f.fault_index(5);  // gnss
  f.fault_value(30.0);
  apply_sim_control(f, sim_, policy_);
  f.fault(msg::FAULT_ACTUATOR_HARD_OVER);
  f.fault_index(3 * 6 + 2);  // ruddervator_right
  f.fault_value(1.0);
  apply_sim_control(f, sim_, policy_);
  EXPECT_EQ(sim_.active_faults(), (std::vector<std::string>{"barometer:drift:2.5", "gnss:spikes:30@0.05",
                                                            "surface:ruddervator_right:hard_over:1"}));
  f.fault_index(6);  // a sensor channel that is not there
  f.fault(msg::FAULT_SENSOR_BIAS);
  EXPECT_THROW(apply_sim_control(f, sim_, policy_), std::invalid_argument);
  f.fault(msg::FAULT_ACTUATOR_EFFECTIVENESS);
  f.fault_index(0);
  f.fault_value(2.0);  // not in 0..1
  EXPECT_THROW(apply_sim_control(f, sim_, policy_), std::invalid_argument);
  apply_sim_control(request(msg::SIM_COMMAND_CLEAR_FAULTS), sim_, policy_);
  EXPECT_TRUE(sim_.active_faults().empty());
}

TEST_F(SimControlHandler, PowertrainFaultsAreInjectedAndCleared) {
  msg::SimControl f = request(msg::SIM_COMMAND_INJECT_FAULT);
  f.fault(msg::FAULT_MOTOR_FAILURE);
  f.fault_index(1);
  apply_sim_control(f, sim_, policy_);
  f.fault(msg::FAULT_DRIVE_CURRENT_LIMIT);
  f.fault_index(2);
  f.fault_value(0.5);
  apply_sim_control(f, sim_, policy_);
  f.fault(msg::FAULT_CELL_STRINGS_LOST);
  f.fault_value(3.0);
  apply_sim_control(f, sim_, policy_);
  const auto& names = sim_.aircraft().params().rotors;
  EXPECT_EQ(sim_.active_faults(),
            (std::vector<std::string>{"motor_failure:" + names[1].name, "drive_current_limit:" + names[2].name + ":0.500000",
                                      "cell_strings_lost:3"}));
  f.fault_value(2.5);  // not a whole number of strings
  EXPECT_THROW(apply_sim_control(f, sim_, policy_), std::invalid_argument);
  f.fault(msg::FAULT_DRIVE_CURRENT_LIMIT);
  f.fault_value(-0.1);
  EXPECT_THROW(apply_sim_control(f, sim_, policy_), std::invalid_argument);
  f.fault(msg::FAULT_MOTOR_FAILURE);
  f.fault_index(6);
  EXPECT_THROW(apply_sim_control(f, sim_, policy_), std::out_of_range);
  apply_sim_control(request(msg::SIM_COMMAND_CLEAR_FAULTS), sim_, policy_);
  EXPECT_TRUE(sim_.active_faults().empty());
}

TEST_F(SimControlHandler, AnUnknownCommandIsRefused) {
  EXPECT_THROW(apply_sim_control(request(static_cast<msg::SimCommand>(200)), sim_, policy_), std::invalid_argument);
}

// The air at run time (docs/model/turbulence.md): the aircraft at rest on its gear feels
// the wind a request sets, a gust that starts with the request, turbulence switched on and
// off; a reset goes back to the scenario's still air; a bad value changes nothing.
TEST_F(SimControlHandler, WindGustsAndTurbulenceChangeTheAirUntilAReset) {
  msg::SimControl w = request(msg::SIM_COMMAND_SET_WIND);
  w.wind_speed_mps(8.0);
  w.wind_from_deg(270.0);
  EXPECT_EQ(apply_sim_control(w, sim_, policy_).message, "wind 8.0 m/s from 270 deg");
  sim_.step_frame();
  EXPECT_NEAR(sim_.truth().true_airspeed_mps, 8.0, 0.05);  // no shear without a wind block
  msg::SimControl g = request(msg::SIM_COMMAND_GUST);
  g.gust_amplitude_ned_mps().z(-3.0);
  g.gust_rise_s(0.1);
  g.gust_pulse(false);
  apply_sim_control(g, sim_, policy_);
  for (int k = 0; k < 10; ++k) sim_.step_frame();
  EXPECT_NEAR(sim_.truth().true_airspeed_mps, std::hypot(8.0, 3.0), 0.1);  // the ramp is up and holds
  msg::SimControl t = request(msg::SIM_COMMAND_SET_TURBULENCE);
  t.turbulence_level(msg::TURBULENCE_MODERATE);
  t.turbulence_seed(4);
  EXPECT_EQ(apply_sim_control(t, sim_, policy_).message, "turbulence moderate, seed 4");
  sim_.step_frame();
  EXPECT_GT(sim_.turbulent_air().wind_ned_mps.norm(), 0.0);
  t.turbulence_level(msg::TURBULENCE_NONE);
  EXPECT_EQ(apply_sim_control(t, sim_, policy_).message, "turbulence off");
  sim_.step_frame();
  EXPECT_EQ(sim_.turbulent_air().wind_ned_mps.norm(), 0.0);
  // Refused, and nothing changed.
  w.wind_speed_mps(-1.0);
  EXPECT_THROW(apply_sim_control(w, sim_, policy_), std::invalid_argument);
  w.wind_speed_mps(std::numeric_limits<double>::quiet_NaN());
  EXPECT_THROW(apply_sim_control(w, sim_, policy_), std::invalid_argument);
  g.gust_rise_s(0.0);
  EXPECT_THROW(apply_sim_control(g, sim_, policy_), std::invalid_argument);
  t.turbulence_level(static_cast<msg::TurbulenceLevel>(9));
  EXPECT_THROW(apply_sim_control(t, sim_, policy_), std::invalid_argument);
  sim_.step_frame();
  EXPECT_NEAR(sim_.truth().true_airspeed_mps, std::hypot(8.0, 3.0), 0.1);
  msg::SimControl r = request(msg::SIM_COMMAND_RESET);
  r.reset_trim_airspeed_mps(-1.0);  // the scenario's initial condition, and its air
  apply_sim_control(r, sim_, policy_);
  sim_.step_frame();
  EXPECT_LT(sim_.truth().true_airspeed_mps, 0.05);
}

}  // namespace
}  // namespace evtol
