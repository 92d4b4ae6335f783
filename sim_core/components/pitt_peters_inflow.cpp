#include "sim_core/components/pitt_peters_inflow.h"

#include <algorithm>
#include <cmath>

#include "sim_core/math/units.h"

namespace evtol {
namespace {

struct WindFrame {
  double wx, wy;
  // Hub (x, y) -> wind (w, l) with l = z_hub x w.
  void to_wind(double x, double y, double& w, double& l) const {
    w = x * wx + y * wy;
    l = -x * wy + y * wx;
  }
  void to_hub(double w, double l, double& x, double& y) const {
    x = w * wx - l * wy;
    y = w * wy + l * wx;
  }
};

}  // namespace

InflowCoefficients PittPetersInflow::coefficients(const InflowState& s, const InflowFlow& f) {
  InflowCoefficients k;
  const double lambda = f.mu_z + s.l0;
  k.vt = std::max(std::sqrt(f.mu * f.mu + lambda * lambda), kMinMassFlow);
  k.v = std::max((f.mu * f.mu + lambda * (lambda + s.l0)) / k.vt, kMinMassFlow);
  // Skew of the wake from the shaft, whichever way the wake leaves the disc
  // (downstream in normal working states, upstream in the windmill state), so an
  // axial flow has no skew either way.
  k.chi_rad = std::atan2(f.mu, std::abs(lambda));
  k.x_skew = std::min(1.0, std::tan(0.5 * k.chi_rad));
  return k;
}

InflowState PittPetersInflow::steady(const InflowState& s, const InflowFlow& f,
                                     const InflowLoads& c) {
  const InflowCoefficients k = coefficients(s, f);
  const WindFrame wf{f.wind_x, f.wind_y};
  double cw, cl;
  wf.to_wind(c.c1x, c.c1y, cw, cl);
  const double X = k.x_skew;
  InflowState out;
  out.l0 = c.ct / (2.0 * k.vt) - kPittPetersCouple * X * cw / k.v;
  const double lw = kPittPetersCouple * X * c.ct / k.vt + 2.0 * (1.0 - X * X) * cw / k.v;
  const double ll = 2.0 * (1.0 + X * X) * cl / k.v;
  wf.to_hub(lw, ll, out.lx, out.ly);
  return out;
}

InflowState PittPetersInflow::derivative_tau(const InflowState& s, const InflowFlow& f,
                                             const InflowLoads& c) {
  // M l' = C - L^-1 l  <=>  l' = M^-1 L^-1 (L C - l).
  const InflowCoefficients k = coefficients(s, f);
  const WindFrame wf{f.wind_x, f.wind_y};
  double sw, sl;
  wf.to_wind(s.lx, s.ly, sw, sl);
  const InflowState target = steady(s, f, c);
  double tw, tl;
  wf.to_wind(target.lx, target.ly, tw, tl);
  const double X = k.x_skew;
  // L restricted to (l0, lw): [[a, b], [cc, d]]; its inverse applied to the error.
  const double a = 1.0 / (2.0 * k.vt), b = -kPittPetersCouple * X / k.v;
  const double cc = kPittPetersCouple * X / k.vt, d = 2.0 * (1.0 - X * X) / k.v;
  const double det = a * d - b * cc;  // = (1 - X^2)/(VT V) + (15pi/64)^2 X^2/(VT V) > 0
  const double e0 = target.l0 - s.l0, ew = tw - sw, el = tl - sl;
  const double r0 = (d * e0 - b * ew) / det;
  const double rw = (-cc * e0 + a * ew) / det;
  const double rl = el * k.v / (2.0 * (1.0 + X * X));
  InflowState out;
  out.l0 = r0 / kM0;
  double dx, dy;
  wf.to_hub(rw / kM1, rl / kM1, dx, dy);
  out.lx = dx;
  out.ly = dy;
  return out;
}

}  // namespace evtol
