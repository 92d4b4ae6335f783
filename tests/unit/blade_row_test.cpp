// The vectorised blade row (components/blade_row.h) against the scalar loop it replaces,
// over the states a rotor meets: hover, climb, forward flight to edgewise and reverse flow,
// windmilling, a stopped rotor, external velocities, ground effect, every shipped rotor's
// sections (one and several Reynolds numbers, blended stations), both inflow models and tip
// losses. The two differ by rounding only (fused multiply-adds, the order of the sums, the
// packed tables' interpolation): the bound below is 1e-12 of the load's scale (seen here:
// 1e-16 to 8e-15; a review's 3000 random states per rotor reached 1.6e-13, in hub moments
// much larger than force x R).

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim_core/components/blade_row.h"
#include "sim_core/components/rotor.h"
#include "sim_core/config/airfoil_loader.h"
#include "sim_core/config/rotor_config.h"
#include "support/data_file.h"
#include "support/synthetic_rotor.h"

namespace evtol {
namespace {

struct RowCase {
  std::string what;
  RotorInput in;
  std::vector<double> x;
  std::vector<Vec3> ext;
};

struct Result {
  RotorOutput out;
  std::vector<double> xdot;
};

Result run(const Rotor& rotor, RowCase& c, BladeLoop loop) {
  Rotor r = rotor;
  r.use_blade_loop(loop);
  Result res;
  res.xdot.assign(c.x.size(), 0.0);
  c.in.vel_external_hub_mps = c.ext;
  r.evaluate(c.in, c.x.data(), res.out, res.xdot.data());
  return res;
}

std::vector<RowCase> cases(const Rotor& rotor) {
  const double R = rotor.params().radius_m;
  // A tip speed of about 150 m/s whatever the rotor's size.
  const double omega = 150.0 / R;
  std::vector<RowCase> list;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto make = [&](std::string what, Vec3 v_hub, double collective_deg, double l0, double omega_scale) {
    RowCase c;
    c.what = std::move(what);
    c.in.omega_radps = omega * omega_scale;
    c.in.collective_rad = deg_to_rad(collective_deg);
    c.in.vel_hub_mps = v_hub;
    c.in.omega_hub_radps = Vec3(0.05, -0.08, 0.02);
    c.in.density_kgpm3 = 1.1;
    c.in.speed_of_sound_mps = 335.0;
    c.x.assign(static_cast<std::size_t>(rotor.state_size()), 0.0);
    c.x[0] = 0.37;
    rotor.write_uniform_inflow({l0, 0.01, -0.015}, c.x.data());
    // Annuli and swirl that differ from the mean, as in flight.
    for (int j = 0; j < rotor.annulus_count(); ++j) {
      c.x[static_cast<std::size_t>(rotor.annulus_offset() + j)] = l0 * (1.0 + 0.3 * u(rng));
      c.x[static_cast<std::size_t>(rotor.swirl_offset() + j)] = 0.004 * u(rng);
    }
    return c;
  };
  list.push_back(make("hover", Vec3::Zero(), 8.0, 0.05, 1.0));
  list.push_back(make("climb 10 m/s", Vec3(0.0, 0.0, -10.0), 10.0, 0.08, 1.0));
  list.push_back(make("mu 0.3, shaft -10 deg", Vec3(44.3, 3.0, 7.8), 6.0, 0.03, 1.0));
  list.push_back(make("edgewise mu 0.5 (reverse flow)", Vec3(75.0, 0.0, 0.0), 4.0, 0.01, 1.0));
  list.push_back(make("windmill", Vec3(0.0, 0.0, 25.0), -2.0, -0.02, 1.0));
  list.push_back(make("high alpha, slow", Vec3(5.0, 0.0, 60.0), 40.0, 0.02, 0.2));
  list.push_back(make("stopped", Vec3(20.0, 1.0, 2.0), 5.0, 0.0, 0.0));
  list.push_back(make("still air, stopped", Vec3::Zero(), 5.0, 0.0, 0.0));
  RowCase ext = make("external velocities", Vec3(30.0, 0.0, -5.0), 7.0, 0.04, 1.0);
  for (int i = 0; i < rotor.params().blades * rotor.element_count(); ++i) {
    ext.ext.emplace_back(3.0 * u(rng), 3.0 * u(rng), 8.0 * u(rng));
  }
  list.push_back(ext);
  RowCase ground = make("ground effect", Vec3(0.0, 0.0, 0.5), 8.0, 0.05, 1.0);
  ground.in.ground_inflow_factor = 0.3;
  list.push_back(ground);
  return list;
}

double scale_of(const RotorOutput& o) {
  return std::max({1.0, o.force_hub_n.norm(), std::abs(o.thrust_n)});
}

void expect_rows_agree(const Rotor& rotor, const std::string& name) {
  double worst = 0.0;
  for (RowCase& c : cases(rotor)) {
    const Result s = run(rotor, c, BladeLoop::kScalar);
    const Result v = run(rotor, c, BladeLoop::kAvx2);
    const double scale = scale_of(s.out), mscale = scale * rotor.params().radius_m;
    const double df = (v.out.force_hub_n - s.out.force_hub_n).norm() / scale;
    const double dm = (v.out.moment_hub_nm - s.out.moment_hub_nm).norm() / mscale;
    const double dt = std::abs(v.out.torque_nm - s.out.torque_nm) / mscale;
    const double da = std::abs(v.out.tip_loss_area_fraction - s.out.tip_loss_area_fraction);
    double dx = 0.0, xs = 1e-12;
    for (std::size_t i = 0; i < s.xdot.size(); ++i) {
      dx = std::max(dx, std::abs(v.xdot[i] - s.xdot[i]));
      xs = std::max(xs, std::abs(s.xdot[i]));
    }
    const double err = std::max({df, dm, dt, da, dx / std::max(xs, 1.0)});
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-12) << name << ", " << c.what << ": force " << df << ", moment " << dm << ", torque " << dt
                          << ", area " << da << ", state rates " << dx;
    EXPECT_TRUE(std::isfinite(v.out.thrust_n)) << name << ", " << c.what;
  }
  std::printf("  %-24s largest difference %.2e of the load's scale\n", name.c_str(), worst);
}

TEST(BladeRow, TheVectorisedRowIsTheScalarLoopToRounding) {
  if (!blade_row_avx2_supported()) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  for (const char* file : {"paper_rotor", "atb_like", "gws_5x4.3", "apce_10x7", "apcsf_10x4.7", "apcsf_10x7",
                           "knight_hefner", "prowim_propeller"}) {
    const RotorParams p = load_rotor_file(test::source_path(std::string("config/rotors/") + file + ".yaml"));
    expect_rows_agree(Rotor(p), file);
    RotorParams pp = p;  // the 3-state inflow, where F also scales the lift
    pp.inflow = InflowModel::kPittPeters;
    expect_rows_agree(Rotor(pp), std::string(file) + " (Pitt-Peters)");
    RotorParams nt = p;
    nt.tip_loss = TipLossModel::kNone;
    expect_rows_agree(Rotor(nt), std::string(file) + " (no tip loss)");
  }
}

TEST(BladeRow, ElementCountsThatAreNoMultipleOfFourArePadded) {
  if (!blade_row_avx2_supported()) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  const auto vr7 = load_airfoil(test::source_path("config/airfoils/vr7.yaml"));
  for (int n : {1, 3, 5, 17, 18, 127}) {
    expect_rows_agree(Rotor(test::uniform_rotor(4, 1.5, 0.2, 0.12, n, deg_to_rad(-10.0), vr7)),
                      std::to_string(n) + " elements");
  }
}

// The row takes up to kBladeRowMaxBlades blades a call; more blades take more calls.
TEST(BladeRow, BladeCountsAboveOneCallsAreSplit) {
  if (!blade_row_avx2_supported()) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  const auto vr7 = load_airfoil(test::source_path("config/airfoils/vr7.yaml"));
  for (int b : {1, 2, kBladeRowMaxBlades, kBladeRowMaxBlades + 1, 2 * kBladeRowMaxBlades + 3}) {
    for (const TipLossModel tip : {TipLossModel::kNone, TipLossModel::kPrandtl}) {
      expect_rows_agree(Rotor(test::uniform_rotor(b, 1.5, 0.2, 0.12, 13, deg_to_rad(-10.0), vr7, tip)),
                        std::to_string(b) + " blades" + (tip == TipLossModel::kPrandtl ? ", Prandtl" : ""));
    }
  }
}

TEST(BladeRow, RunsAreBitForBitRepeatable) {
  const Rotor rotor(load_rotor_file(test::source_path("config/rotors/paper_rotor.yaml")));
  for (RowCase& c : cases(rotor)) {
    const Result a = run(rotor, c, rotor.blade_loop());
    const Result b = run(rotor, c, rotor.blade_loop());
    EXPECT_EQ(a.out.force_hub_n, b.out.force_hub_n) << c.what;
    EXPECT_EQ(a.out.moment_hub_nm, b.out.moment_hub_nm) << c.what;
    EXPECT_EQ(a.xdot, b.xdot) << c.what;
  }
}

// A NaN anywhere in what the row reads reaches the loads, as in the scalar loop: the
// divergence guard (sim/divergence_guard.h) must see it.
TEST(BladeRow, ANaNReachesTheLoadsAsInTheScalarLoop) {
  if (!blade_row_avx2_supported()) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  const Rotor rotor(load_rotor_file(test::source_path("config/rotors/paper_rotor.yaml")));
  const std::vector<RowCase> all = cases(rotor);
  const RowCase& ext = all[8];  // the one with external velocities
  ASSERT_FALSE(ext.ext.empty());
  std::vector<RowCase> bad(5, all.front());
  bad[0].in.vel_hub_mps.x() = std::nan("");
  bad[1].in.speed_of_sound_mps = std::nan("");
  bad[2].in.collective_rad = std::nan("");
  bad[3] = ext;
  bad[3].ext[7].z() = std::nan("");  // one element of one blade
  bad[4].x[static_cast<std::size_t>(rotor.annulus_offset() + 5)] = std::nan("");  // one annulus
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const bool scalar_nan = std::isnan(run(rotor, bad[i], BladeLoop::kScalar).out.thrust_n);
    EXPECT_EQ(std::isnan(run(rotor, bad[i], BladeLoop::kAvx2).out.thrust_n), scalar_nan) << i;
    // A NaN angle of attack is the one both loops take to the table's first angle
    // (AirfoilTable::lookup clamps its index): a NaN collective is what the command
    // check refuses (idl/contract/command_limits.cpp: not finite).
    EXPECT_EQ(scalar_nan, i != 2) << i;
  }
}

TEST(BladeRow, AHingedRotorRunsTheScalarLoop) {
  Rotor rotor(load_rotor_file(test::source_path("config/rotors/hinged_example.yaml")));
  EXPECT_EQ(rotor.blade_loop(), BladeLoop::kScalar);
  EXPECT_FALSE(rotor.blade_row_avx2_available());
  EXPECT_THROW(rotor.use_blade_loop(BladeLoop::kAvx2), std::invalid_argument);
}

// Many Mach and Reynolds levels (the row's grid arrays have no fixed size): the rotor runs the
// row, and it agrees with the scalar loop.
TEST(BladeRow, SectionsWithManyLevelsRunTheRow) {
  std::vector<PolarData> polars;
  for (int r = 0; r < 12; ++r) {
    for (int m = 0; m < 40; ++m) {
      PolarData p;
      p.mach = 0.02 * m;
      p.reynolds = 1e5 * (r + 1);
      for (int i = -20; i <= 20; ++i) {
        p.alpha_rad.push_back(deg_to_rad(i));
        p.cl.push_back(0.1 * i * (1.0 + 0.01 * m) + 0.002 * r);
        p.cd.push_back(0.01 + 0.0004 * i * i + 0.003 / (r + 1) + 0.001 * m);
        p.cm.push_back(-0.002 * i - 0.0005 * m);
      }
      polars.push_back(p);
    }
  }
  auto table = std::make_shared<const AirfoilTable>("many levels", polars, PostStallParams{6.0});
  Rotor rotor(test::uniform_rotor(3, 1.0, 0.2, 0.1, 12, 0.0, table));
  if (!blade_row_avx2_supported()) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  EXPECT_EQ(rotor.blade_loop(), BladeLoop::kAvx2);
  expect_rows_agree(rotor, "many levels");
}

}  // namespace
}  // namespace evtol
