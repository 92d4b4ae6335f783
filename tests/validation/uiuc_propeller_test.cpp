// Three more propellers against the UIUC Propeller Data Site's wind-tunnel data, each at
// two rotor speeds (tests/validation/data/uiuc/*/README.md: the files, copied verbatim,
// and where they came from). The geometry is measured (config/rotors/<prop>.yaml); the
// section is a stand-in (NACA 4412 by XFOIL on a Reynolds grid, config/airfoils), since
// APC publishes none. Nothing is fitted to these data.
//
// Per curve the test states the largest |CT error| over J 0.1-0.7 as a share of the
// curve's CTmax, the same for CP, and the zero-thrust J; and between the two speeds the
// change of CT at mid J (a Reynolds-number effect: the blades see Re 3e4-1.2e5) in the
// model and in the data.

#include <cmath>
#include <cstdio>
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

constexpr double kDiameter_m = 0.254;

struct UiucPoint {
  double j, ct, cp;
};

// One measured curve: the files of one rotor speed (UIUC splits some into a low-J and a
// high-J run at nearly the same rpm; each file is modelled at its own rpm).
struct Curve {
  std::vector<std::pair<std::string, double>> files;  // name, rpm
};

UiucPoint uiuc_model_at(const Rotor& rotor, double rpm, double J) {
  const AtmosphereSample a = isa(0.0);
  const double n = rpm / 60.0;
  SteadyCondition c{rpm_to_radps(rpm), 0.0, Vec3(0.0, 0.0, -J * n * kDiameter_m), a.density_kgpm3,
                    a.speed_of_sound_mps, a.dynamic_viscosity_pas};
  const SteadyResult r = solve_steady(rotor, c, 4);
  EXPECT_TRUE(r.converged) << rpm << " " << J;
  return {J, r.mean.thrust_n / (a.density_kgpm3 * n * n * std::pow(kDiameter_m, 4)),
          r.mean.power_w / (a.density_kgpm3 * n * n * n * std::pow(kDiameter_m, 5))};
}

// CT at J by linear interpolation of points sorted by J (NaN outside).
double ct_at(const std::vector<UiucPoint>& p, double J) {
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (p[i - 1].j <= J && J <= p[i].j) return p[i - 1].ct + (p[i].ct - p[i - 1].ct) * (J - p[i - 1].j) / (p[i].j - p[i - 1].j);
  }
  return NAN;
}

double zero_thrust_j(const std::vector<UiucPoint>& p) {
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (p[i - 1].ct > 0.0 && p[i].ct <= 0.0) return p[i - 1].j + p[i - 1].ct / (p[i - 1].ct - p[i].ct) * (p[i].j - p[i - 1].j);
  }
  return NAN;
}

struct CurveResult {
  double ct_error = 0.0, cp_error = 0.0;  // max |error| / max measured, J 0.1-0.7
  double ct_mid_model = 0.0, ct_mid_data = 0.0;
};

CurveResult compare(const std::string& prop, const Rotor& rotor, const Curve& curve, double j_mid) {
  std::vector<UiucPoint> data, model;
  for (const auto& [file, rpm] : curve.files) {
    const auto rows = test::read_table(test::source_path("tests/validation/data/uiuc/" + prop + "/" + file));
    for (const auto& r : rows) {
      data.push_back({r[0], r[1], r[2]});
      model.push_back(uiuc_model_at(rotor, rpm, r[0]));
    }
  }
  // Sort both by J (the two files of one speed overlap).
  std::vector<std::size_t> idx(data.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return data[a].j < data[b].j; });
  std::vector<UiucPoint> d, m;
  for (auto i : idx) {
    d.push_back(data[i]);
    m.push_back(model[i]);
  }
  double ct_max = 0.0, cp_max = 0.0, dct = 0.0, dcp = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    ct_max = std::max(ct_max, d[i].ct);
    cp_max = std::max(cp_max, d[i].cp);
    if (d[i].j >= 0.1 && d[i].j <= 0.7) {
      dct = std::max(dct, std::abs(m[i].ct - d[i].ct));
      dcp = std::max(dcp, std::abs(m[i].cp - d[i].cp));
    }
  }
  CurveResult out{dct / ct_max, dcp / cp_max, ct_at(m, j_mid), ct_at(d, j_mid)};
  std::printf("  %s %s: CT error %.1f %% of CTmax, CP error %.1f %% of CPmax; zero-thrust J model %.3f, data %.3f\n",
              prop.c_str(), curve.files.front().first.c_str(), 100.0 * out.ct_error, 100.0 * out.cp_error,
              zero_thrust_j(m), zero_thrust_j(d));
  return out;
}

void check_prop(const std::string& prop, const Curve& slow, const Curve& fast, double j_mid, double ct_bound,
                double cp_bound) {
  const Rotor rotor(load_rotor_file(test::source_path("config/rotors/" + prop + ".yaml")));
  const CurveResult a = compare(prop, rotor, slow, j_mid), b = compare(prop, rotor, fast, j_mid);
  std::printf("  %s: CT at J %.2f from the slow to the fast curve: model %+.4f, data %+.4f\n", prop.c_str(), j_mid,
              b.ct_mid_model - a.ct_mid_model, b.ct_mid_data - a.ct_mid_data);
  // Bounds: what the stand-in section reaches (docs/validation.md has the table), as a
  // guard against regressions; none fitted.
  for (const CurveResult& r : {a, b}) {
    EXPECT_LT(r.ct_error, ct_bound) << prop;
    EXPECT_LT(r.cp_error, cp_bound) << prop;
  }
  // The data gain thrust with speed (Reynolds number); so must the model.
  EXPECT_GT(b.ct_mid_data - a.ct_mid_data, 0.0) << prop;
  EXPECT_GT(b.ct_mid_model - a.ct_mid_model, 0.0) << prop;
}

// The Slow Flyer blades are thin (about 6 %) and flexible; the 12 % NACA 4412 stand-in
// loses its camber to laminar separation below Re 8e4 in XFOIL: zero-thrust J 0.49-0.53
// against 0.64-0.66, CT errors 32-41 % of CTmax, CP 59-61 % of CPmax.
TEST(UiucPropeller, ApcSlowFlyer10x4_7AtTwoSpeeds) {
  check_prop("apcsf_10x4.7", {{{"apcsf_10x4.7_kt0836_4014.txt", 4014.0}}},
             {{{"apcsf_10x4.7_rd0839_6023.txt", 6023.0}, {"apcsf_10x4.7_rd0840_6020.txt", 6020.0}}}, 0.35, 0.45,
             0.65);
}

// Same family: zero-thrust J 0.67-0.71 against 0.84-0.87, CT 28-33 %, CP 42-44 %.
TEST(UiucPropeller, ApcSlowFlyer10x7AtTwoSpeeds) {
  check_prop("apcsf_10x7", {{{"apcsf_10x7_kt0830_3999.txt", 3999.0}, {"apcsf_10x7_kt0829_4011.txt", 4011.0}}},
             {{{"apcsf_10x7_kt0833_6006.txt", 6006.0}, {"apcsf_10x7_kt0834_6014.txt", 6014.0}}}, 0.45, 0.36,
             0.50);
}

// Thin Electric: at 6015-6020 rpm CT 10.7 %, CP 9.9 %, zero-thrust J 0.785 against
// 0.832; at 4007 rpm (Re 5e4 at 0.75 R) CT 27 %, CP 18 %: the model's Reynolds-number
// change is larger than the data's (XFOIL's low-Re lift loss).
TEST(UiucPropeller, ApcThinElectric10x7AtTwoSpeeds) {
  check_prop("apce_10x7", {{{"apce_10x7_pg0812_4007.txt", 4007.0}}},
             {{{"apce_10x7_pg0816_6015.txt", 6015.0}, {"apce_10x7_pg0815_6020.txt", 6020.0}}}, 0.45, 0.30,
             0.20);
}

}  // namespace
}  // namespace evtol
