#include "sim_core/environment/turbulence_field.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

#include <unsupported/Eigen/FFT>

#include "sim_core/environment/isotropic_spectrum.h"
#include "sim_core/math/gauss_legendre.h"
#include "sim_core/math/random.h"

namespace evtol {
namespace {

using Complex = std::complex<double>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

}  // namespace

void check_turbulence_field_params(const TurbulenceFieldParams& p) {
  const char* axis[3] = {"x", "y", "z"};
  long long n = 1;
  for (int i = 0; i < 3; ++i) {
    const int c = p.cells[static_cast<std::size_t>(i)];
    if (c < 4 || c % 2 != 0) {
      throw std::invalid_argument(std::string("turbulence field: cells along ") + axis[i] +
                                  " must be even and >= 4 (got " + std::to_string(c) + ")");
    }
    n *= c;
  }
  if (n > (1LL << 24)) {
    throw std::invalid_argument("turbulence field: the box has " + std::to_string(n) + " cells, more than 2^24");
  }
  if (p.line_cells < p.cells[0] || p.line_cells % 2 != 0 || p.line_cells > (1 << 22)) {
    throw std::invalid_argument("turbulence field: line_cells must be even, >= the box's cells along x and <= 2^22 (got " +
                                std::to_string(p.line_cells) + ")");
  }
  if (!(p.spacing_m >= 0.01 && p.spacing_m <= 1000.0)) {
    throw std::invalid_argument("turbulence field: spacing_m must be within 0.01..1000 m (got " +
                                std::to_string(p.spacing_m) + ")");
  }
  const TurbulenceScales& s = p.scales;
  for (double l : {s.length_u_m, s.length_v_m, s.length_w_m}) {
    if (!(l > 0.0) || !std::isfinite(l)) throw std::invalid_argument("turbulence field: scale lengths must be positive");
  }
  for (double v : {s.sigma_u_mps, s.sigma_v_mps, s.sigma_w_mps}) {
    if (!(v >= 0.0) || !std::isfinite(v)) throw std::invalid_argument("turbulence field: intensities must be >= 0");
  }
}

namespace {

int signed_index(int m, int n) { return m < n / 2 ? m : m - n; }

// An independent stream per slab of modes, the same in every pass over the components.
Random slab_rng(std::uint64_t seed, std::uint64_t tag, int slab) {
  return Random(seed ^ (0xD1B54A32D192ED03ULL * (2 * (static_cast<std::uint64_t>(slab) + (tag << 32)) + 1)));
}

Complex complex_normal(Random& r) {
  const double a = r.normal(), b = r.normal();
  return {std::sqrt(0.5) * a, std::sqrt(0.5) * b};
}

struct Component {
  TurbulenceForm form;
  double length_m, sigma_mps;
  int index;
  double phi(double k1, double k2, double k3) const {
    return isotropic_spectrum_diagonal(form, length_m, sigma_mps, Eigen::Vector3d(k1, k2, k3), index);
  }
};

// The tensor's diagonal integrated over the lateral cell [k2 -+ h2] x [k3 -+ h3] at k1:
// Gauss-Legendre, the order by how near the cell is to the axis (the integrand's relative
// change across a cell ~ 1 / ring).
double lateral_cell_integral(const Component& c, double k1, double k2, double k3, double h2, double h3, int ring) {
  static const GaussLegendre g8(8), g4(4), g2(2);
  if (ring > 4) return 4.0 * h2 * h3 * c.phi(k1, k2, k3);
  const GaussLegendre& g = ring == 1 ? g8 : ring == 2 ? g4 : g2;
  return g.integrate(k2 - h2, k2 + h2,
                     [&](double a) { return g.integrate(k3 - h3, k3 + h3, [&](double b) { return c.phi(k1, a, b); }); });
}

// The central lateral cell [-h2, h2] x [-h3, h3] at k1, in polar coordinates over a
// quadrant (the integrand is even in k2 and k3): theta split at the corner, the radius in
// logarithmic panels from 1e-8 of the edge (the integrand peaks at rho ~ k1 and 1/L).
double central_cell_integral(const Component& c, double k1, double h2, double h3) {
  static const GaussLegendre gt(8), gr(6);
  constexpr int kPanels = 24;
  const double corner = std::atan2(h3, h2);
  auto radial = [&](double theta) {
    const double ct = std::cos(theta), st = std::sin(theta);
    const double rho_max = theta < corner ? h2 / ct : h3 / st;
    double s = 0.0;
    for (int j = 0; j < kPanels; ++j) {
      const double t0 = std::pow(10.0, -8.0 + 8.0 * j / kPanels), t1 = std::pow(10.0, -8.0 + 8.0 * (j + 1) / kPanels);
      s += gr.integrate(t0 * rho_max, t1 * rho_max, [&](double rho) { return c.phi(k1, rho * ct, rho * st) * rho; });
    }
    return s;
  };
  return 4.0 * (gt.integrate(0.0, corner, radial) + gt.integrate(corner, 0.5 * std::numbers::pi, radial));
}

// The central cell's integral on a logarithmic grid of k1 (it is smooth in log k1), read
// by log-log interpolation: the line has far more modes than the integral needs points.
class CentralTable {
 public:
  CentralTable(const Component& c, double k_lo, double k_hi, double h2, double h3)
      : log_lo_(std::log(k_lo)), at_zero_(central_cell_integral(c, 0.0, h2, h3)) {
    const int n = static_cast<int>(std::ceil(64.0 * std::log10(k_hi / k_lo))) + 2;
    step_ = (std::log(k_hi) - log_lo_) / (n - 1);
    log_q_.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      log_q_[static_cast<std::size_t>(i)] = std::log(std::max(central_cell_integral(c, std::exp(log_lo_ + i * step_), h2, h3), 1e-300));
    }
  }
  double operator()(double k1) const {
    if (k1 == 0.0) return at_zero_;
    const double u = std::clamp((std::log(k1) - log_lo_) / step_, 0.0, static_cast<double>(log_q_.size() - 1));
    const std::size_t i = std::min(static_cast<std::size_t>(u), log_q_.size() - 2);
    const double w = u - static_cast<double>(i);
    return std::exp((1.0 - w) * log_q_[i] + w * log_q_[i + 1]);
  }

 private:
  double log_lo_, step_ = 0.0, at_zero_;
  std::vector<double> log_q_;
};

// In-place unscaled inverse DFT along one axis of a row-major grid: n points at stride.
void inverse_along(std::vector<Complex>& grid, int n, std::size_t stride, std::size_t count_outer,
                   std::size_t outer_stride, std::size_t count_inner) {
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::Unscaled);
  std::vector<Complex> in(static_cast<std::size_t>(n)), out(static_cast<std::size_t>(n));
  for (std::size_t o = 0; o < count_outer; ++o) {
    for (std::size_t q = 0; q < count_inner; ++q) {
      const std::size_t base = o * outer_stride + q;
      for (int i = 0; i < n; ++i) in[static_cast<std::size_t>(i)] = grid[base + static_cast<std::size_t>(i) * stride];
      fft.inv(out, in);
      for (int i = 0; i < n; ++i) grid[base + static_cast<std::size_t>(i) * stride] = out[static_cast<std::size_t>(i)];
    }
  }
}

// The mean variance a linear read between two cells keeps of a mode of wavenumber k
// (kd = k spacing), over the read point's place in the cell t:
//   E_t |(1 - t) + t e^(i kd)|^2 = 1 - 2 E[t (1 - t)] (1 - cos kd) = 1 - (1 - cos kd) / 3.
double interpolation_gain(double kd) { return 1.0 - (1.0 - std::cos(kd)) / 3.0; }

// The cell below x_cells (wrapped into 0..n-1) and the place within it: a mask where n is
// a power of two (the defaults; an integer division costs as much as the rest of a read).
double wrap_cell(double x_cells, long long n, long long& i0) {
  if (!(std::abs(x_cells) < 1e15)) x_cells = 0.0;  // no cast out of range (a NaN is the caller's divergence)
  long long i = static_cast<long long>(x_cells);  // floor, without a library call
  if (static_cast<double>(i) > x_cells) --i;
  const double f = static_cast<double>(i);
  if ((n & (n - 1)) == 0) {
    i0 = i & (n - 1);
  } else {
    i0 = i % n;
    if (i0 < 0) i0 += n;
  }
  return x_cells - f;
}

}  // namespace

FrozenTurbulenceField::FrozenTurbulenceField(const TurbulenceFieldParams& p) : p_(p) {
  check_turbulence_field_params(p);
  const int nx = p.cells[0], ny = p.cells[1], nz = p.cells[2];
  const double d = p.spacing_m;
  const double dk1 = kTwoPi / (nx * d), dk2 = kTwoPi / (ny * d), dk3 = kTwoPi / (nz * d);
  const double h2 = 0.5 * dk2, h3 = 0.5 * dk3;
  const std::size_t n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz);
  const std::array<double, 3> lengths = {p.scales.length_u_m, p.scales.length_v_m, p.scales.length_w_m};
  const std::array<double, 3> sigmas = {p.scales.sigma_u_mps, p.scales.sigma_v_mps, p.scales.sigma_w_mps};
  box_.assign(3 * n, 0.0f);
  const int nl = p.line_cells;
  line_.assign(3 * static_cast<std::size_t>(nl), 0.0f);
  const double dkl = kTwoPi / (nl * d);

  std::vector<Complex> grid(n);
  for (int c = 0; c < 3; ++c) {
    const Component comp{p.form, lengths[static_cast<std::size_t>(c)], 1.0, c};  // unit sigma, scaled below
    const double sigma = sigmas[static_cast<std::size_t>(c)];
    double variance = 0.0, read = 0.0;  // per unit sigma^2: drawn, and as the trilinear read sees it
    // The box: every mode but the central lateral cell's, which the line carries.
    for (int m1 = 0; m1 < nx; ++m1) {
      Random rng = slab_rng(p.seed, 0, m1);
      const double k1 = signed_index(m1, nx) * dk1;
      for (int m2 = 0; m2 < ny; ++m2) {
        const int s2 = signed_index(m2, ny);
        for (int m3 = 0; m3 < nz; ++m3) {
          const int s3 = signed_index(m3, nz);
          const Eigen::Vector3cd xi(complex_normal(rng), complex_normal(rng), complex_normal(rng));
          const std::size_t idx = (static_cast<std::size_t>(m1) * ny + m2) * nz + m3;
          if (s2 == 0 && s3 == 0) {
            grid[idx] = 0.0;
            continue;
          }
          const Eigen::Vector3d k(k1, s2 * dk2, s3 * dk3);
          const double v = dk1 * lateral_cell_integral(comp, k1, k.y(), k.z(), h2, h3, std::max(std::abs(s2), std::abs(s3)));
          variance += v;
          read += v * interpolation_gain(k1 * d) * interpolation_gain(k.y() * d) * interpolation_gain(k.z() * d);
          // xi projected across k (divergence-free), this component normalised to unit variance.
          const double k2 = k.squaredNorm();
          const double p_cc = 1.0 - k(c) * k(c) / k2;
          Complex eta = xi(c);
          if (p_cc > 1e-12) eta = (xi(c) - k(c) * k.dot(xi) / k2) / std::sqrt(p_cc);
          grid[idx] = std::sqrt(v) * eta;
        }
      }
    }
    inverse_along(grid, nz, 1, n / static_cast<std::size_t>(nz), static_cast<std::size_t>(nz), 1);
    inverse_along(grid, ny, static_cast<std::size_t>(nz), static_cast<std::size_t>(nx),
                  static_cast<std::size_t>(ny) * nz, static_cast<std::size_t>(nz));
    inverse_along(grid, nx, static_cast<std::size_t>(ny) * nz, 1, 0, static_cast<std::size_t>(ny) * nz);
    for (std::size_t i = 0; i < n; ++i) box_[3 * i + static_cast<std::size_t>(c)] = static_cast<float>(std::sqrt(2.0) * sigma * grid[i].real());

    // The line: the central lateral cell's modes, finer along k1.
    const CentralTable central(comp, 0.5 * dkl, std::numbers::pi / d, h2, h3);
    std::vector<Complex> line(static_cast<std::size_t>(nl));
    Random rng = slab_rng(p.seed, 1, c);
    for (int j = 0; j < nl; ++j) {
      const double k1 = signed_index(j, nl) * dkl;
      const double v = dkl * central(std::abs(k1));
      variance += v;
      read += v * interpolation_gain(k1 * d);
      line[static_cast<std::size_t>(j)] = std::sqrt(v) * complex_normal(rng);
    }
    inverse_along(line, nl, 1, 1, 0, 1);
    for (int j = 0; j < nl; ++j) {
      line_[3 * static_cast<std::size_t>(j) + static_cast<std::size_t>(c)] =
          static_cast<float>(std::sqrt(2.0) * sigma * line[static_cast<std::size_t>(j)].real());
    }
    represented_(c) = variance;
    read_(c) = read;
  }
}

Vec3 FrozenTurbulenceField::velocity_box_mps(const Vec3& pos_box_m) const {
  const long long nx = p_.cells[0], ny = p_.cells[1], nz = p_.cells[2];
  const double inv_d = 1.0 / p_.spacing_m;
  long long ix, iy, iz;
  const double tx = wrap_cell(pos_box_m.x() * inv_d, nx, ix);
  const double ty = wrap_cell(pos_box_m.y() * inv_d, ny, iy);
  const double tz = wrap_cell(pos_box_m.z() * inv_d, nz, iz);
  const long long ix1 = ix + 1 == nx ? 0 : ix + 1, iy1 = iy + 1 == ny ? 0 : iy + 1, iz1 = iz + 1 == nz ? 0 : iz + 1;
  const long long xs[2] = {ix, ix1}, ys[2] = {iy, iy1}, zs[2] = {iz, iz1};
  const double wx[2] = {1.0 - tx, tx}, wy[2] = {1.0 - ty, ty}, wz[2] = {1.0 - tz, tz};
  Vec3 v = Vec3::Zero();
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      const float* row = &box_[static_cast<std::size_t>(3 * ((xs[a] * ny + ys[b]) * nz))];
      const double wab = wx[a] * wy[b];
      for (int e = 0; e < 2; ++e) {
        const float* q = row + 3 * zs[e];
        const double w = wab * wz[e];
        v += w * Vec3(q[0], q[1], q[2]);
      }
    }
  }
  long long il;
  const long long nl = p_.line_cells;
  const double tl = wrap_cell(pos_box_m.x() * inv_d, nl, il);
  const float* l0 = &line_[static_cast<std::size_t>(3 * il)];
  const float* l1 = &line_[static_cast<std::size_t>(3 * (il + 1 == nl ? 0 : il + 1))];
  v += (1.0 - tl) * Vec3(l0[0], l0[1], l0[2]) + tl * Vec3(l1[0], l1[1], l1[2]);
  return v;
}

Vec3 TurbulenceFieldView::wind_ned_mps(const Vec3& pos_ned_m) const {
  const Vec3 u_box = field->velocity_box_mps(R_box_ned * (pos_ned_m - air_displacement_ned_m));
  return R_box_ned.transpose() * u_box.cwiseProduct(intensity_scale);
}

}  // namespace evtol
