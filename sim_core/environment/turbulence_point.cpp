#include "sim_core/environment/turbulence_point.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <unsupported/Eigen/MatrixFunctions>

#include "sim_core/math/units.h"

namespace evtol {
namespace {

using Channel = TurbulencePoint::Channel;
using Dyn = Eigen::MatrixXd;

// Controllable canonical form of N(s) / D(s), coefficients ascending in s, deg N < deg D.
void set_shape(Channel& c, std::initializer_list<double> num, std::initializer_list<double> den) {
  const int n = static_cast<int>(den.size()) - 1;
  const double lead = *(den.begin() + n);
  c = Channel{};
  c.n = n;
  for (int i = 0; i < n - 1; ++i) c.A(i, i + 1) = 1.0;
  for (int i = 0; i < n; ++i) c.A(n - 1, i) = -*(den.begin() + i) / lead;
  c.B(n - 1) = 1.0;
  int i = 0;
  for (double v : num) c.C(i++) = v / lead;
}

// Stationary covariance P of x' = A x + B n (unit white noise): A P + P A^T + B B^T = 0.
Dyn stationary_covariance(const Channel& c) {
  const int n = c.n;
  const Dyn A = c.A.topLeftCorner(n, n);
  const Dyn I = Dyn::Identity(n, n);
  Dyn K = Dyn::Zero(n * n, n * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      // vec(A P + P A^T) = (I (x) A + A (x) I) vec(P), column-major vec.
      K.block(j * n, i * n, n, n) += I(j, i) * A + A(j, i) * I;
    }
  }
  const Dyn BBt = c.B.head(n) * c.B.head(n).transpose();
  const Eigen::VectorXd p = K.fullPivLu().solve(-Eigen::Map<const Eigen::VectorXd>(BBt.data(), n * n));
  Dyn P = Eigen::Map<const Dyn>(p.data(), n, n);
  return 0.5 * (P + P.transpose());
}

// Scales C so that the output's stationary variance is sigma^2 (zero sigma: a still channel).
void scale_output(Channel& c, double sigma) {
  const Dyn P = stationary_covariance(c);
  const double var = c.C.head(c.n).dot(P * c.C.head(c.n));
  c.C *= var > 0.0 ? sigma / std::sqrt(var) : 0.0;
}

// Appends the first-order rate state of 8785C's q / r: rate = sign (s / V) / (1 + tau s) y,
// y = C x the channel's velocity output.
void add_rate(Channel& c, double tau_s, double speed_mps, double sign) {
  const int n = c.n;
  c.A.row(n).head(n) = c.C.head(n).transpose() / tau_s;
  c.A(n, n) = -1.0 / tau_s;
  c.C_rate.head(n) = sign * c.C.head(n) / (speed_mps * tau_s);
  c.C_rate(n) = -sign / (speed_mps * tau_s);
  c.n = n + 1;
}

// F with F F^T = Q (Q symmetric positive semi-definite).
Dyn factor(const Dyn& Q) {
  const Eigen::SelfAdjointEigenSolver<Dyn> es(0.5 * (Q + Q.transpose()));
  return es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

// Van Loan (1978): exp([[-A, B B^T], [0, A^T]] dt) = [[., F12], [0, F22]] gives the
// transition phi = F22^T and the noise covariance Q = phi F12.
void discretise_channel(Channel& c, double dt_s) {
  const int n = c.n;
  Dyn M = Dyn::Zero(2 * n, 2 * n);
  M.topLeftCorner(n, n) = -c.A.topLeftCorner(n, n) * dt_s;
  M.topRightCorner(n, n) = c.B.head(n) * c.B.head(n).transpose() * dt_s;
  M.bottomRightCorner(n, n) = c.A.topLeftCorner(n, n).transpose() * dt_s;
  const Dyn E = M.exp();
  const Dyn phi = E.bottomRightCorner(n, n).transpose();
  const Dyn Q = phi * E.topRightCorner(n, n);
  c.phi.setZero();
  c.noise.setZero();
  c.phi.topLeftCorner(n, n) = phi;
  c.noise.topLeftCorner(n, n) = factor(Q);
}

bool moved(double now, double then) { return std::abs(now - then) > 0.005 * std::abs(then); }

}  // namespace

TurbulencePoint::TurbulencePoint(const TurbulencePointParams& params, std::uint64_t seed)
    : params_(params), rng_(seed) {
  if (!(params.wing_span_m > 0.0)) {
    throw std::invalid_argument("turbulence: wing_span_m must be > 0 (got " + std::to_string(params.wing_span_m) +
                                ")");
  }
  if (!(params.min_speed_mps > 0.0)) {
    throw std::invalid_argument("turbulence: min_speed_mps must be > 0 (got " +
                                std::to_string(params.min_speed_mps) + ")");
  }
}

void TurbulencePoint::discretise(double dt_s, double V, const TurbulenceScales& s) {
  const double b = params_.wing_span_m;
  Channel& u = channels_[0];
  Channel& v = channels_[1];
  Channel& w = channels_[2];
  Channel& p = channels_[3];
  // The state across a change, stationary-normalised (header): z = L_old^-1 x.
  std::array<Eigen::VectorXd, 4> z;
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    const Channel& c = channels_[i];
    if (started_) z[i] = c.chol.topLeftCorner(c.n, c.n).triangularView<Eigen::Lower>().solve(c.x.head(c.n));
  }
  const double tu = s.length_u_m / V, tv = s.length_v_m / V, tw = s.length_w_m / V;
  if (params_.form == TurbulenceForm::kDryden) {
    set_shape(u, {1.0}, {1.0, tu});
    set_shape(v, {1.0, std::sqrt(3.0) * tv}, {1.0, 2.0 * tv, tv * tv});
    set_shape(w, {1.0, std::sqrt(3.0) * tw}, {1.0, 2.0 * tw, tw * tw});
  } else {
    set_shape(u, {1.0, 0.25 * tu}, {1.0, 1.357 * tu, 0.1987 * tu * tu});
    set_shape(v, {1.0, 2.7478 * tv, 0.3398 * tv * tv}, {1.0, 2.9958 * tv, 1.9754 * tv * tv, 0.1539 * tv * tv * tv});
    set_shape(w, {1.0, 2.7478 * tw, 0.3398 * tw * tw}, {1.0, 2.9958 * tw, 1.9754 * tw * tw, 0.1539 * tw * tw * tw});
  }
  scale_output(u, s.sigma_u_mps);
  scale_output(v, s.sigma_v_mps);
  scale_output(w, s.sigma_w_mps);
  add_rate(v, 3.0 * b / (kPi * V), V, -1.0);
  add_rate(w, 4.0 * b / (kPi * V), V, +1.0);
  const double tau_p = 4.0 * b / (kPi * V);
  set_shape(p, {1.0}, {1.0, tau_p});
  const double var_p = 0.8 * s.sigma_w_mps * s.sigma_w_mps / s.length_w_m * std::cbrt(kPi * s.length_w_m / (4.0 * b)) *
                       kPi * kPi / (8.0 * b);
  scale_output(p, std::sqrt(var_p));
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    Channel& c = channels_[i];
    discretise_channel(c, dt_s);
    const Dyn P = stationary_covariance(c);
    const Eigen::LLT<Dyn> llt(P);
    if (llt.info() != Eigen::Success) throw std::logic_error("turbulence: a stationary covariance is not positive definite");
    c.chol.topLeftCorner(c.n, c.n) = llt.matrixL();
    if (!started_) {  // the first state: a draw from the stationary distribution
      z[i] = Eigen::VectorXd(c.n);
      for (int k = 0; k < c.n; ++k) z[i](k) = rng_.normal();
    }
    c.x.setZero();
    c.x.head(c.n) = c.chol.topLeftCorner(c.n, c.n) * z[i];
  }
  started_ = true;
  dt_s_ = dt_s;
  speed_mps_ = V;
  scales_ = s;
}

const TurbulenceSample& TurbulencePoint::step(double dt_s, double speed_mps, const TurbulenceScales& s) {
  if (!(dt_s > 0.0) || std::isnan(speed_mps) || !(s.length_u_m > 0.0 && s.length_v_m > 0.0 && s.length_w_m > 0.0) ||
      !(s.sigma_u_mps >= 0.0 && s.sigma_v_mps >= 0.0 && s.sigma_w_mps >= 0.0)) {
    throw std::invalid_argument("turbulence: step needs dt > 0, a speed, lengths > 0 and intensities >= 0 (dt " +
                                std::to_string(dt_s) + " s, speed " + std::to_string(speed_mps) + " m/s)");
  }
  const double V = std::max(std::abs(speed_mps), params_.min_speed_mps);
  if (!started_ || dt_s != dt_s_ || moved(V, speed_mps_) || moved(s.length_u_m, scales_.length_u_m) ||
      moved(s.length_v_m, scales_.length_v_m) || moved(s.length_w_m, scales_.length_w_m) ||
      moved(s.sigma_u_mps, scales_.sigma_u_mps) || moved(s.sigma_v_mps, scales_.sigma_v_mps) ||
      moved(s.sigma_w_mps, scales_.sigma_w_mps)) {
    discretise(dt_s, V, s);
  }
  for (Channel& c : channels_) {
    Vec z = Vec::Zero();
    for (int i = 0; i < c.n; ++i) z(i) = rng_.normal();
    c.x = c.phi * c.x + c.noise * z;
  }
  sample_.velocity_mps = {channels_[0].C.dot(channels_[0].x), channels_[1].C.dot(channels_[1].x),
                          channels_[2].C.dot(channels_[2].x)};
  sample_.rate_radps = {channels_[3].C.dot(channels_[3].x), channels_[2].C_rate.dot(channels_[2].x),
                        channels_[1].C_rate.dot(channels_[1].x)};
  return sample_;
}

}  // namespace evtol
