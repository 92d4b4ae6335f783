#include "sim_core/apps/slipstream_analysis.h"

#include "sim_core/apps/plot_python.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "common/program_info.h"
#include "sim_core/aircraft/aircraft_config.h"
#include "sim_core/analysis/trim.h"
#include "sim_core/environment/atmosphere.h"
#include "sim_core/math/units.h"

namespace evtol::app {

namespace {

std::string format(double v, int precision = 4) {
  std::ostringstream os;
  os << std::setprecision(precision) << v;
  return os.str();
}

int find_rotor(const AircraftParams& p, const std::string& spec) {
  for (std::size_t i = 0; i < p.rotors.size(); ++i) {
    if (p.rotors[i].name == spec) return static_cast<int>(i);
  }
  if (!spec.empty() && std::all_of(spec.begin(), spec.end(), [](unsigned char c) { return std::isdigit(c); })) {
    const long n = std::strtol(spec.c_str(), nullptr, 10);
    if (n < static_cast<long>(p.rotors.size())) return static_cast<int>(n);
  }
  std::string names;
  for (std::size_t i = 0; i < p.rotors.size(); ++i) {
    names += (i ? ", " : "") + std::to_string(i) + " " + p.rotors[i].name;
  }
  throw UnknownRotorError("--rotor: aircraft '" + p.name + "' has no rotor '" + spec + "' (its rotors: " + names +
                          ")");
}

// The component of `v` normal to the unit vector `axis`, or of `fallback` where `v` is
// closer to the axis than `fallback` is.
Vec3 lateral_direction(const Vec3& axis, const Vec3& v, const Vec3& fallback) {
  const Vec3& u = std::abs(axis.dot(v)) <= std::abs(axis.dot(fallback)) ? v : fallback;
  return (u - u.dot(axis) * axis).normalized();
}

// Single-quoted for /bin/sh.

}  // namespace

SlipstreamAnalysis run_slipstream_analysis(const SlipstreamAnalysisOptions& o) {
  const Aircraft a(load_aircraft_file(o.aircraft_path));
  const AircraftParams& ap = a.params();
  const int i = find_rotor(ap, o.rotor);
  const auto ui = static_cast<std::size_t>(i);

  TrimRequest req;
  req.airspeed_mps = o.speed_mps;
  req.altitude_m = 100.0;
  req.tilt_rad = o.tilt_deg ? deg_to_rad(*o.tilt_deg) : ap.scheduled_tilt_rad(o.speed_mps);
  req.rotor_speed_radps = o.tip_speed_mps / a.rotor(0).params().radius_m;
  req.collective_guess_rad = deg_to_rad(o.speed_mps <= 40.0 ? 15.0 : 30.0);
  const TrimResult t = trim_level_flight(a, req);
  if (!t.converged) {
    throw std::runtime_error("no trim at " + format(o.speed_mps) + " m/s, tilt " + format(rad_to_deg(req.tilt_rad)) +
                             " deg (residual " + format(t.residual_mps2) + " m/s^2)");
  }

  // The wake the aircraft itself builds from this state (still air).
  const StateVector& x = t.state;
  const RigidBodyState s = RigidBody::read(a.body_slice().data(x));
  const AtmosphereSample air = isa(std::clamp(-s.pos_ned_m.z(), -2000.0, 32000.0));
  const double omega = t.controls.rotor_speed_radps[ui];
  const Rotor& rotor = a.rotor(i);
  Aircraft::Workspace wake_ws = a.make_workspace();
  a.wakes(t.controls, Environment{}, x, wake_ws);
  const Slipstream& wake = wake_ws.slipstreams[ui];
  const SlipstreamInput& in = wake.input();

  // Blade-element thrust of this rotor at the trim, averaged over one blade passage as
  // the trim averages the accelerations (analysis/averaged_dynamics.h).
  double thrust_blade = 0.0;
  {
    Aircraft::Workspace ws = a.make_workspace();
    StateVector xs = x, xd(a.state_size());
    Environment free_flight;
    free_flight.ground_z_ned_m = 1e9;
    constexpr int kSamples = 8;
    const double passage = 2.0 * kPi / rotor.params().blades;
    for (int k = 0; k < kSamples; ++k) {
      for (int n = 0; n < a.rotor_count(); ++n) xs[a.rotor_slice(n).offset] = passage * k / kSamples;
      a.derivative(t.controls, free_flight, xs, xd, ws);
      thrust_blade += ws.rotor_thrust_n[ui] / kSamples;
    }
  }
  const double R = in.radius_m;
  const Vec3 n = in.normal_body.normalized();
  const double thrust_momentum =
      2.0 * air.density_kgpm3 * rotor.params().disc_area_m2() * in.induced_mps *
      (in.vel_air_hub_body_mps + in.induced_mps * n).norm();

  SlipstreamAnalysis out;
  out.radius_m = R;
  out.active = wake.active();
  out.x0_m = wake.active() ? wake.x0_m() : 0.0;
  out.xd_m = wake.active() ? wake.xd_m() : 0.0;
  const std::string& name = ap.rotors[ui].name;
  out.title = ap.name + ", rotor " + name + ", " + format(o.speed_mps) + " m/s, tilt " +
              format(rad_to_deg(req.tilt_rad)) + " deg";

  Table summary;
  summary.notes.push_back("slipstream of rotor " + name + " (index " + std::to_string(i) + ") of " + ap.name +
                          " at its level-flight trim: " + format(o.speed_mps) + " m/s, tilt " +
                          format(rad_to_deg(req.tilt_rad)) + " deg, pitch " + format(rad_to_deg(t.pitch_rad)) +
                          " deg, collective " + format(rad_to_deg(t.collective_rad)) + " deg, ISA 100 m (rho " +
                          format(air.density_kgpm3) + " kg/m^3), tip speed " + format(omega * R) + " m/s, R " +
                          format(R) + " m");
  summary.notes.push_back("v_i = mean induced velocity of the inflow state; thrust_momentum = 2 rho A v_i |V + v_i n| "
                          "(what the wake carries), thrust_blade = blade-element thrust averaged over a blade passage; "
                          "skew = wake axis to disc normal; u_inf = free stream along the wake axis");
  if (!wake.active()) {
    summary.notes.push_back("the wake is inactive (no induced velocity, or no flow through the disc the way the "
                            "rotor pushes): the model adds nothing anywhere");
  }
  const Vec3 axis = wake.active() ? wake.axis_body() : n;
  summary.columns = {"v_i_mps", "thrust_momentum_n", "thrust_blade_n", "x0_m", "xd_m", "skew_deg", "u_inf_mps",
                     "torque_nm"};
  summary.rows.push_back({in.induced_mps, thrust_momentum, thrust_blade, out.x0_m, out.xd_m,
                          rad_to_deg(std::acos(std::clamp(axis.dot(n), -1.0, 1.0))), wake.free_stream_mps(),
                          in.torque_nm});
  out.tables.push_back(summary);

  Table stations;
  stations.notes.push_back("on the wake axis: axial increment along the disc normal at x = 0, x0, x_d, 2 x_d");
  stations.columns = {"x_m", "x_over_R", "axial_mps", "axial_over_v_i"};
  for (double xs : {0.0, out.x0_m, out.xd_m, 2.0 * out.xd_m}) {
    const double u = wake.velocity_body(in.hub_body_m + xs * axis).dot(n);
    stations.rows.push_back({xs, xs / R, u, in.induced_mps > 0.0 ? u / in.induced_mps : 0.0});
  }
  out.tables.push_back(stations);

  const Vec3 lateral = o.plane == SlipstreamAnalysisOptions::Plane::kXz
                           ? lateral_direction(axis, Vec3::UnitZ(), Vec3::UnitX())
                           : lateral_direction(axis, Vec3::UnitY(), Vec3::UnitX());
  // The disc's trace on the plane (a chord through the hub, normal to the projected disc
  // normal): across the wake axis in axial flow, inclined to it in skewed flow.
  const Vec3 n_plane(n.dot(axis), n.dot(lateral), 0.0);
  const Vec3 chord = n_plane.norm() > 1e-9 ? Vec3(-n_plane.y(), n_plane.x(), 0.0).normalized() : Vec3::UnitY();
  out.disc_chord_m = {R * chord.x(), R * chord.y()};
  const int np = o.points;
  out.grid.reserve(static_cast<std::size_t>(np) * static_cast<std::size_t>(np));
  for (int ia = 0; ia < np; ++ia) {
    const double sa = -R + (2.0 * o.extent_r + 1.0) * R * ia / (np - 1);
    for (int il = 0; il < np; ++il) {
      SlipstreamSample p;
      p.s_axis_m = sa;
      p.s_lateral_m = o.extent_r * R * (2.0 * il / (np - 1) - 1.0);
      p.pos_body_m = in.hub_body_m + sa * axis + p.s_lateral_m * lateral;
      p.vel_body_mps = wake.velocity_body(p.pos_body_m);
      p.axial_mps = p.vel_body_mps.dot(n);
      p.swirl_mps = (p.vel_body_mps - p.axial_mps * n).norm();
      double xw, rw;
      wake.wake_coordinates(p.pos_body_m, xw, rw);
      if (!wake.active() || xw < 0.0 || rw > wake.reach_m(xw)) p.zone = "outside";
      else if (xw < wake.x0_m()) p.zone = "contraction";
      else if (xw < wake.xd_m()) p.zone = "zfe";
      else p.zone = "zef";
      out.grid.push_back(p);
    }
  }
  return out;
}

void write_slipstream_csv(const std::string& path, const std::vector<SlipstreamSample>& grid) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot write CSV");
  f << "s_axis_m,s_lateral_m,x_body_m,y_body_m,z_body_m,u_body_mps,v_body_mps,w_body_mps,axial_mps,swirl_mps,zone\n"
    << std::setprecision(10);
  for (const SlipstreamSample& p : grid) {
    f << p.s_axis_m << ',' << p.s_lateral_m << ',' << p.pos_body_m.x() << ',' << p.pos_body_m.y() << ','
      << p.pos_body_m.z() << ',' << p.vel_body_mps.x() << ',' << p.vel_body_mps.y() << ',' << p.vel_body_mps.z()
      << ',' << p.axial_mps << ',' << p.swirl_mps << ',' << p.zone << '\n';
  }
  if (!f) throw std::runtime_error(path + ": error writing CSV");
}

void plot_slipstream_png(const std::string& csv_path, const std::string& png_path, const SlipstreamAnalysis& a) {
  const std::string python = plot_python();
  const std::string script = (program::data_dir() / "tools/plots/plot_slipstream.py").string();
  std::ostringstream cmd;
  cmd << std::setprecision(10) << python << ' ' << shell_quote(script) << ' ' << shell_quote(csv_path) << ' '
      << shell_quote(png_path) << " --title " << shell_quote(a.title) << " --radius " << a.radius_m;
  cmd << " --disc " << -a.disc_chord_m[0] << ' ' << -a.disc_chord_m[1] << ' ' << a.disc_chord_m[0] << ' '
      << a.disc_chord_m[1];
  if (a.active) cmd << " --x0 " << a.x0_m << " --xd " << a.xd_m;
  const int rc = std::system(cmd.str().c_str());
  if (rc != 0) throw std::runtime_error(script + " failed (status " + std::to_string(rc) + ") writing " + png_path);
}

}  // namespace evtol::app
