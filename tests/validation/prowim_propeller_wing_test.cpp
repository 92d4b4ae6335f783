// PROWIM with the propellers on (Veldhuis 2005, J = 0.85; the paper's Figs. 10-11):
// the wing lift with the slipstream model (paper 4.1) at the lattice's control points,
// against the measurement (../shared/refdata/prowim/prowim_veldhuis2005.txt). Two
// propellers at 2y/b = +-0.469, 0.2018 m ahead of the leading edge, inboard-up.
// The propeller geometry is PROWIM's (config/rotors/prowim_propeller.yaml), its section
// a stand-in, so its thrust and swirl are indicative (CT = T/(rho n^2 D^4) 0.121 here).
// Reached, nothing tuned:
//   CL props on within 3 % of the measurement at 2-10 deg (-3.0 % at 2 deg, -0.2 % at
//   10); but the lattice's props-off CL is 4-11 % high (prowim_wing_test), so the lift
//   gain from the slipstream is under-predicted: +8 to +12 % against the measured
//   +15 to +21 % (the paper's model: +15 %);
//   spanwise cl at 0 deg: bump +0.139 inboard of the propeller (measured +0.08 to
//   +0.10), dip -0.125 outboard (measured -0.03 to -0.08), both too strong: the
//   co-flow spread (slipstream.h) keeps the swirl in a narrow tube over the chord
//   (with coflow_spread: none +0.064 / -0.056, too weak);
//   at 10 deg inboard-up +8.3 % against outboard-up +7.4 % (paper: +15 % and +11 %).

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

#include "sim_core/components/vortex_lattice.h"
#include "sim_core/config/lifting_surface_config.h"
#include "sim_core/interference/propeller_wing.h"
#include "sim_core/math/units.h"
#include "support/data_file.h"

namespace evtol {
namespace {

constexpr double kV = 49.5, kRho = 1.2;

struct ProwimRig {
  const std::string file = test::source_path("config/wings/prowim.yaml");
  VortexLattice lattice{load_lifting_surfaces_file(file, true)};
  WingPropellers props = *load_wing_propellers(file);  // inboard-up, as in the file
  double thrust_coefficient = 0.0;

  // Wing CL and the spanwise cl per strip (2y/b, cl) at alpha; `inboard_up` picks the
  // rotation sense (false: both units reversed, outboard-up); props=false: off.
  double cl(double alpha_deg, bool props_on, bool inboard_up, std::vector<std::pair<double, double>>* span = nullptr) {
    const double a = deg_to_rad(alpha_deg);
    const Vec3 vel_air = -kV * Vec3(std::cos(a), 0.0, std::sin(a));  // air relative to the wing
    std::vector<Vec3> ext(lattice.panels().size(), Vec3::Zero());
    if (props_on) {
      WingPropellers p = props;
      if (!inboard_up) {
        for (auto& u : p.units) {
          u.direction = u.direction == RotationDirection::kCounterClockwise ? RotationDirection::kClockwise
                                                                            : RotationDirection::kCounterClockwise;
        }
      }
      const PropellerWingField f = propeller_wing_field(lattice, p, vel_air, kRho, 340.0);
      ext = f.velocity_body_mps;
      thrust_coefficient = f.thrust_coefficient;
    }
    auto ws = lattice.make_workspace();
    auto out = lattice.make_output();
    VortexLatticeInput in;
    in.vel_air_body_mps = vel_air;
    in.density_kgpm3 = kRho;
    in.vel_external_body_mps = ext;
    lattice.evaluate(in, ws, out);
    const Vec3 lift_dir(std::sin(a), 0.0, -std::cos(a));
    const double q = 0.5 * kRho * kV * kV;
    if (span) {
      std::map<int, std::pair<double, double>> strips;  // strip -> (y, lift)
      for (std::size_t k = 0; k < lattice.panels().size(); ++k) {
        const VortexPanel& pn = lattice.panels()[k];
        auto& e = strips[pn.strip];
        e.first = pn.control_point.y();
        e.second += out.panel_force_body_n[k].dot(lift_dir) / (q * pn.chord_m * pn.strip_width_m);
      }
      for (const auto& [s, e] : strips) {
        if (e.first > 0.0) span->push_back({e.first / 0.64, e.second});
      }
    }
    return out.force_body_n.dot(lift_dir) / (q * lattice.reference_area_m2(0));
  }
};

TEST(ProwimPropellerWing, LiftWithPropellersOnAgainstTheMeasurement) {
  ProwimRig rig;
  const double on_data[][2] = {{2.0076, 0.16612}, {4.0152, 0.32568}, {6.0227, 0.47650}, {7.9924, 0.62295},
                               {10.0, 0.76940}};
  for (const auto& d : on_data) {
    const double on = rig.cl(d[0], true, true), off = rig.cl(d[0], false, true);
    std::printf("  alpha %5.2f: CL props on %.4f (measured %.4f, %+.1f %%), props off %.4f, gain %+.1f %%\n", d[0],
                on, d[1], 100.0 * (on / d[1] - 1.0), off, 100.0 * (on / off - 1.0));
    EXPECT_GT(on, off) << "the slipstream raises the wing lift";
    EXPECT_NEAR(on / d[1], 1.0, 0.06) << d[0];
  }
  std::printf("  propeller CT (n^2 D^4) %.3f at J %.2f\n", rig.thrust_coefficient, rig.props.advance_ratio);
}

TEST(ProwimPropellerWing, LiftBumpBehindTheUpGoingBladeDipBehindTheDownGoing) {
  // Measured at alpha 0 (inboard-up): cl 0.08-0.10 just inboard of the propeller
  // (2y/b 0.31-0.41), -0.03 to -0.08 just outboard (0.53-0.65).
  ProwimRig rig;
  std::vector<std::pair<double, double>> span;
  rig.cl(0.0, true, true, &span);
  double inboard = -1e9, outboard = 1e9;
  for (const auto& [eta, cl] : span) {
    std::printf("  2y/b %.3f cl %+.4f\n", eta, cl);
    if (eta > 0.30 && eta < 0.43) inboard = std::max(inboard, cl);
    if (eta > 0.50 && eta < 0.66) outboard = std::min(outboard, cl);
  }
  EXPECT_GT(inboard, 0.02);
  EXPECT_LT(outboard, -0.02);
  // And not beyond twice the measured extremes (0.139 / -0.125 here, see the top).
  EXPECT_LT(inboard, 2.0 * 0.10);
  EXPECT_GT(outboard, 2.0 * -0.08);
}

TEST(ProwimPropellerWing, InboardUpRaisesLiftMoreThanOutboardUp) {
  // Paper 4.2: at 10 deg about +15 % (inboard-up) against +11 % (outboard-up).
  ProwimRig rig;
  const double off = rig.cl(10.0, false, true);
  const double in_up = rig.cl(10.0, true, true) / off - 1.0, out_up = rig.cl(10.0, true, false) / off - 1.0;
  std::printf("  10 deg: lift gain inboard-up %+.1f %%, outboard-up %+.1f %%\n", 100.0 * in_up, 100.0 * out_up);
  EXPECT_GT(in_up, out_up);
}

}  // namespace
}  // namespace evtol
