#pragma once
// The three-dimensional spectrum of homogeneous isotropic turbulence whose one-dimensional
// spectra are MIL-F-8785C's (turbulence_point.h): what a frozen field needs to be drawn in
// space (turbulence_field.h), where the point model needs only the one-dimensional forms.
//
// Energy spectrum E(k), k = |k| in rad/m, with integral int_0^inf E dk = (3/2) sigma^2
// (Batchelor, The Theory of Homogeneous Turbulence, ch. 3; Hinze, Turbulence, ch. 3):
//   Dryden      E(k) = (8 / pi) sigma^2 L (L k)^4 / (1 + (L k)^2)^3
//               (longitudinal correlation f(r) = exp(-r / L))
//   von Karman  E(k) = (3/2) sigma^2 a L x^4 / (1 + x^2)^(17/6) / I,  x = a L k, a = 1.339,
//               I = int_0^inf x^4 / (1 + x^2)^(17/6) dx = Gamma(5/2) Gamma(1/3) / (2 Gamma(17/6))
// The spectrum tensor's diagonal (no sum over i):
//   Phi_ii(k) = E(k) / (4 pi k^4) (k^2 - k_i^2)
// Integrated over the two wavenumbers across k_1 it gives 8785C's one-dimensional forms
// with the same L and sigma: Phi_11 the longitudinal (8785C's u), Phi_22 and Phi_33 the
// transverse (v, w): tests/unit/turbulence_field_test.cpp integrates it and compares.

#include <Eigen/Dense>

#include "sim_core/environment/turbulence_scales.h"

namespace evtol {

// E(k) of the form with length L (m) and intensity sigma (m/s); k >= 0.
double isotropic_energy_spectrum(TurbulenceForm form, double length_m, double sigma_mps, double k_radpm);

// Phi_ii at wavevector k (rad/m) for component i (0, 1, 2); zero at k = 0.
double isotropic_spectrum_diagonal(TurbulenceForm form, double length_m, double sigma_mps, const Eigen::Vector3d& k,
                                   int i);

}  // namespace evtol
