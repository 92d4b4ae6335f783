// PROWIM straight wing with the propellers off (Veldhuis 2005), config/wings/prowim.yaml.
// Reached: the lattice's lift slope is 6 % above the measured one (0.0710 vs 0.0668 per
// deg over 0-5.3 deg): potential flow without the viscous loss of section lift slope
// (the NACA 64(2)-015A's XFOIL slope is 6.3/rad at Re 3e6, below 2 pi; the section
// correction is still to come with the lifting-surface issue). CL within 7.5 % up to
// 5.3 deg, 11.5 % high at 9.5 deg.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "sim_core/components/vortex_lattice.h"
#include "sim_core/config/lifting_surface_config.h"
#include "sim_core/math/units.h"
#include "support/data_file.h"

namespace evtol {
namespace {

TEST(ProwimWing, PropsOffLiftCoefficient) {
  const VortexLattice vl(load_lifting_surfaces_file(test::source_path("config/wings/prowim.yaml"), true));
  auto out = vl.make_output();
  auto ws = vl.make_workspace();
  const auto data = test::read_table(test::source_path("tests/validation/data/prowim_props_off_cl.txt"));
  double slope_model = 0.0, slope_data = 0.0;
  for (const auto& row : data) {
    if (row[0] <= 0.0) continue;
    const double a = deg_to_rad(row[0]), V = 50.0;
    VortexLatticeInput in;
    in.vel_air_body_mps = -V * Vec3(std::cos(a), 0.0, std::sin(a));
    in.density_kgpm3 = 1.2;
    vl.evaluate(in, ws, out);
    const double cl = out.force_body_n.dot(Vec3(std::sin(a), 0.0, -std::cos(a))) /
                      (0.5 * 1.2 * V * V * vl.reference_area_m2(0));
    std::printf("  alpha %5.2f: CL model %.4f  measured %.4f  (%+.1f %%)\n", row[0], cl, row[1],
                100.0 * (cl / row[1] - 1.0));
    if (row[0] <= 5.4) {
      EXPECT_NEAR(cl / row[1], 1.0, 0.075) << row[0];
      slope_model = cl / row[0];
      slope_data = row[1] / row[0];
    }
  }
  // Over 0-5.3 deg: model 0.0710 /deg, measured 0.0668 /deg (refdata/formulas.md).
  EXPECT_NEAR(slope_data, 0.0668, 0.001);
  EXPECT_NEAR(slope_model / slope_data, 1.06, 0.02);
}

}  // namespace
}  // namespace evtol
