#include "sim_core/components/annular_inflow.h"

#include <algorithm>
#include <cmath>

#include "sim_core/math/units.h"

namespace evtol {

void AnnularInflow::derivative_tau(const InflowState& s, std::span<const double> lambda,
                                   std::span<const double> swirl, std::span<const double> weight,
                                   std::span<const double> x, const InflowFlow& f, const InflowLoads& c,
                                   std::span<const AnnulusLoads> annuli, std::span<double> dlambda,
                                   std::span<double> dswirl, InflowState& d_harmonic) {
  const InflowCoefficients k = PittPetersInflow::coefficients(s, f);
  // Hub (x, y) -> wind (w, l), l = z_hub x w (pitt_peters_inflow.cpp).
  const double cw = c.c1x * f.wind_x + c.c1y * f.wind_y;
  const double cl = -c.c1x * f.wind_y + c.c1y * f.wind_x;
  const double sw = s.lx * f.wind_x + s.ly * f.wind_y;
  const double sl = -s.lx * f.wind_y + s.ly * f.wind_x;
  const double X = k.x_skew;
  const double coupling = -kPittPetersCouple * X * cw / k.v;
  const double mu2 = f.mu * f.mu;
  double d_mean = 0.0;
  for (std::size_t j = 0; j < lambda.size(); ++j) {
    const double lam = f.mu_z + lambda[j];
    const double vt = std::max(std::sqrt(mu2 + lam * lam), PittPetersInflow::kMinMassFlow);
    const double two_f_vt = 2.0 * std::max(annuli[j].tip_factor, kMinTipFactor) * vt;
    dlambda[j] = (annuli[j].load - two_f_vt * (lambda[j] - coupling)) / PittPetersInflow::kM0;
    dswirl[j] = (annuli[j].torque / x[j] - two_f_vt * swirl[j]) / PittPetersInflow::kM0;
    d_mean += weight[j] * dlambda[j];
  }
  const double tw = kPittPetersCouple * X * c.ct / k.vt + 2.0 * (1.0 - X * X) * cw / k.v;
  const double tl = 2.0 * (1.0 + X * X) * cl / k.v;
  // (L^-1)_ww of the (l0, lw) block with the mean's error zero: a / det, a = 1/(2 VT).
  const double det = ((1.0 - X * X) + kPittPetersCouple * kPittPetersCouple * X * X) / (k.vt * k.v);
  const double rw = (tw - sw) / (2.0 * k.vt * det);
  const double rl = (tl - sl) * k.v / (2.0 * (1.0 + X * X));
  d_harmonic.l0 = d_mean;
  d_harmonic.lx = (rw * f.wind_x - rl * f.wind_y) / PittPetersInflow::kM1;
  d_harmonic.ly = (rw * f.wind_y + rl * f.wind_x) / PittPetersInflow::kM1;
}

}  // namespace evtol
