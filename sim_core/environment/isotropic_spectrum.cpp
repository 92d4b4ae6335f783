#include "sim_core/environment/isotropic_spectrum.h"

#include <cmath>
#include <numbers>

namespace evtol {
namespace {

constexpr double kVonKarmanA = 1.339;

double von_karman_integral() {
  return std::tgamma(2.5) * std::tgamma(1.0 / 3.0) / (2.0 * std::tgamma(17.0 / 6.0));
}

}  // namespace

double isotropic_energy_spectrum(TurbulenceForm form, double length_m, double sigma_mps, double k_radpm) {
  const double s2 = sigma_mps * sigma_mps;
  if (form == TurbulenceForm::kDryden) {
    const double x2 = (length_m * k_radpm) * (length_m * k_radpm);
    const double d = 1.0 + x2;
    return (8.0 / std::numbers::pi) * s2 * length_m * x2 * x2 / (d * d * d);
  }
  static const double kI = von_karman_integral();
  const double al = kVonKarmanA * length_m;
  const double x2 = (al * k_radpm) * (al * k_radpm);
  return 1.5 * s2 * al * x2 * x2 / std::pow(1.0 + x2, 17.0 / 6.0) / kI;
}

double isotropic_spectrum_diagonal(TurbulenceForm form, double length_m, double sigma_mps, const Eigen::Vector3d& k,
                                   int i) {
  const double k2 = k.squaredNorm();
  if (k2 == 0.0) return 0.0;
  const double e = isotropic_energy_spectrum(form, length_m, sigma_mps, std::sqrt(k2));
  return e / (4.0 * std::numbers::pi * k2 * k2) * (k2 - k(i) * k(i));
}

}  // namespace evtol
