#pragma once
// In-process flights (no DDS): the flight-control library against the Simulation, one
// controller cycle per 20 ms frame, the rotors stopped while disarmed (as evtol_fly).

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "flight_control_stub/flight_controller.h"
#include "flight_control_stub/mission.h"
#include "sim_core/sim/simulation.h"
#include "support/data_file.h"

namespace evtol::fcs::test_support {

struct InProcess {
  Simulation sim;
  FlightController fc;
  InProcess(const std::string& scenario, ControllerConfig c, const std::string& mission)
      : sim(load_scenario_file(test::source_path(scenario))), fc(std::move(c), load_mission_file(test::source_path(mission))) {}
  InProcess(const std::string& scenario, ControllerConfig c, Mission mission)
      : sim(load_scenario_file(test::source_path(scenario))), fc(std::move(c), std::move(mission)) {}
  InProcess(const Scenario& scenario, ControllerConfig c, const std::string& mission)
      : sim(scenario), fc(std::move(c), load_mission_file(test::source_path(mission))) {}
  // One frame; `each` (if given) sees the simulation after it.
  void frame() {
    const ControllerOutput& out = fc.step(sim.sensors());
    AircraftControls u = out.controls;
    if (!out.armed) std::fill(u.rotor_speed_radps.begin(), u.rotor_speed_radps.end(), 0.0);
    sim.set_controls(u);
    sim.step_frame();
  }
  void run(double seconds) {
    const long n = std::lround(seconds / 0.02);
    for (long k = 0; k < n; ++k) frame();
  }
};

}  // namespace evtol::fcs::test_support
