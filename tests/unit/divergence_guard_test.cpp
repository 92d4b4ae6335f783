// The divergence guard names the state that is not finite by its layout name and index, and
// the rigid-body bound a runaway crossed, with the value; a flyable state passes.
#include "sim_core/sim/divergence_guard.h"

#include <limits>

#include <gtest/gtest.h>

#include "sim_core/aero/prandtl_tip_loss.h"
#include "sim_core/dynamics/rigid_body.h"

namespace evtol {
namespace {

struct Fixture {
  StateLayout layout;
  StateSlice body = layout.add("body", RigidBody::kStateSize);
  StateSlice inflow = layout.add("outer_front_right.inflow", 3);
  StateVector x = StateVector::Zero(layout.size());
  Fixture() {
    RigidBodyState b;
    b.pos_ned_m = {10.0, -5.0, -120.0};
    b.vel_body_mps = {80.0, 0.0, 2.0};
    b.omega_body_radps = {0.1, 0.0, -0.05};
    RigidBody::write(b, body.data(x));
  }
};

TEST(DivergenceGuard, AFlyableStatePasses) {
  Fixture f;
  EXPECT_EQ(divergence(f.layout, f.body, f.x), "");
}

TEST(DivergenceGuard, ANonFiniteStateIsNamedByItsLayoutNameAndIndex) {
  Fixture f;
  f.x[f.inflow.offset + 1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(divergence(f.layout, f.body, f.x), "state outer_front_right.inflow[1] is nan");
  Fixture g;
  g.x[g.body.offset + 4] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(divergence(g.layout, g.body, g.x), "state body[4] is -inf");
}

TEST(DivergenceGuard, ARunawayRigidBodyIsNamedWithTheBoundItCrossed) {
  Fixture f;
  f.x[f.body.offset + 2] = 3.6e14;  // the d = -3.6e14 m, the other way: below ground
  EXPECT_EQ(divergence(f.layout, f.body, f.x), "height -3.6e+14 m outside -1000..30000 m");
  Fixture g;
  g.x[g.body.offset + 3] = 600.0;
  EXPECT_EQ(divergence(g.layout, g.body, g.x), "speed 600.003 m/s above 500 m/s");
  Fixture h;
  h.x[h.body.offset + 12] = 60.0;
  EXPECT_EQ(divergence(h.layout, h.body, h.x), "body rate 60.0001 rad/s above 50 rad/s");
}

// A NaN once reached the tip-loss table as an index (undefined behaviour; the SIGSEGV).
TEST(DivergenceGuard, TheTipLossFactorOfANanIsOneNotATableIndex) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(PrandtlTipLoss::factor(nan, 1.0), 1.0);
  EXPECT_EQ(PrandtlTipLoss::factor(1.0, nan), 1.0);
  EXPECT_EQ(PrandtlTipLoss::factor(std::numeric_limits<double>::infinity(), 1.0), 1.0);
}

}  // namespace
}  // namespace evtol
