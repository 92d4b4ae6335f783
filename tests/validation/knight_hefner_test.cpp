// A hover rotor with measured thrust and torque: Knight & Hefner's untwisted NACA 0015
// model rotor (NACA TN 626, 1937, Tables I-IV; 2 to 5 blades, about 960 rpm),
// tests/validation/data/knight_hefner_1937 (README: the transcription, the report's
// 1/2 rho convention, halved here to CT = T / (rho A (Omega R)^2)).
//
// At each measured thrust the model's collective is found (secant), and its power and
// figure of merit are compared with the measured ones there: the comparison a hover
// performance claim needs (power at a thrust). The thrust at a given blade angle is
// stated too (it carries the unknown coning and the blade-angle setting).
//
// Section: the report's own measured NACA 0015 polar (config/airfoils/naca0015_kh1937,
// Re 242,000, drag Re-scaled inboard). Result: over the working range (blade angle
// >= 6 deg, CT/sigma 0.04-0.1) power within 7.5 %, FM 8.1 %, CT at the blade angle
// 8.6 %; at 4-5 deg, where the torque
// is mostly the zero-lift profile torque, up to 14 %. With XFOIL's NACA 0015 instead
// (config/airfoils/naca0015) the power is 10-16 % low: XFOIL's lift at 4-8 deg is
// 20-40 % above the measured section's (a laminar-bubble effect at Re 2e5).

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim_core/components/rotor_steady.h"
#include "sim_core/config/rotor_config.h"
#include "sim_core/environment/atmosphere.h"
#include "sim_core/math/units.h"
#include "support/data_file.h"

namespace evtol {
namespace {

struct HefnerRow {
  int blades;
  double theta_deg, ct, cq;  // modern convention
};

std::vector<HefnerRow> measured() {
  std::ifstream in(test::source_path("tests/validation/data/knight_hefner_1937/kh_tn626_rotor_CT_CQ.csv"));
  std::vector<HefnerRow> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line[0] == 'b') continue;
    for (char& ch : line) ch = ch == ',' ? ' ' : ch;
    std::istringstream ls(line);
    double b, sigma, theta, ct, cq;
    if (ls >> b >> sigma >> theta >> ct >> cq) rows.push_back({static_cast<int>(b), theta, 0.5 * ct, 0.5 * cq});
  }
  return rows;
}

TEST(KnightHefner, HoverPowerAndFigureOfMeritAtTheMeasuredThrust) {
  const std::vector<HefnerRow> data = measured();
  ASSERT_EQ(data.size(), 35u);
  const AtmosphereSample a = isa(0.0);
  const double omega = rpm_to_radps(960.0);
  double worst_power = 0.0, worst_fm = 0.0, worst_ct = 0.0, worst_power_low = 0.0;
  std::printf("  b  theta  CT data   CT model   CP data    CP model (at CT data)  FM data  FM model\n");
  for (int b = 2; b <= 5; ++b) {
    RotorParams p = load_rotor_file(test::source_path("config/rotors/knight_hefner.yaml"));
    p.blades = b;
    const Rotor rotor(p);
    const double A = p.disc_area_m2(), vt = omega * p.radius_m;
    const double scale = a.density_kgpm3 * A * vt * vt;
    for (const HefnerRow& r : data) {
      if (r.blades != b || r.theta_deg < 4.0) continue;  // below 4 deg CT is too small to compare
      SteadyCondition c{omega, deg_to_rad(r.theta_deg), Vec3::Zero(), a.density_kgpm3, a.speed_of_sound_mps,
                        a.dynamic_viscosity_pas};
      const SteadyResult at_theta = solve_steady(rotor, c, 4);
      ASSERT_TRUE(at_theta.converged);
      double coll = 0.0;
      const SteadyResult at_ct = trim_thrust(rotor, c, r.ct * scale, &coll, 4);
      const double cp = at_ct.mean.cp;
      const double fm_data = std::pow(r.ct, 1.5) / std::sqrt(2.0) / r.cq;
      const double fm_model = std::pow(r.ct, 1.5) / std::sqrt(2.0) / cp;
      std::printf("  %d  %4.0f   %.5f   %.5f    %.6f   %.6f               %.3f    %.3f\n", b, r.theta_deg, r.ct,
                  at_theta.mean.ct, r.cq, cp, fm_data, fm_model);
      if (r.theta_deg < 6.0) {
        worst_power_low = std::max(worst_power_low, std::abs(cp / r.cq - 1.0));
        continue;
      }
      worst_power = std::max(worst_power, std::abs(cp / r.cq - 1.0));
      worst_fm = std::max(worst_fm, std::abs(fm_model / fm_data - 1.0));
      worst_ct = std::max(worst_ct, std::abs(at_theta.mean.ct / r.ct - 1.0));
    }
  }
  std::printf("  worst at >= 6 deg: power at the measured thrust %.1f %%, FM %.1f %%, CT at the blade angle %.1f %%;"
              " power at 4-5 deg %.1f %%\n",
              100.0 * worst_power, 100.0 * worst_fm, 100.0 * worst_ct, 100.0 * worst_power_low);
  // The criterion: FM and power within 10 % over the working range.
  EXPECT_LT(worst_power, 0.10);
  EXPECT_LT(worst_fm, 0.10);
  EXPECT_LT(worst_ct, 0.10);
  EXPECT_LT(worst_power_low, 0.16);
}

}  // namespace
}  // namespace evtol
