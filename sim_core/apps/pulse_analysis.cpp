#include "sim_core/apps/pulse_analysis.h"

#include "sim_core/apps/plot_python.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "common/program_info.h"
#include "sim_core/aircraft/aircraft_config.h"
#include "sim_core/analysis/trim.h"
#include "sim_core/dynamics/rk4.h"
#include "sim_core/math/units.h"

namespace evtol::app {

PulseAnalysis run_pulse_analysis(const PulseOptions& o) {
  const AircraftParams base = load_aircraft_file(o.aircraft_file);
  struct Classes {
    const char* name;
    bool wing, tail, prop;
  };
  const Classes variants[] = {{"none", false, false, false},
                              {"wing", true, false, false},
                              {"tail", false, true, false},
                              {"propeller", false, false, true},
                              {"all", true, true, true}};
  const double h = 0.005;
  const int steps = static_cast<int>(std::lround(o.duration_s / h));
  const int pulse_steps = static_cast<int>(std::lround(o.pulse_s / h));
  PulseAnalysis out;
  for (int n = 0; n <= steps; ++n) out.t_s.push_back(n * h);
  for (const Classes& v : variants) {
    AircraftParams p = base;
    p.interference.propeller_wing = v.wing;
    p.interference.propeller_tail = v.tail;
    p.interference.propeller_propeller = v.prop;
    const Aircraft a(p);
    TrimRequest r;
    r.airspeed_mps = o.speed_mps;
    r.altitude_m = 100.0;
    r.tilt_rad = o.tilt_deg ? deg_to_rad(*o.tilt_deg) : a.params().scheduled_tilt_rad(o.speed_mps);
    r.rotor_speed_radps = o.tip_speed_mps / a.rotor(0).params().radius_m;
    r.collective_guess_rad = deg_to_rad(o.speed_mps > 40.0 ? 30.0 : 15.0);
    const TrimResult t = trim_level_flight(a, r);
    if (!t.converged) {
      throw std::runtime_error(std::string("variant ") + v.name + ": no trim at " + std::to_string(o.speed_mps) +
                               " m/s (residual " + std::to_string(t.residual_mps2) + " m/s^2)");
    }
    std::vector<std::size_t> elevators;
    std::size_t k = 0;
    for (const auto& s : a.params().surfaces) {
      for (const auto& c : s.controls) {
        if (c.name.find("ruddervator") != std::string::npos || c.name.find("elevator") != std::string::npos) {
          elevators.push_back(k);
        }
        ++k;
      }
    }
    if (elevators.empty()) throw std::runtime_error("the aircraft has no control named *ruddervator* or *elevator*");
    PulseVariant pv;
    pv.name = v.name;
    pv.trim_pitch_deg = rad_to_deg(t.pitch_rad);
    pv.trim_elevator_deg = rad_to_deg(t.elevator_rad);
    AircraftControls c = t.controls;
    StateVector x = t.state;
    auto ws = a.make_workspace();
    AircraftSystem sys{a, c, {}, ws};
    Rk4 rk4(a.state_size());
    const double theta0 = t.pitch_rad;
    for (int n = 0; n <= steps; ++n) {
      const RigidBodyState s = RigidBody::read(a.body_slice().data(x));
      const double dtheta = rad_to_deg(euler_from_quat(s.q_ned_body).pitch_rad - theta0);
      const double q = rad_to_deg(s.omega_body_radps.y());
      pv.pitch_deg.push_back(dtheta);
      pv.q_degps.push_back(q);
      pv.max_pitch_change_deg = std::max(pv.max_pitch_change_deg, std::abs(dtheta));
      pv.max_rate_degps = std::max(pv.max_rate_degps, std::abs(q));
      if (n == steps) break;
      for (std::size_t e : elevators) {
        c.deflection_rad[e] = t.controls.deflection_rad[e] + (n < pulse_steps ? deg_to_rad(o.elevator_deg) : 0.0);
      }
      rk4.step(sys, n * h, h, x);
    }
    out.variants.push_back(std::move(pv));
  }
  return out;
}

void write_pulse_csv(const std::string& path, const PulseAnalysis& a) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "t_s";
  for (const auto& v : a.variants) f << ",pitch_deg_" << v.name << ",q_degps_" << v.name;
  f << "\n";
  f.precision(10);
  for (std::size_t n = 0; n < a.t_s.size(); ++n) {
    f << a.t_s[n];
    for (const auto& v : a.variants) f << "," << v.pitch_deg[n] << "," << v.q_degps[n];
    f << "\n";
  }
}

void plot_pulse_png(const std::string& csv_path, const std::string& png_path, const std::string& title) {
  const std::string cmd = plot_python() + " " + shell_quote((program::data_dir() / "tools/plots/plot_pulse.py").string()) +
                          " " + shell_quote(csv_path) + " " + shell_quote(png_path) + " " + shell_quote(title);
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("tools/plots/plot_pulse.py failed writing " + png_path);
}

}  // namespace evtol::app
