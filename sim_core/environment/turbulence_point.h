#pragma once
// Atmospheric turbulence at one point moving through a frozen field: the forming-filter
// forms of MIL-F-8785C sec. 3.7.2 (the Dryden and von Karman velocity spectra, and the
// angular components of the Dryden form), seeded and bit-reproducible.
//
// Spectra (one-sided in the spatial frequency Omega, rad/m; lengths and intensities from
// turbulence_scales.h; the time signal of a point flying at V has omega = V Omega):
//   Dryden     Phi_u = sigma_u^2 (2 L_u / pi) / (1 + (L_u Omega)^2)
//              Phi_v = sigma_v^2 (L_v / pi) (1 + 3 (L_v Omega)^2) / (1 + (L_v Omega)^2)^2, w alike
//   von Karman Phi_u = sigma_u^2 (2 L_u / pi) / (1 + (1.339 L_u Omega)^2)^(5/6)
//              Phi_v = sigma_v^2 (L_v / pi) (1 + 8/3 (1.339 L_v Omega)^2)
//                      / (1 + (1.339 L_v Omega)^2)^(11/6), w alike
//   angular    Phi_p = (sigma_w^2 / L_w) 0.8 (pi L_w / (4 b))^(1/3) / (1 + (4 b Omega / pi)^2)
//              q = +(s / V) / (1 + 4 b s / (pi V)) w,   r = -(s / V) / (1 + 3 b s / (pi V)) v
//              (b: wing span; the rates are the gradients of w and v over the aircraft,
//              8785C's +q / -r convention). Used with both velocity forms.
// The Dryden filters are exact (rational spectra). The von Karman spectra are irrational;
// their filters are the rational approximations of MIL-HDBK-1797 (tau = L / V):
//   H_u ~ (1 + 0.25 tau s) / (1 + 1.357 tau s + 0.1987 tau^2 s^2)
//   H_v ~ (1 + 2.7478 tau s + 0.3398 tau^2 s^2)
//         / (1 + 2.9958 tau s + 1.9754 tau^2 s^2 + 0.1539 tau^3 s^3), w alike
// within +5 / -7 % of the exact spectra for omega L / V <= 20; above, they fall as omega^-2
// instead of omega^-5/3 (-43 / -34 % for u / v at 100): tests/unit/turbulence_test.cpp.
// Each filter's gain is set so its stationary variance is the component's sigma^2
// (p: the integral of Phi_p), rather than carrying the handbooks' constants.
//
// Time discretisation: each channel is a linear system x' = A x + B n(t) driven by unit
// white noise, advanced by its exact discrete equivalent (Van Loan 1978: the transition
// matrix and the noise covariance over dt from one matrix exponential), so the samples
// have the continuous process's statistics at any step; the state starts in the
// stationary distribution (the Lyapunov solution), so the first seconds are not calm.
// The discretisation is recomputed when dt changes or the speed, a length or an intensity
// moves by more than 0.5 % from the values it was computed for (piecewise-constant
// coefficients while an aircraft climbs or accelerates). The state is carried across a
// change in its stationary-normalised coordinates (z = L^-1 x, L L^T the stationary
// covariance; L Cholesky's, continuous in the coefficients): the raw state of one
// realisation means something else under new coefficients, and reinterpreted at every
// step it pumps variance into the filter.
//
// Output axes: u along the point's velocity relative to the air, w down in the vertical
// plane through it, v completing the right-handed set (8785C's). Speeds below
// min_speed_mps advect the field at that speed (8785C's forms are for flight; a hovering
// aircraft still sees the field move past with the mean wind): the caller says which.

#include <array>
#include <cstdint>

#include <Eigen/Dense>

#include "sim_core/environment/turbulence_scales.h"
#include "sim_core/math/random.h"

namespace evtol {

struct TurbulencePointParams {
  TurbulenceForm form = TurbulenceForm::kDryden;
  double wing_span_m = 0.0;    // b in the angular spectra; > 0
  double min_speed_mps = 0.0;  // > 0 (see above)
};

struct TurbulenceSample {
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  // u, v, w
  Eigen::Vector3d rate_radps = Eigen::Vector3d::Zero();    // p, q, r
};

class TurbulencePoint {
 public:
  // Throws std::invalid_argument naming the parameter for a span or minimum speed <= 0.
  TurbulencePoint(const TurbulencePointParams& params, std::uint64_t seed);

  // Advances the field by dt_s past a point moving at speed_mps relative to the air and
  // returns the sample at the end of the step. Throws std::invalid_argument for dt <= 0,
  // a NaN speed, a length <= 0 or a negative intensity.
  const TurbulenceSample& step(double dt_s, double speed_mps, const TurbulenceScales& scales);
  const TurbulenceSample& sample() const { return sample_; }

  // One channel: up to 4 states (von Karman v or w with its angular cascade).
  static constexpr int kMaxStates = 4;
  using Mat = Eigen::Matrix<double, kMaxStates, kMaxStates>;
  using Vec = Eigen::Matrix<double, kMaxStates, 1>;
  struct Channel {
    int n = 0;
    Mat A = Mat::Zero();
    Vec B = Vec::Zero();
    Vec C = Vec::Zero();       // the velocity (or p) output
    Vec C_rate = Vec::Zero();  // the cascaded rate (q on w, r on v), zero for u and p
    Mat phi = Mat::Zero();     // discrete transition over dt
    Mat noise = Mat::Zero();   // lower factor of the discrete noise covariance
    Mat chol = Mat::Zero();    // lower Cholesky factor of the stationary covariance
    Vec x = Vec::Zero();
  };

 private:
  void discretise(double dt_s, double speed_mps, const TurbulenceScales& s);

  TurbulencePointParams params_;
  Random rng_;
  std::array<Channel, 4> channels_{};  // u, v (+ r), w (+ q), p
  bool started_ = false;
  double dt_s_ = 0.0, speed_mps_ = 0.0;
  TurbulenceScales scales_{};
  TurbulenceSample sample_{};
};

}  // namespace evtol
