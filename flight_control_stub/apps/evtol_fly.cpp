// evtol_fly: the stub flies a mission against the simulation in one process, without
// DDS (the same libraries evtol_sim and evtol_stub use, stepped in lockstep). For
// tuning, batch runs and the comparison plots; the main job flies over DDS.
//
//   evtol_fly --scenario FILE --controller FILE --mission FILE [--state-log CSV]
//             [--controller-log CSV] [--max-s S] [--interference on|off]
//             [--turbulence light|moderate|severe [--turbulence-seed N]]
//             [--pulse-at S --elevator-deg D]
// Exit 0: the mission finished (landed, or its last leg held); 1: aborted, not
// finished in --max-s, or the controller commanded what the aircraft refuses; 2: bad
// input; 4: the physics diverged (the message names the state and its value).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "common/cli.h"
#include "flight_control_stub/controller_log.h"
#include "flight_control_stub/flight_controller.h"
#include "common/config_node.h"
#include "sim_core/math/units.h"
#include "sim_core/sim/divergence_guard.h"
#include "sim_core/sim/state_log.h"

namespace {

constexpr const char* kDescription =
    "The stub flies a mission against the simulation in one process, without DDS (the libraries evtol_sim and "
    "evtol_stub use, stepped in lockstep): for tuning, batch runs and the comparison plots. Prints the mode "
    "changes and any abort.";

constexpr const char* kFooter =
    "Exit codes: 0 the mission finished (landed, or its last leg held); 1 aborted, not finished in --max-s, or "
    "a command the aircraft refuses; 2 bad input; 4 the physics diverged.";

struct Options {
  std::string scenario, controller, mission, state_log, controller_log;
  double max_s = 1200.0;
  std::string interference = "on";
  std::string turbulence;  // empty: the scenario's
  std::uint64_t turbulence_seed = 1;
  double pulse_at_s = -1.0, elevator_deg = 0.0;
};

std::FILE* open_csv(const std::string& path) {
  if (path.empty()) return nullptr;
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = evtol::cli;
  Options o;
  cli::App app("evtol_fly", kDescription, kFooter);
  app.add_option("--scenario", o.scenario, "the scenario (config/scenarios/*.yaml)")->required()->type_name("FILE");
  app.add_option("--controller", o.controller, "controller config (config/controllers/*.yaml)")
      ->required()
      ->type_name("FILE");
  app.add_option("--mission", o.mission, "mission (config/missions/*.yaml)")->required()->type_name("FILE");
  app.add_option("--state-log", o.state_log, "write the state of every frame to this CSV file")->type_name("CSV");
  app.add_option("--controller-log", o.controller_log, "write the controller log to this CSV file")
      ->type_name("CSV");
  app.add_option("--max-s", o.max_s, "sim time in seconds after which an unfinished mission fails (default 1200)")
      ->transform(cli::non_negative())
      ->type_name("S");
  app.add_option("--interference", o.interference, "on (default) or off: every interference class off")
      ->check(cli::one_of({"on", "off"}))
      ->type_name("on|off");
  app.add_turbulence(o.turbulence, o.turbulence_seed);
  app.add_option("--pulse-at", o.pulse_at_s,
                 "paper 5.3: the controller off for 1 s from S seconds of sim time, the controls frozen, and "
                 "the ruddervators --elevator-deg down for the first 0.5 s (default: no pulse)")
      ->transform(cli::non_negative())
      ->type_name("S");
  app.add_option("--elevator-deg", o.elevator_deg, "the pulse's ruddervator deflection in degrees, + down (default 0)")
      ->transform(cli::number())
      ->type_name("D");
  app.parse_or_exit(argc, argv);
  std::unique_ptr<evtol::Simulation> sim;
  std::unique_ptr<evtol::fcs::FlightController> fc;
  try {
    evtol::Scenario sc = evtol::load_scenario_file(o.scenario);
    sc.interference_off = o.interference == "off";
    if (!o.turbulence.empty()) evtol::set_turbulence(sc, o.turbulence, o.turbulence_seed);
    sim = std::make_unique<evtol::Simulation>(sc);
    fc = std::make_unique<evtol::fcs::FlightController>(evtol::fcs::load_controller_config(o.controller),
                                                        evtol::fcs::load_mission_file(o.mission));
  } catch (const std::exception& e) {
    std::cerr << "evtol_fly: " << e.what() << "\n";
    return 2;
  }
  std::FILE* state_log = nullptr;
  std::FILE* ctl_log = nullptr;
  try {
    state_log = open_csv(o.state_log);
    ctl_log = open_csv(o.controller_log);
  } catch (const std::exception& e) {
    std::cerr << "evtol_fly: " << e.what() << "\n";
    return 2;
  }
  if (state_log) evtol::write_state_log_header(state_log, sim->aircraft());
  if (ctl_log) evtol::fcs::write_controller_log_header(ctl_log);

  const double frame_s = static_cast<double>(sim->frame_ns()) * 1e-9;
  const long frames = std::lround(o.max_s / frame_s);
  evtol::fcs::Mode last_mode = evtol::fcs::Mode::kOnGround;
  bool printed_abort = false;
  evtol::AircraftControls frozen;
  int rc = 1;
  for (long k = 0; k < frames; ++k) {
    const evtol::SensorFrame& s = sim->sensors();
    const double t = static_cast<double>(sim->time_ns()) * 1e-9;
    const evtol::fcs::ControllerOutput& out = fc->step(s);
    evtol::AircraftControls u = out.controls;
    if (!out.armed) std::fill(u.rotor_speed_radps.begin(), u.rotor_speed_radps.end(), 0.0);
    // Paper 5.3: the flight control system disconnected for 1 s, controls frozen, the
    // elevators (every ruddervator) D deg down for the first half.
    if (o.pulse_at_s >= 0.0 && t >= o.pulse_at_s && t < o.pulse_at_s + 1.0) {
      if (frozen.rotor_speed_radps.empty()) frozen = sim->controls();
      u = frozen;
      if (t < o.pulse_at_s + 0.5) {
        for (std::size_t i = 0; i < fc->config().surface_names.size(); ++i) {
          if (fc->config().surface_names[i].find("ruddervator") != std::string::npos) {
            u.deflection_rad[i] += evtol::deg_to_rad(o.elevator_deg);
          }
        }
      }
    }
    try {
      sim->set_controls(u);
    } catch (const std::invalid_argument& e) {
      std::printf("t %7.1f s  the controller's command is refused: %s\n", t, e.what());
      rc = 1;
      break;
    }
    if (ctl_log) evtol::fcs::write_controller_log_row(ctl_log, sim->frame(), *fc);
    try {
      sim->step_frame();
    } catch (const evtol::DivergenceError& e) {
      std::printf("t %7.1f s  %s\n", t, e.what());
      rc = 4;
      break;
    }
    if (state_log) evtol::write_state_log_row(state_log, *sim, u);
    if (out.mode != last_mode) {
      const evtol::VehicleTruth& tr = sim->truth();
      std::printf("t %7.1f s  %-15s  leg %d  height %6.1f m  airspeed %5.1f m/s  pitch %5.1f deg  tilt %4.1f deg\n", t,
                  evtol::fcs::to_string(out.mode), fc->telemetry().leg, -tr.pos_ned_m.z(), tr.true_airspeed_mps,
                  evtol::rad_to_deg(tr.euler.pitch_rad), evtol::rad_to_deg(fc->telemetry().tilt_cmd_rad));
      last_mode = out.mode;
    }
    if (fc->telemetry().abort_reason && !printed_abort) {
      std::printf("t %7.1f s  ABORT: %s\n", t, fc->telemetry().abort_reason->c_str());
      printed_abort = true;
    }
    if (fc->telemetry().finished) {
      rc = fc->telemetry().abort_reason ? 1 : 0;
      std::printf("t %7.1f s  mission finished\n", t);
      break;
    }
  }
  if (state_log) std::fclose(state_log);
  if (ctl_log) std::fclose(ctl_log);
  return rc;
}
