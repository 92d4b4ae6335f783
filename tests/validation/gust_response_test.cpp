// A discrete gust's response of the paper aircraft against its linear model (issue 26,
// item 4). The aircraft in trimmed cruise at 80 m/s (config/scenarios/paper_cruise.yaml),
// controls held, meets a 1-cosine updraft (MIL-F-8785C sec. 3.7.4; FAR 25.341's shape: up
// and back down) of 1 m/s rising over 0.5 s. The nonlinear simulation (per-blade rotors
// with their inflow states, the lattice, RK4 at 5 ms) against the linearised longitudinal
// model about the same trim (sim_core/analysis/modes.h: [u, w, q, theta], quasi-steady
// inflow, Jacobians by central differences). A uniform wind w_g along body z enters the
// aerodynamics as the body velocity -w_g does, and the kinematic terms of the w column
// vanish at a level trim (q0 = 0), so the gust's input column is -A(:, w).
// Compared over the first 4 s (the short period's response; the phugoid is slower):
// pitch rate and the change of w, as the peak and as the RMS difference of the histories
// relative to the peak. Reached: pitch rate peak -0.418 deg/s against -0.453 (-7.5 %), RMS
// difference 3.2 %; w -0.628 against -0.642 m/s (-2.2 %), 1.2 %. The model's quasi-steady
// inflow and the per-blade ripple are what differ.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim_core/analysis/modes.h"
#include "sim_core/analysis/trim.h"
#include "sim_core/sim/scenario.h"
#include "sim_core/sim/simulation.h"
#include "support/scenario_variant.h"

namespace evtol {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(GustResponse, ThePaperAircraftMeetsAGustAsItsLinearModelSays) {
  const double amplitude_mps = 1.0, rise_s = 0.5, start_s = 0.2, span_s = 4.0;
  const std::string gust =
      "wind:\n"
      "    mean: {speed_mps: 0, from_deg: 0, reference_height_m: 10, shear: none}\n"
      "    gusts: [{start_s: 0.2, rise_s: 0.5, amplitude_ned_mps: [0, 0, -1], shape: pulse}]";
  const Scenario still_sc = load_scenario_file(std::string(EVTOL_SOURCE_DIR) + "/config/scenarios/paper_cruise.yaml");
  Simulation still(still_sc);
  Simulation gusty(load_scenario_file(test::scenario_variant("paper_cruise.yaml", "wind_ned_mps: [0, 0, 0]", gust)));

  // The linear model about the simulation's own trim (Simulation::reset_to_trim's request).
  const Aircraft& a = still.aircraft();
  TrimRequest r;
  r.airspeed_mps = still_sc.initial.airspeed_mps;
  r.altitude_m = still_sc.origin.altitude_msl_m + still_sc.initial.altitude_m;
  r.tilt_rad = a.params().scheduled_tilt_rad(r.airspeed_mps);
  r.rotor_speed_radps = still_sc.initial.rotor_speed_radps;
  const TrimResult trim = trim_level_flight(a, r);
  ASSERT_TRUE(trim.converged);
  const LongitudinalModes lin = longitudinal_modes(a, trim);
  const Eigen::Vector4d b_gust = -lin.a.col(1);  // per m/s of wind along body z (down)
  const double theta0 = trim.pitch_rad;
  auto gust_down_mps = [&](double t) {  // the pulse, NED down
    const double s = t - start_s;
    if (s <= 0.0 || s >= 2.0 * rise_s) return 0.0;
    return -amplitude_mps * 0.5 * (1.0 - std::cos(kPi * s / rise_s));
  };
  auto gust_body_z = [&](double t) { return gust_down_mps(t) * std::cos(theta0); };

  const double dt = 0.005;
  const int frames = static_cast<int>(std::lround(span_s / 0.02));
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  std::vector<double> q_sim, q_lin, w_sim, w_lin;
  double t = 0.0;
  for (int k = 0; k < frames; ++k) {
    still.step_frame();
    gusty.step_frame();
    for (int s = 0; s < 4; ++s, t += dt) {  // RK4 on the linear model, the same 5 ms steps
      auto f = [&](const Eigen::Vector4d& y, double tt) { return Eigen::Vector4d(lin.a * y + b_gust * gust_body_z(tt)); };
      const Eigen::Vector4d k1 = f(x, t), k2 = f(x + 0.5 * dt * k1, t + 0.5 * dt), k3 = f(x + 0.5 * dt * k2, t + 0.5 * dt),
                            k4 = f(x + dt * k3, t + dt);
      x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    q_sim.push_back(gusty.truth().omega_body_radps.y() - still.truth().omega_body_radps.y());
    w_sim.push_back(gusty.truth().vel_body_mps.z() - still.truth().vel_body_mps.z());
    q_lin.push_back(x[2]);
    w_lin.push_back(x[1]);
  }
  auto compare = [](const std::vector<double>& sim, const std::vector<double>& model, const char* what, double scale,
                    const char* unit) {
    double peak_sim = 0.0, peak_lin = 0.0, sq = 0.0;
    for (std::size_t i = 0; i < sim.size(); ++i) {
      if (std::abs(sim[i]) > std::abs(peak_sim)) peak_sim = sim[i];
      if (std::abs(model[i]) > std::abs(peak_lin)) peak_lin = model[i];
      sq += (sim[i] - model[i]) * (sim[i] - model[i]);
    }
    const double rms = std::sqrt(sq / static_cast<double>(sim.size())) / std::abs(peak_lin);
    std::printf("  %s: peak %+.3f %s (simulation) vs %+.3f (linear model), %+.1f %%; RMS difference %.1f %% of the peak\n",
                what, peak_sim * scale, unit, peak_lin * scale, 100.0 * (peak_sim / peak_lin - 1.0), 100.0 * rms);
    return std::pair{peak_sim / peak_lin - 1.0, rms};
  };
  const auto [q_peak, q_rms] = compare(q_sim, q_lin, "pitch rate", 180.0 / kPi, "deg/s");
  const auto [w_peak, w_rms] = compare(w_sim, w_lin, "body w", 1.0, "m/s");
  EXPECT_LT(std::abs(q_peak), 0.15);
  EXPECT_LT(q_rms, 0.10);
  EXPECT_LT(std::abs(w_peak), 0.10);
  EXPECT_LT(w_rms, 0.10);
}

}  // namespace
}  // namespace evtol
