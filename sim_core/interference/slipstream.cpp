#include "sim_core/interference/slipstream.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace evtol {
namespace {

constexpr double kSqrtPi = 1.7724538509055159;

// Radial shapes, r >= 0 (eq. 3 and eq. 4 without their amplitudes).
double axial_shape(double r, double a, double b) {
  const double p = (r - a) / b, m = (r + a) / b;
  return std::exp(-p * p) + std::exp(-m * m);
}
double swirl_shape(double r, double a, double kb) {
  const double s = r / kb, p = (r - a) / kb, m = (r + a) / kb;
  return s * std::exp(1.0 - s * s) + std::exp(-p * p) - std::exp(-m * m);
}

// int_0^inf r g dr and int_0^inf r g^2 dr for the eq.-3 shape g (closed forms: the two
// Gaussians folded onto r >= 0 are one Gaussian integrated against |r|).
double i1(double a, double b) { return b * b * std::exp(-a * a / (b * b)) + kSqrtPi * a * b * std::erf(a / b); }
double i2(double a, double b) {
  return b * b * std::exp(-2.0 * a * a / (b * b)) + std::sqrt(std::numbers::pi / 2.0) * a * b * std::erf(std::sqrt(2.0) * a / b);
}

// Positive root of i2 A^2 + u i1 A - M = 0 (axial momentum M per 2 pi rho).
double amplitude_for_momentum(double M, double u, double a, double b) {
  const double I1 = i1(a, b), I2 = i2(a, b);
  return (-u * I1 + std::sqrt(u * u * I1 * I1 + 4.0 * I2 * M)) / (2.0 * I2);
}

// Midpoint quadrature of f(r) over [0, r_max].
template <class F>
double integrate(F f, double r_max, int n = 400) {
  const double h = r_max / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += f((i + 0.5) * h);
  return sum * h;
}

}  // namespace

SlipstreamModel::SlipstreamModel(const SlipstreamParams& p) : p_(p) {
  // Dimensionless (b = 1) angular-momentum integrals at the ZFE start (a = r_u/b0) and end
  // (a = r_u/b_d = 1/sqrt(2), or the start's if it is already merged).
  const double a0 = p.peak_offset_over_r0 / p.initial_spread_over_r0;
  const double ad = std::min(a0, 1.0 / std::sqrt(2.0));
  const double k = p.tangential_spread_ratio;
  auto j = [&](double a, bool with_axial) {
    const double r_max = a + 6.0 * std::max(1.0, k);
    return integrate([&](double r) { return (with_axial ? axial_shape(r, a, 1.0) : 1.0) * swirl_shape(r, a, k) * r * r; },
                     r_max, 2000);
  };
  t_max = std::max(a0, ad);
  for (int n = 0; n < kTable; ++n) {
    const double t = t_max * n / (kTable - 1);
    i1_table[n] = i1(t, 1.0);
    i2_table[n] = i2(t, 1.0);
  }
  j1_start = j(a0, false);
  j2_start = j(a0, true);
  j1_end = j(ad, false);
  j2_end = j(ad, true);
}

void SlipstreamModel::integrals(double t, double& o1, double& o2) const {
  const double u = std::clamp(t / t_max, 0.0, 1.0) * (kTable - 1);
  const int n = std::min(static_cast<int>(u), kTable - 2);
  const double w = u - n;
  o1 = i1_table[n] + w * (i1_table[n + 1] - i1_table[n]);
  o2 = i2_table[n] + w * (i2_table[n + 1] - i2_table[n]);
}

Slipstream::Slipstream(const SlipstreamModel& model, const SlipstreamInput& in)
    : in_(in), m_(&model), p_(&model.params()) {
  const SlipstreamParams& p = *p_;
  R_ = in.radius_m;
  vi_ = in.induced_mps;
  rho_ = in.density_kgpm3;
  hub_ = in.hub_body_m;
  normal_ = in.normal_body.normalized();
  spin_ = in.spin_body.normalized();
  ka_ = in.axial_scale;
  kt_ = in.tangential_scale;
  const Vec3 through = in.vel_air_hub_body_mps + vi_ * normal_;  // the air through the disc
  if (!(vi_ > 1e-6) || !(R_ > 0.0) || through.norm() < 1e-6 || through.dot(normal_) <= 0.0) return;
  active_ = true;
  axis_ = through.normalized();  // skewed wake axis
  uinf_ = std::max(0.0, in.vel_air_hub_body_mps.dot(axis_));
  k_ = p.tangential_spread_ratio;

  // Contraction end (eq. 1): k_d, radius by continuity, top-hat axial momentum.
  x0_ = p.contraction_length_over_r * R_;
  const double us0 = kd(x0_) * vi_;
  // The shear layer's growth in the moving stream (header).
  beta_ = p.spread_rate;
  if (p.coflow_spread == SlipstreamParams::CoflowSpread::kVelocityRatio) {
    const double c = normal_.dot(axis_), along = c * c;
    beta_ *= along * us0 / (us0 + 2.0 * uinf_) + (1.0 - along);
  }
  r0_ = R_ * std::sqrt((uinf_ + vi_) / (uinf_ + us0));
  momentum_ = 0.5 * (uinf_ + us0) * us0 * r0_ * r0_;
  H_ = in.torque_nm / (2.0 * std::numbers::pi * rho_);

  // ZFE (eqs. 3-4): start amplitudes from the fluxes, merge point, decay factors.
  ru_ = p.peak_offset_over_r0 * r0_;
  b0_ = p.initial_spread_over_r0 * r0_;
  bd_ = std::max(b0_, std::sqrt(2.0) * ru_);
  xd_ = x0_ + (bd_ - b0_) / beta_;
  u0_ = amplitude_for_momentum(momentum_, uinf_, ru_, b0_);
  const double ud = amplitude_for_momentum(momentum_, uinf_, ru_, bd_);
  c1_ = 1.0 - ud / u0_;
  // Angular momentum H = w (u_inf J1 + u J2) b^3.
  const double b03 = b0_ * b0_ * b0_, bd3 = bd_ * bd_ * bd_;
  w0_ = H_ / (b03 * (uinf_ * model.j1_start + u0_ * model.j2_start));
  const double wd = H_ / (bd3 * (uinf_ * model.j1_end + ud * model.j2_end));
  c2_ = (w0_ > 0.0 && wd > 0.0) ? std::log(w0_ / wd) : 0.0;
  const double z = 1.0 / p.swirl_width_over_rs;
  kappa_in_ = (kSqrtPi * std::erf(z) - 2.0 * z * std::exp(-z * z)) / 4.0;
  const double kk = 2.5 * std::max(1.0, k_);
  cone_r_ = std::max(1.15, 2.5 * p.swirl_width_over_rs) * R_;
  cone_a_ = ru_ + kk * (b0_ - beta_ * x0_);
  cone_b_ = kk * beta_;
}

double Slipstream::kd(double x) const { return 1.0 + x / std::sqrt(x * x + R_ * R_); }

double Slipstream::contracted_radius_m(double x) const {
  return R_ * std::sqrt((uinf_ + vi_) / (uinf_ + kd(std::max(0.0, x)) * vi_));
}

double Slipstream::axial_amplitude(double b) const {
  // amplitude_for_momentum() with the integrals from the model's table (I = b^2 i(r_u/b)).
  double I1, I2;
  m_->integrals(ru_ / b, I1, I2);
  I1 *= b * b;
  I2 *= b * b;
  return (-uinf_ * I1 + std::sqrt(uinf_ * uinf_ * I1 * I1 + 4.0 * I2 * momentum_)) / (2.0 * I2);
}

double Slipstream::reach_m(double x) const {
  if (x < x0_) return std::max(1.15, 2.5 * p_->swirl_width_over_rs) * contracted_radius_m(x);
  const double b = x < xd_ ? b0_ + beta_ * (x - x0_) : bd_ + beta_ * (x - xd_);
  return ru_ + 2.5 * std::max(1.0, k_) * b;  // exp(-6.25): 0.2 % of the peak
}

void Slipstream::wake_coordinates(const Vec3& q, double& x, double& r) const {
  const Vec3 d = q - hub_;
  x = d.dot(axis_);
  r = (d - x * axis_).norm();
}

void Slipstream::profile(double x, double r, double& u, double& w) const {
  u = 0.0;
  w = 0.0;
  if (!active_ || x < 0.0 || r > reach_m(x)) return;
  if (x < x0_) {
    const double rs = contracted_radius_m(x);
    const double us = kd(x) * vi_;
    u = us * 0.5 * (1.0 - std::tanh((r - rs) / (0.02 * rs)));  // a smoothed stream-tube edge
    const double d = p_->swirl_width_over_rs * rs;
    // H = int (u_inf + u) w r^2 dr: the stream tube (u_inf + u_s) inside r_s, the free
    // stream outside it: w_s d^3 (u_s kappa_in + u_inf sqrt(pi)/4), where kappa_in =
    // (sqrt(pi) erf(z) - 2 z exp(-z^2)) / 4 with z = r_s / d, a constant of the model.
    const double ws = H_ / (d * d * d * (us * kappa_in_ + uinf_ * kSqrtPi / 4.0));
    w = ws * std::exp(-(r / d) * (r / d));
  } else {
    // Eqs. 3-4 with shared exponentials: exp(-(r -+ a)^2/b^2) = G C F^(+-1), with
    // G = exp(-r^2/b^2), C = exp(-a^2/b^2), F = exp(2 r a / b^2).
    const bool zfe = x < xd_;
    const double b = zfe ? b0_ + beta_ * (x - x0_) : bd_ + beta_ * (x - xd_);
    const double xi = (x - x0_) / std::max(xd_ - x0_, 1e-9 * R_);
    const double amp = zfe ? (1.0 - c1_ * xi) * u0_ : axial_amplitude(b);
    const double q = 1.0 / (b * b);
    const double G = std::exp(-r * r * q), C = std::exp(-ru_ * ru_ * q), F = std::exp(2.0 * r * ru_ * q);
    const double Fi = 1.0 / F;
    u = amp * G * C * (F + Fi);
    double shape;
    if (k_ == 1.0) {
      shape = (r / b) * std::numbers::e * G + G * C * (F - Fi);
    } else {
      shape = swirl_shape(r, ru_, k_ * b);
    }
    w = w0_ * std::exp(-c2_ * xi) * shape;
  }
  u *= ka_;
  w *= kt_;
}

Vec3 Slipstream::velocity_body(const Vec3& q) const {
  if (!active_) return Vec3::Zero();
  const Vec3 d = q - hub_;
  const double x = d.dot(axis_);
  if (x < 0.0) return Vec3::Zero();
  const Vec3 radial = d - x * axis_;
  const double r2 = radial.squaredNorm();
  // Cheap rejection first, against a cone that contains the reach everywhere (r_s <= R
  // in the contraction; b grows linearly with x beyond it), then the exact reach.
  const double cone = std::max(cone_r_, cone_a_ + cone_b_ * x);
  if (r2 > cone * cone) return Vec3::Zero();
  const double reach = reach_m(x);
  if (r2 > reach * reach) return Vec3::Zero();
  const double r = std::sqrt(r2);
  double u, w;
  profile(x, r, u, w);
  Vec3 v = u * normal_;
  if (r > 1e-9 * R_) v += w * spin_.cross(radial / r);
  return v;
}

double Slipstream::momentum_flux_n(double x) const {
  if (!active_) return 0.0;
  return 2.0 * std::numbers::pi * rho_ * integrate([&](double r) {
           double u, w;
           profile(x, r, u, w);
           return (uinf_ + u) * u * r;
         }, reach_m(x), 4000);
}

double Slipstream::angular_momentum_flux_nm(double x) const {
  if (!active_) return 0.0;
  return 2.0 * std::numbers::pi * rho_ * integrate([&](double r) {
           double u, w;
           profile(x, r, u, w);
           return (uinf_ + u) * w * r * r;
         }, reach_m(x), 4000);
}

double slipstream_torque_estimate(double vi, const Vec3& vel_air, const Vec3& normal, double omega, double R,
                                  double solidity, double rho, double cd0) {
  if (!(omega > 0.0)) return 0.0;
  const double area = std::numbers::pi * R * R;
  const Vec3 n = normal.normalized();
  const double vn = vel_air.dot(n);
  const double thrust = 2.0 * rho * area * vi * (vel_air + vi * n).norm();
  const double mu = (vel_air - vn * n).norm() / (omega * R);
  const double tip = omega * R;
  const double power = thrust * (vn + vi) + rho * area * tip * tip * tip * solidity * cd0 / 8.0 * (1.0 + 4.65 * mu * mu);
  return std::max(0.0, power) / omega;
}

}  // namespace evtol
