#include "sim_core/aero/prandtl_tip_loss.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

namespace evtol {
namespace {

TEST(PrandtlTipLoss, TableFollowsTheClosedForm) {
  // F = 2/pi acos(exp(-f)) on a fine grid through the singular start, across the
  // table nodes and up to the cut-off; the same answer for any num / den split.
  double worst = 0.0;
  for (int i = 0; i < 240000; ++i) {  // below the cut-off at f = 12
    const double f = 12.0 * i / 240000.0;
    const double err = std::abs(PrandtlTipLoss::factor(f, 1.0) - PrandtlTipLoss::exact(f));
    worst = std::max(worst, err);
  }
  for (double f = 1e-12; f < 1e-2; f *= 1.7) {
    worst = std::max(worst, std::abs(PrandtlTipLoss::factor(3.0 * f, 3.0) - PrandtlTipLoss::exact(f)));
  }
  std::printf("  worst |F_table - F|: %.2e\n", worst);
  EXPECT_LT(worst, 1e-10);
  EXPECT_EQ(PrandtlTipLoss::factor(0.0, 1.0), 0.0);
  EXPECT_EQ(PrandtlTipLoss::factor(12.0, 1.0), 1.0);
  EXPECT_EQ(PrandtlTipLoss::factor(1e9, 1.0), 1.0);
  // Just below the cut-off F is within 4e-6 of 1, so the cut costs no more.
  EXPECT_NEAR(PrandtlTipLoss::factor(11.9999, 1.0), 1.0, 4e-6);
}

}  // namespace
}  // namespace evtol
