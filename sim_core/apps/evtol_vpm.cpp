// evtol_vpm: the vortex-particle wake tool (paper 3.1, 4.4; sim_core/vpm). Runs the
// cases of a run file (sim_core/vpm/vpm_config.h) one after the other and writes
//   OUT/summary.csv          one row per case: rotor loads of the VPM run and of the
//                            real-time blade-element model at the same collective
//   OUT/points_K.csv         averaged induced velocity at the control points (case K)
//   OUT/plane_K.csv          averaged induced velocity on the hub x-z plane (if asked)
//   OUT/particles_K.csv      the particle field at the end
//   OUT/reference.yaml       the control-point velocities of every case in the format
//                            evtol_fit_correction reads (if control points are given)
//   OUT/wake_K.png           wake geometry and velocity contours (--png)
//
//   evtol_vpm --config RUN.yaml --out DIR [--case K] [--threads N] [--png]
//
// Exit codes: 0 done, 1 bad input (the message names file and key), 2 bad arguments.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

#include "common/cli.h"
#include "common/program_info.h"
#include "sim_core/components/rotor_steady.h"
#include "sim_core/apps/plot_python.h"
#include "common/config_node.h"
#include "sim_core/interference/interference.h"
#include "sim_core/math/units.h"
#include "sim_core/vpm/vpm_config.h"

namespace {

using evtol::Vec3;
namespace vpm = evtol::vpm;

constexpr const char* kDescription =
    "The vortex-particle wake tool (paper 3.1, 4.4): runs the cases of a run file one after the other and writes "
    "into OUT summary.csv (one row per case: the rotor loads of the VPM run and of the real-time blade-element "
    "model at the same collective), points_K.csv, plane_K.csv, particles_K.csv, reference.yaml (for "
    "evtol_fit_correction) and, with --png, wake_K.png.";

constexpr const char* kFooter = "Exit codes: 0 done, 1 bad input (the message names file and key), 2 bad arguments.";

void write_points(const std::string& path, const std::vector<Vec3>& pts, const std::vector<Vec3>& vel,
                  std::size_t from) {
  std::ofstream f(path);
  f << "x_hub_m,y_hub_m,z_hub_m,u_hub_mps,v_hub_mps,w_hub_mps\n" << std::setprecision(10);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3& u = vel[from + i];
    f << pts[i].x() << ',' << pts[i].y() << ',' << pts[i].z() << ',' << u.x() << ',' << u.y() << ',' << u.z() << '\n';
  }
  if (!f) throw std::runtime_error(path + ": error writing");
}

void write_particles(const std::string& path, const vpm::ParticleField& f) {
  std::ofstream o(path);
  o << "x_hub_m,y_hub_m,z_hub_m,alpha_x_m3ps,alpha_y_m3ps,alpha_z_m3ps,sigma_m\n" << std::setprecision(10);
  for (std::size_t i = 0; i < f.size(); ++i) {
    o << f.x[i] << ',' << f.y[i] << ',' << f.z[i] << ',' << f.ax[i] << ',' << f.ay[i] << ',' << f.az[i] << ','
      << f.sigma[i] << '\n';
  }
  if (!o) throw std::runtime_error(path + ": error writing");
}

std::string vec(const Vec3& v) {
  std::ostringstream s;
  s << std::setprecision(17) << '[' << v.x() << ", " << v.y() << ", " << v.z() << ']';
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = evtol::cli;
  std::string config, out;
  int only_case = -1, threads = 0;
  bool png = false;
  cli::App app("evtol_vpm", kDescription, kFooter);
  app.add_option("--config", config, "the run file (config/vpm/*.yaml; sim_core/vpm/vpm_config.h)")
      ->required()
      ->type_name("RUN.yaml");
  app.add_option("--out", out, "the folder to write into (made if missing)")->required()->type_name("DIR");
  app.add_option("--case", only_case, "run case K alone, counting from 0 (default: every case)")
      ->transform(cli::integer(0))
      ->type_name("K");
  app.add_option("--threads", threads, "OpenMP threads (default 0: OpenMP's choice)")
      ->transform(cli::integer(0))
      ->type_name("N");
  app.add_flag("--png", png, "also plot the wake of each case (needs python3 with matplotlib and a plane: map)");
  app.parse_or_exit(argc, argv);
  try {
    vpm::VpmRun run = vpm::load_vpm_run(config);
    if (only_case >= static_cast<int>(run.cases.size())) {
      std::cerr << "evtol_vpm: --case " << only_case << ": " << config << " has " << run.cases.size() << " cases\n";
      return 2;
    }
    if (png && !run.plane) throw evtol::ConfigError(config + ": --png needs a plane: map in vpm_run");
    run.numerics.threads = threads;
    std::filesystem::create_directories(out);
    const evtol::Rotor rotor(run.rotor);
    const double R = run.rotor.radius_m;
    std::ofstream summary(out + "/summary.csv");
    summary << "case,tilt_deg,mu,alpha_s_deg,omega_radps,collective_deg,thrust_N,torque_Nm,power_W,CT,CP,"
               "disc_induced_mps,bemt_thrust_N,bemt_power_W,bemt_induced_mps,particles,steps\n"
            << std::setprecision(8);
    std::ostringstream ref;
    ref << std::setprecision(17);
    if (run.control_points) {
      const auto& cp = *run.control_points;
      ref << "# Written by evtol_vpm from " << config << "\nslipstream_reference:\n  rotor: " << run.rotor_label
          << "\n  source: \"evtol_vpm --config " << config << "\"\n  radius_m: " << R << "\n  wing: {chord_m: "
          << cp.chord_m << ", chord_hub: " << vec(cp.chord_hub) << ", lift_hub: " << vec(cp.lift_hub)
          << "}\n  cases:\n";
    }
    for (std::size_t k = 0; k < run.cases.size(); ++k) {
      if (only_case >= 0 && static_cast<std::size_t>(only_case) != k) continue;
      const vpm::VpmCase& c = run.cases[k];
      const Vec3 vel_air = c.vel_air_hub_mps(R);
      evtol::SteadyCondition sc;
      sc.omega_radps = c.omega_radps;
      sc.vel_hub_mps = -vel_air;
      sc.density_kgpm3 = run.density_kgpm3;
      sc.speed_of_sound_mps = run.speed_of_sound_mps;
      double collective = 0.0;
      evtol::SteadyResult bemt;
      if (c.thrust_n) {
        bemt = evtol::trim_thrust(rotor, sc, *c.thrust_n, &collective);
      } else {
        collective = *c.collective_rad;
        sc.collective_rad = collective;
        bemt = evtol::solve_steady(rotor, sc);
      }
      if (!bemt.converged) {
        throw std::runtime_error("case " + std::to_string(k) + ": the blade-element model found no steady state");
      }
      vpm::VpmCondition cond;
      cond.omega_radps = c.omega_radps;
      cond.collective_rad = collective;
      cond.vel_hub_mps = -vel_air;
      cond.density_kgpm3 = run.density_kgpm3;
      cond.speed_of_sound_mps = run.speed_of_sound_mps;
      vpm::VpmRotor sim(run.rotor, run.numerics, cond);
      std::vector<Vec3> probes;
      if (run.control_points) probes = run.control_points->points_hub_m;
      const std::size_t n_cp = probes.size();
      std::vector<Vec3> plane;
      if (run.plane) plane = run.plane->points(R);
      probes.insert(probes.end(), plane.begin(), plane.end());
      sim.set_probes(probes);
      std::fprintf(stderr, "evtol_vpm: case %zu: mu %.3f alpha_s %.1f deg, collective %.2f deg, %d steps\n", k, c.mu,
                   evtol::rad_to_deg(c.alpha_s_rad), evtol::rad_to_deg(collective), sim.steps_total());
      const auto t0 = std::chrono::steady_clock::now();
      int last_tenth = 0;
      const vpm::VpmResult r = sim.run([&](int s, int n) {
        const int tenth = 10 * s / n;
        if (tenth > last_tenth) {
          last_tenth = tenth;
          std::fprintf(stderr, "  %3d %%  %zu particles\n", 10 * tenth, sim.particles().size());
        }
      });
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "  thrust %.1f N (blade-element model %.1f N), power %.1f kW, %.3g interactions in %.1f s\n",
                   r.thrust_n, bemt.mean.thrust_n, r.power_w / 1e3, r.interactions, wall);
      const double bemt_induced = rotor.induced_velocity_mps({0.0, bemt.inflow}, c.omega_radps, 0.0, 0.0);
      summary << k << ',' << evtol::rad_to_deg(c.tilt_rad) << ',' << c.mu << ',' << evtol::rad_to_deg(c.alpha_s_rad)
              << ',' << c.omega_radps << ',' << evtol::rad_to_deg(collective) << ',' << r.thrust_n << ','
              << r.torque_nm << ',' << r.power_w << ',' << r.ct << ',' << r.cp << ',' << r.disc_induced_mps << ','
              << bemt.mean.thrust_n << ',' << bemt.mean.power_w << ',' << bemt_induced << ',' << r.particles << ','
              << r.steps << '\n';
      const std::string tag = std::to_string(k);
      write_particles(out + "/particles_" + tag + ".csv", sim.particles());
      if (n_cp > 0) {
        write_points(out + "/points_" + tag + ".csv", run.control_points->points_hub_m, r.probe_induced_mps, 0);
        ref << "    - tilt_deg: " << evtol::rad_to_deg(c.tilt_rad) << "\n      mu: " << c.mu
            << "\n      alpha_s_deg: " << evtol::rad_to_deg(c.alpha_s_rad) << "\n      vel_air_hub_mps: " << vec(vel_air)
            << "\n      induced_mps: " << std::max(0.0, r.disc_induced_mps) << "\n      torque_nm: " << r.torque_nm
            << "\n      density_kgpm3: " << run.density_kgpm3 << "\n      points_hub_m: [";
        for (std::size_t i = 0; i < n_cp; ++i) ref << (i ? ", " : "") << vec(run.control_points->points_hub_m[i]);
        ref << "]\n      velocity_hub_mps: [";
        for (std::size_t i = 0; i < n_cp; ++i) ref << (i ? ", " : "") << vec(r.probe_induced_mps[i]);
        ref << "]\n";
      }
      if (!plane.empty()) {
        const std::string plane_csv = out + "/plane_" + tag + ".csv";
        write_points(plane_csv, plane, r.probe_induced_mps, n_cp);
        if (png) {
          const std::string script = (evtol::program::data_dir() / "tools/plots/plot_vpm.py").string();
          std::ostringstream cmd;
          cmd << evtol::app::plot_python() << ' ' << evtol::app::shell_quote(script) << ' '
              << evtol::app::shell_quote(out + "/particles_" + tag + ".csv") << ' '
              << evtol::app::shell_quote(plane_csv) << ' ' << evtol::app::shell_quote(out + "/wake_" + tag + ".png")
              << " --radius " << R << " --free-stream " << vel_air.x() << ' ' << vel_air.z() << " --title "
              << evtol::app::shell_quote(run.rotor_label + ": mu " + std::to_string(c.mu).substr(0, 5) +
                                         ", alpha_s " + std::to_string(evtol::rad_to_deg(c.alpha_s_rad)).substr(0, 6) +
                                         " deg");
          const int rc = std::system(cmd.str().c_str());
          if (rc != 0) throw std::runtime_error(script + " failed (status " + std::to_string(rc) + ")");
        }
      }
    }
    if (!summary) throw std::runtime_error(out + "/summary.csv: error writing");
    if (run.control_points) {
      std::ofstream f(out + "/reference.yaml");
      f << ref.str();
      if (!f) throw std::runtime_error(out + "/reference.yaml: error writing");
    }
    std::fprintf(stderr, "evtol_vpm: wrote %s\n", out.c_str());
  } catch (const std::exception& e) {
    std::cerr << "evtol_vpm: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
