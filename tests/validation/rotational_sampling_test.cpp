// Rotationally sampled turbulence at the paper's rotors (environment/turbulence_field.h):
// each blade sweeps through eddies smaller than the disc and meets them once a turn, so a
// blade's load fluctuates at 1P, 2P, ... (Connell 1982; Burton et al., Wind Energy Handbook,
// sec. 5.7) and the rotor's thrust, the sum over its N blades, at N P. A model that gives
// the disc one wind, or one linear wind field over the airframe (8785C's point model with
// its gradients), has no such content: a linear field loads each blade at 1P only, and the
// N blades' 1P loads cancel in the thrust. The hover of the paper aircraft (5 blades,
// 100 rad/s: 5P = 79.6 Hz, below the 100 Hz Nyquist frequency of the 5 ms step) in moderate
// von Karman turbulence blowing past at 5 m/s, controls held, for 10 s: the thrust's power
// around 5P stands above its neighbourhood in the field and not with the point model; and
// between 0.5 and 5 Hz the field's thrust varies far less than the point model's, for the
// same w at the centre of gravity: the disc averages the eddies smaller than itself.

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unsupported/Eigen/FFT>

#include "sim_core/sim/scenario.h"
#include "sim_core/sim/simulation.h"
#include "support/scenario_variant.h"

namespace evtol {
namespace {

// Welch's estimate (Hann windows of n samples, half overlapping), one-sided, per Hz.
std::vector<double> welch_psd(const std::vector<double>& x, int n, double fs) {
  Eigen::FFT<double> fft;
  std::vector<double> psd(static_cast<std::size_t>(n / 2 + 1), 0.0), seg(static_cast<std::size_t>(n));
  std::vector<std::complex<double>> spec;
  double mean = 0.0;
  for (double v : x) mean += v / static_cast<double>(x.size());
  double wsum = 0.0;
  for (int i = 0; i < n; ++i) wsum += std::pow(0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * i / n), 2.0);
  int count = 0;
  for (std::size_t start = 0; start + static_cast<std::size_t>(n) <= x.size(); start += static_cast<std::size_t>(n / 2)) {
    for (int i = 0; i < n; ++i) {
      seg[static_cast<std::size_t>(i)] = (x[start + static_cast<std::size_t>(i)] - mean) *
                                         (0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * i / n));
    }
    fft.fwd(spec, seg);
    for (int k = 0; k <= n / 2; ++k) psd[static_cast<std::size_t>(k)] += std::norm(spec[static_cast<std::size_t>(k)]) * 2.0 / (fs * wsum);
    ++count;
  }
  for (double& p : psd) p /= count;
  return psd;
}

struct Thrust {
  std::vector<double> n;
  double speed_radps = 0.0;
  Vec3 wind_rms_mps = Vec3::Zero();  // the turbulence at the centre of gravity
  std::vector<double> w_cg_mps;      // its vertical component
};

Thrust fly(const std::string& turbulence) {
  const Scenario sc = load_scenario_file(
      test::scenario_variant("paper_hover.yaml", "wind_ned_mps: [0, 0, 0]", "wind_ned_mps: [5, 0, 0]\n  " + turbulence));
  Simulation sim(sc);
  Thrust t;
  for (int k = 0; k < 2000; ++k) {  // 10 s of 5 ms steps
    sim.step();
    t.n.push_back(sim.truth().rotor_thrust_n[0]);
    t.speed_radps += sim.truth().rotor_speed_radps[0] / 2000.0;
    t.wind_rms_mps += sim.turbulent_air().wind_ned_mps.cwiseAbs2() / 2000.0;
    t.w_cg_mps.push_back(sim.turbulent_air().wind_ned_mps.z());
  }
  t.wind_rms_mps = t.wind_rms_mps.cwiseSqrt();
  return t;
}

TEST(RotationalSampling, TheRotorsThrustCarriesTheBladePassageOfTheEddies) {
  const std::string point = "turbulence: {model: von_karman, level: moderate, seed: 1}";
  const std::string field =
      "turbulence: {model: von_karman, level: moderate, seed: 1,"
      " field: {reference_height_m: 100, spacing_m: 0.5, cells: [512, 64, 64], line_cells: 65536}}";
  const double fs = 200.0;
  const int n = 256;  // 0.78 Hz bins
  struct Row {
    const char* name;
    double peak, around, low, w_low;
  };
  std::vector<Row> rows;
  double blade_passage_hz = 0.0;
  for (const auto& [name, block] : {std::pair{"point model", point}, std::pair{"frozen field", field}}) {
    const Thrust t = fly(block);
    std::printf("  %s: turbulence at the centre of gravity, rms N %.2f E %.2f D %.2f m/s\n", name, t.wind_rms_mps.x(),
                t.wind_rms_mps.y(), t.wind_rms_mps.z());
    blade_passage_hz = 5.0 * t.speed_radps / (2.0 * std::numbers::pi);
    const std::vector<double> psd = welch_psd(t.n, n, fs), psd_w = welch_psd(t.w_cg_mps, n, fs);
    auto band = [&](double f0, double f1, const std::vector<double>& of) {  // mean PSD over [f0, f1] Hz
      double s = 0.0;
      int c = 0;
      for (int k = 0; k <= n / 2; ++k) {
        const double f = k * fs / n;
        if (f >= f0 && f <= f1) s += of[static_cast<std::size_t>(k)], ++c;
      }
      return s / c;
    };
    rows.push_back({name, band(blade_passage_hz - 2.0, blade_passage_hz + 2.0, psd),
                    0.5 * (band(blade_passage_hz - 16.0, blade_passage_hz - 6.0, psd) +
                           band(blade_passage_hz + 6.0, std::min(blade_passage_hz + 16.0, 99.0), psd)),
                    band(0.5, 5.0, psd), band(0.5, 5.0, psd_w)});
  }
  std::printf("  5P = %.1f Hz. Rotor 1's thrust PSD, N^2/Hz: around 5P +-2 Hz | 6-16 Hz either side | 0.5-5 Hz;"
              " the centre of gravity's w, (m/s)^2/Hz, 0.5-5 Hz\n",
              blade_passage_hz);
  for (const Row& r : rows) {
    std::printf("    %-12s %10.3g | %10.3g | %10.3g; %10.3g\n", r.name, r.peak, r.around, r.low, r.w_low);
  }
  const Row& p = rows[0];
  const Row& f = rows[1];
  EXPECT_GT(f.peak, 5.0 * f.around) << "the field's 5P peak";
  EXPECT_GT(f.peak, 4.0 * p.peak) << "the field's 5P against the point model's";
  EXPECT_LT(p.peak, 3.0 * p.around) << "no 5P peak from a linear field";
  // Below 1P the other way round: the centre of gravity meets much the same w in both
  // (0.5-5 Hz, eddies of 1-10 m at 5 m/s), but the field's eddies smaller than the 3 m disc
  // average out over it, where the point model gives the whole disc one w.
  EXPECT_LT(std::max(p.w_low, f.w_low) / std::min(p.w_low, f.w_low), 2.0) << "the same w at the centre of gravity";
  EXPECT_LT(f.low, 0.1 * p.low) << "the disc averages the small eddies";
}

}  // namespace
}  // namespace evtol
