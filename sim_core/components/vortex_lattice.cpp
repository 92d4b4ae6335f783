#include "sim_core/components/vortex_lattice.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim_core/components/lattice_columns.h"
#include "sim_core/math/cpu_features.h"
#include "sim_core/math/fast_atan2.h"
#include "sim_core/math/units.h"

namespace evtol {
namespace {

// Below this distance (m) from a vortex line its induced velocity is taken as zero:
// the singular self-influence on the line itself (Katz & Plotkin 10.2).
constexpr double kCore_m = 1e-9;

// Finite segment p1 -> p2, unit circulation (Katz & Plotkin eq. 10.115).
Vec3 segment(const Vec3& p1, const Vec3& p2, const Vec3& p) {
  const Vec3 r1 = p - p1, r2 = p - p2, r0 = p2 - p1;
  const Vec3 c = r1.cross(r2);
  const double c2 = c.squaredNorm();
  const double n1 = r1.norm(), n2 = r2.norm();
  if (c2 < kCore_m * kCore_m * r0.squaredNorm() || n1 < kCore_m || n2 < kCore_m) return Vec3::Zero();
  return c * (r0.dot(r1 / n1 - r2 / n2) / (4.0 * kPi * c2));
}

// Semi-infinite line from p0 along unit u, unit circulation:
// v = (u x r) / (4 pi |r| (|r| - u.r)).
Vec3 semi_infinite(const Vec3& p0, const Vec3& u, const Vec3& p) {
  const Vec3 r = p - p0;
  const double n = r.norm();
  const double den = n * (n - u.dot(r));
  if (den < kCore_m * kCore_m) return Vec3::Zero();
  return u.cross(r) / (4.0 * kPi * den);
}

const Vec3 kDownstream(-1.0, 0.0, 0.0);  // fixed wake along -x_body

// Zero-lift angle of a section at the lowest tabulated Mach, by bisection on
// [-15, 15] deg (tables are monotonic there for every shipped section).
double zero_lift_alpha(const AirfoilTable& t) {
  const double mach = t.machs().front();
  double lo = deg_to_rad(-15.0), hi = deg_to_rad(15.0);
  if (t.lookup(lo, mach).cl > 0.0 || t.lookup(hi, mach).cl < 0.0) {
    throw std::invalid_argument("airfoil '" + t.name() + "': no zero-lift angle within +-15 deg");
  }
  for (int i = 0; i < 80; ++i) {
    const double m = 0.5 * (lo + hi);
    (t.lookup(m, mach).cl > 0.0 ? hi : lo) = m;
  }
  return 0.5 * (lo + hi);
}

// Lift maximum and minimum (and their angles) of each Mach table, scanned in 0.1 deg
// steps within +-30 deg (the attached range of every shipped section is inside).
std::vector<SectionStall> stall_points(const AirfoilTable& t) {
  std::vector<SectionStall> out;
  for (double mach : t.machs()) {
    SectionStall s{-1e9, 0.0, 1e9, 0.0};
    for (int i = -300; i <= 300; ++i) {
      const double a = deg_to_rad(0.1 * i);
      const double cl = t.lookup(a, mach).cl;
      if (i >= 0 && cl > s.cl_max) { s.cl_max = cl; s.alpha_max_rad = a; }
      if (i <= 0 && cl < s.cl_min) { s.cl_min = cl; s.alpha_min_rad = a; }
    }
    out.push_back(s);
  }
  return out;
}

// The stall point at a Mach number, linear between the tables, clamped at the ends
// (as AirfoilTable::lookup does), so the lift envelope is continuous in Mach.
SectionStall stall_at(const std::vector<SectionStall>& s, const std::vector<double>& machs, double mach) {
  if (s.size() == 1 || mach <= machs.front()) return s.front();
  if (mach >= machs.back()) return s.back();
  std::size_t m = 0;
  while (m + 2 < machs.size() && mach > machs[m + 1]) ++m;
  const double t = (mach - machs[m]) / (machs[m + 1] - machs[m]);
  auto lerp = [t](double a, double b) { return a + t * (b - a); };
  return {lerp(s[m].cl_max, s[m + 1].cl_max), lerp(s[m].alpha_max_rad, s[m + 1].alpha_max_rad),
          lerp(s[m].cl_min, s[m + 1].cl_min), lerp(s[m].alpha_min_rad, s[m + 1].alpha_min_rad)};
}

}  // namespace

VortexLattice::VortexLattice(const std::vector<LiftingSurfaceParams>& surfaces) : avx2_products_(cpu_has_avx2_fma()) {
  int strip = 0;
  for (std::size_t si = 0; si < surfaces.size(); ++si) {
    const LiftingSurfaceParams& s = surfaces[si];
    if (!(s.span_m > 0.0 && s.root_chord_m > 0.0 && s.taper > 0.0) || s.panels_spanwise <= 0 ||
        s.panels_chordwise <= 0) {
      throw std::invalid_argument("lifting surface '" + s.name + "': incomplete parameters");
    }
    const bool has_controls = !s.controls.empty();
    if (has_controls && !(s.control_chord_fraction > 0.0 && s.control_chord_fraction < 1.0)) {
      throw std::invalid_argument("lifting surface '" + s.name + "': control chord fraction must be in (0, 1)");
    }
    std::vector<int> control_index;
    for (const auto& c : s.controls) {
      control_index.push_back(static_cast<int>(control_names_.size()));
      control_names_.push_back(c.name);
    }
    // Chordwise row edges (fraction of local chord): the last row is the control
    // surface when there is one, the rest equal.
    const int m = s.panels_chordwise;
    std::vector<double> xi(static_cast<std::size_t>(m) + 1);
    const double fixed = has_controls ? 1.0 - s.control_chord_fraction : 1.0;
    const int fixed_rows = has_controls ? m - 1 : m;
    if (has_controls && m < 2) throw std::invalid_argument("lifting surface '" + s.name + "': controls need >= 2 chordwise rows");
    for (int k = 0; k <= fixed_rows; ++k) xi[static_cast<std::size_t>(k)] = fixed * k / fixed_rows;
    xi[static_cast<std::size_t>(m)] = 1.0;

    airfoils_.push_back(s.airfoil);
    alpha0_.push_back(s.airfoil ? zero_lift_alpha(*s.airfoil) : 0.0);
    stall_.push_back(s.airfoil ? stall_points(*s.airfoil) : std::vector<SectionStall>{SectionStall{}});
    // The lattice lies on the zero-lift line: incidence measured from it.
    const double alpha0 = alpha0_.back();
    const double half = s.symmetric ? 0.5 * s.span_m : s.span_m;
    double area = 0.0;
    for (int side = 0; side < (s.symmetric ? 2 : 1); ++side) {
      const double mirror = side == 0 ? 1.0 : -1.0;  // 0: right (given), 1: left
      // Span direction of this half (outboard), and the geometry at span fraction eta.
      const Vec3 e_s(0.0, mirror * std::cos(s.dihedral_rad), -std::sin(s.dihedral_rad));
      auto chord_at = [&](double eta) {
        return s.elliptic ? s.root_chord_m * std::sqrt(std::max(0.0, 1.0 - eta * eta))
                          : s.root_chord_m * (1.0 - (1.0 - s.taper) * eta);
      };
      auto point = [&](double eta, double xi_c) {
        const double c = chord_at(eta);
        const double theta = s.incidence_rad - alpha0 + eta * s.tip_twist_rad;
        const Vec3 qc = s.root_quarter_chord_body_m + (eta * half) * e_s +
                        Vec3(-eta * half * std::tan(s.sweep_quarter_chord_rad), 0.0, 0.0);
        // Chord direction, leading edge to trailing edge, pitched by theta about the
        // span axis (leading edge up): aft and down.
        const Vec3 d(-std::cos(theta), 0.0, std::sin(theta));
        return Vec3(qc + ((xi_c - 0.25) * c) * d);
      };
      for (int i = 0; i < s.panels_spanwise; ++i, ++strip) {
        const double e0 = static_cast<double>(i) / s.panels_spanwise;
        const double e1 = static_cast<double>(i + 1) / s.panels_spanwise;
        const double emid = 0.5 * (e0 + e1);
        const double chord = chord_at(emid);
        const double width = (e1 - e0) * half;
        area += chord * width;
        int control = -1;
        for (std::size_t c = 0; c < s.controls.size(); ++c) {
          const auto& cs = s.controls[c];
          const bool side_ok = cs.side == ControlSurfaceParams::Side::kBoth ||
                               (cs.side == ControlSurfaceParams::Side::kRight && side == 0) ||
                               (cs.side == ControlSurfaceParams::Side::kLeft && side == 1);
          if (side_ok && emid >= cs.span_from && emid <= cs.span_to) control = control_index[c];
        }
        {
          VortexStrip st;
          st.first_panel = static_cast<int>(panels_.size());
          st.panel_count = m;
          st.surface = static_cast<int>(si);
          st.chord_m = chord;
          st.width_m = width;
          const Vec3 a0 = point(e0, 0.25), b0 = point(e1, 0.25);
          st.span_axis = (side == 0 ? (b0 - a0) : (a0 - b0)).normalized();
          st.chord_dir = (0.5 * (point(e0, 1.0) + point(e1, 1.0)) - 0.5 * (point(e0, 0.0) + point(e1, 0.0))).normalized();
          st.normal = st.chord_dir.cross(st.span_axis).normalized();
          strips_.push_back(st);
        }
        for (int k = 0; k < m; ++k) {
          const double x0 = xi[static_cast<std::size_t>(k)], x1 = xi[static_cast<std::size_t>(k) + 1];
          const double xb = x0 + 0.25 * (x1 - x0), xc = x0 + 0.75 * (x1 - x0);
          VortexPanel p;
          // Vortex direction: toward +y on both halves (outboard on the right,
          // inboard on the left), so positive circulation lifts.
          Vec3 inner = point(e0, xb), outer = point(e1, xb);
          p.a = side == 0 ? inner : outer;
          p.b = side == 0 ? outer : inner;
          p.control_point = 0.5 * (point(e0, xc) + point(e1, xc));
          const Vec3 l = (p.b - p.a).normalized();
          const Vec3 chord_dir = (0.5 * (point(e0, x1) + point(e1, x1)) - 0.5 * (point(e0, x0) + point(e1, x0))).normalized();
          p.normal = chord_dir.cross(l).normalized();
          p.normal_rate = l.cross(p.normal);
          p.surface = static_cast<int>(si);
          p.strip = strip;
          p.control = (k == m - 1) ? control : -1;
          p.chord_m = chord;
          p.strip_width_m = width;
          panels_.push_back(p);
        }
      }
    }
    areas_.push_back(area);
  }
  // The ground image's trailing legs (ground_image_velocities): each strip's lumped
  // horseshoe leaves legs at its first bound vortex's ends, +Gamma at b and -Gamma at a;
  // where neighbouring strips share an end the two legs are one line of the net strength.
  // Where the image is read: each strip's first bound midpoint, by component (padded to a
  // multiple of four for the AVX2 kernel).
  const std::size_t padded_strips = (strips_.size() + 3) / 4 * 4;
  image_x_.assign(padded_strips, 0.0);
  image_y_.assign(padded_strips, 0.0);
  image_z_.assign(padded_strips, 0.0);
  for (std::size_t si = 0; si < strips_.size(); ++si) {
    const VortexPanel& p0 = panels_[static_cast<std::size_t>(strips_[si].first_panel)];
    const Vec3 mid = 0.5 * (p0.a + p0.b);
    image_x_[si] = mid.x();
    image_y_[si] = mid.y();
    image_z_[si] = mid.z();
    for (const auto& [point, sign] : {std::pair{p0.a, -1.0}, std::pair{p0.b, 1.0}}) {
      auto it = std::find_if(trailing_nodes_.begin(), trailing_nodes_.end(), [&](const TrailingNode& t) {
        return t.count < 2 && (t.point - point).norm() < 1e-9;
      });
      if (it == trailing_nodes_.end()) {
        trailing_nodes_.push_back({point, {static_cast<int>(si), 0}, {sign, 0.0}, 1});
      } else {
        it->strip[1] = static_cast<int>(si);
        it->sign[1] = sign;
        it->count = 2;
      }
    }
  }

  const int n = panel_count();
  Eigen::MatrixXd a0(n, n), b(n, n);
  w_n_.resize(n, n);
  w_m_.resize(n, n);
  Eigen::Matrix<double, Eigen::Dynamic, 6> n6(n, 6);
  for (int i = 0; i < n; ++i) {
    const VortexPanel& pi = panels_[static_cast<std::size_t>(i)];
    const Vec3 mid = 0.5 * (pi.a + pi.b);
    // r_i = -(V - omega x p_i) . n0_i = -n0_i . V + (p_i x n0_i) . omega
    n6.block<1, 3>(i, 0) = -pi.normal.transpose();
    n6.block<1, 3>(i, 3) = pi.control_point.cross(pi.normal).transpose();
    for (int j = 0; j < n; ++j) {
      const Vec3 w = horseshoe_velocity(j, pi.control_point);
      a0(i, j) = w.dot(pi.normal);
      b(i, j) = w.dot(pi.normal_rate);
      // At the bound midpoints only the trailing legs and the other panels' bound
      // vortices induce (a vortex does not move itself).
      const Vec3 wm = horseshoe_velocity(j, mid);
      w_n_(i, j) = wm.dot(pi.normal);
      w_m_(i, j) = wm.dot(pi.normal_rate);
    }
  }
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(a0);
  a0_inv_ = lu.inverse();
  p6_ = a0_inv_ * n6;
  w_n_p6_ = w_n_ * p6_;
  w_m_p6_ = w_m_ * p6_;
  for (int i = 0; i < n; ++i) {
    if (panels_[static_cast<std::size_t>(i)].control >= 0) control_rows_.push_back(i);
  }
  column_index_.resize(static_cast<std::size_t>(std::max(n, 6)));
  for (std::size_t j = 0; j < column_index_.size(); ++j) column_index_[j] = static_cast<int>(j);
  for (const VortexPanel& p : panels_) {
    bound_mid_.push_back(0.5 * (p.a + p.b));
    bound_vector_.push_back(p.b - p.a);
  }
  for (auto& c : bound_components_) c.assign(static_cast<std::size_t>((n + 3) / 4 * 4), 0.0);
  for (std::size_t i = 0; i < panels_.size(); ++i) {
    const Vec3* parts[4] = {&bound_mid_[i], &bound_vector_[i], &panels_[i].normal, &panels_[i].normal_rate};
    for (int v = 0; v < 4; ++v) {
      for (int c = 0; c < 3; ++c) bound_components_[3 * v + c][i] = (*parts[v])[c];
    }
  }
  const int k = static_cast<int>(control_rows_.size());
  b_s_.resize(k, n);
  h_.resize(n, k);
  for (int r = 0; r < k; ++r) {
    b_s_.row(r) = b.row(control_rows_[static_cast<std::size_t>(r)]);
    h_.col(r) = a0_inv_.col(control_rows_[static_cast<std::size_t>(r)]);
  }
  g_ = b_s_ * h_;
  bs_p6_ = b_s_ * p6_;
  // q_S = -(V - omega x p_i) . m_i = M6_i q, M6_i = [-m_i, p_i x m_i] (m_i = l_i x n0_i).
  d6_ = bs_p6_;
  for (int r = 0; r < k; ++r) {
    const VortexPanel& p = panels_[static_cast<std::size_t>(control_rows_[static_cast<std::size_t>(r)])];
    d6_.block<1, 3>(r, 0) += p.normal_rate.transpose();
    d6_.block<1, 3>(r, 3) -= p.control_point.cross(p.normal_rate).transpose();
  }
  w_n_h_ = w_n_ * h_;
  w_m_h_ = w_m_ * h_;
  Eigen::Matrix<double, Eigen::Dynamic, 9> r9(n, 9);
  for (int i = 0; i < n; ++i) {
    const VortexPanel& p = panels_[static_cast<std::size_t>(i)];
    for (int a = 0; a < 3; ++a) {
      for (int b2 = 0; b2 < 3; ++b2) r9(i, 3 * a + b2) = -p.normal(a) * p.control_point(b2);
    }
  }
  y9_ = a0_inv_ * r9;
  w_n_y9_ = w_n_ * y9_;
  w_m_y9_ = w_m_ * y9_;
  bs_y9_ = b_s_ * y9_;
}

void VortexLattice::ground_image_velocities(const Eigen::VectorXd& gamma, const Vec3& n_down_body, double height_m,
                                            double weight, std::span<Vec3> out) const {
  if (static_cast<int>(out.size()) != panel_count() || gamma.size() != panel_count()) {
    throw std::invalid_argument("vortex lattice: ground image needs one circulation and one output per panel");
  }
  const Vec3& n = n_down_body;
  const Vec3 leg = kDownstream - (2.0 * n.dot(kDownstream)) * n;  // the mirrored wake direction
  auto strip_gamma = [&](int s) {
    const VortexStrip& st = strips_[static_cast<std::size_t>(s)];
    double g = 0.0;
    for (int q = 0; q < st.panel_count; ++q) g += gamma[st.first_panel + q];
    return g;
  };
  // A trailing node's image line: the net trailing circulation leaving the point, reversed in
  // the image, from the mirrored point; false where there is none.
  auto image_line = [&](const TrailingNode& node, Vec3& p, double& strength) {
    double g = 0.0;
    for (int c = 0; c < node.count; ++c) g += node.sign[c] * strip_gamma(node.strip[c]);
    if (g == 0.0) return false;
    p = node.point + (2.0 * (height_m - n.dot(node.point))) * n;
    strength = -weight * g;
    return true;
  };
  for (const VortexStrip& t : strips_) out[static_cast<std::size_t>(t.first_panel)] = Vec3::Zero();
  // In AVX2 four strips at a time (lattice_columns.h), the lines gathered on the stack: up to
  // kImageLines of them and as many strips (the paper's lattice: 84 lines, 80 strips).
  constexpr std::size_t kImageLines = 256;
  if (weight != 0.0 && avx2_products_ && trailing_nodes_.size() <= kImageLines && image_x_.size() <= kImageLines) {
    alignas(32) double px[kImageLines], py[kImageLines], pz[kImageLines], strength[kImageLines];
    int lines = 0;
    for (const TrailingNode& node : trailing_nodes_) {
      Vec3 p;
      if (!image_line(node, p, strength[lines])) continue;
      px[lines] = p.x();
      py[lines] = p.y();
      pz[lines++] = p.z();
    }
    alignas(32) double vx[kImageLines], vy[kImageLines], vz[kImageLines];
    semi_infinite_lines_avx2(image_x_.data(), image_y_.data(), image_z_.data(), static_cast<int>(image_x_.size()), px,
                             py, pz, strength, lines, leg.x(), leg.y(), leg.z(), kCore_m * kCore_m, vx, vy, vz);
    for (std::size_t t = 0; t < strips_.size(); ++t) {
      out[static_cast<std::size_t>(strips_[t].first_panel)] = Vec3(vx[t], vy[t], vz[t]);
    }
  } else if (weight != 0.0) {
    for (const TrailingNode& node : trailing_nodes_) {
      Vec3 p;
      double strength = 0.0;
      if (!image_line(node, p, strength)) continue;
      for (std::size_t t = 0; t < strips_.size(); ++t) {
        const Vec3 q(image_x_[t], image_y_[t], image_z_[t]);
        out[static_cast<std::size_t>(strips_[t].first_panel)] += strength * semi_infinite(p, leg, q);
      }
    }
  }
  for (const VortexStrip& t : strips_) {
    for (int q = 1; q < t.panel_count; ++q) {
      out[static_cast<std::size_t>(t.first_panel + q)] = out[static_cast<std::size_t>(t.first_panel)];
    }
  }
}

Vec3 VortexLattice::horseshoe_velocity(int j, const Vec3& p) const {
  const VortexPanel& v = panels_[static_cast<std::size_t>(j)];
  return segment(v.a, v.b, p) + semi_infinite(v.b, kDownstream, p) - semi_infinite(v.a, kDownstream, p);
}

VortexLatticeOutput VortexLattice::make_output() const {
  VortexLatticeOutput o;
  o.gamma = Eigen::VectorXd::Zero(panel_count());
  o.panel_force_body_n.assign(panels_.size(), Vec3::Zero());
  o.strip_alpha_e_rad.assign(strips_.size(), 0.0);
  return o;
}

VortexLattice::Workspace VortexLattice::make_workspace() const {
  const int n = panel_count(), k = static_cast<int>(control_rows_.size());
  Workspace w;
  w.y = w.v_n = w.v_m = Eigen::VectorXd::Zero(n);
  w.q.setZero();
  w.r_ext = w.y_ext = w.v_n_ext = w.v_m_ext = Eigen::VectorXd::Zero(n);
  w.bs_ext = Eigen::VectorXd::Zero(k);
  w.vy = Eigen::VectorXd::Zero(k);
  w.sin_d = Eigen::VectorXd::Zero(k);
  w.z6.setZero(k, 6);
  w.s_d6.setZero(k, 6);
  w.y6.setZero(n, 6);
  w.v_n6.setZero(n, 6);
  w.v_m6.setZero(n, 6);
  w.y_ext_d = w.v_n_ext_d = w.v_m_ext_d = Eigen::VectorXd::Zero(n);
  w.y_ext_g = w.v_n_ext_g = w.v_m_ext_g = Eigen::VectorXd::Zero(n);
  w.bs_ext_g = Eigen::VectorXd::Zero(k);
  w.strip_flow.assign(strips_.size(), StripFlow{});
  w.scaled_panels = Eigen::VectorXi::Zero(n);
  w.dgamma = Eigen::VectorXd::Zero(n);
  w.z = Eigen::VectorXd::Zero(k);
  w.deflections = Eigen::VectorXd::Zero(control_count());
  w.capacitance = Eigen::MatrixXd::Identity(k, k);
  w.lu = Eigen::PartialPivLU<Eigen::MatrixXd>(k);
  w.lu_pivots.assign(static_cast<std::size_t>(k), 0);
  w.external_columns = Eigen::VectorXi::Zero(n);
  w.kj_live.assign(static_cast<std::size_t>(n), 0.0);
  w.kj_external.assign(static_cast<std::size_t>(n), Vec3::Zero());
  return w;
}

void VortexLattice::use_avx2_products(bool on) {
  if (on && !cpu_has_avx2_fma()) {
    throw std::invalid_argument("vortex lattice: no AVX2 products: the CPU has no AVX2 and FMA");
  }
  avx2_products_ = on;
}

VortexLattice::StripFlow VortexLattice::strip_flow(const VortexStrip& st, const Vec3& u_full,
                                                   double speed_of_sound_mps) const {
  constexpr double kBlend_rad = 10.0 * kPi / 180.0;
  StripFlow sf;
  sf.u_full = u_full;
  const AirfoilTable* af = airfoils_[static_cast<std::size_t>(st.surface)].get();
  if (af == nullptr) return sf;
  sf.u_plane = u_full - u_full.dot(st.span_axis) * st.span_axis;  // in the section's plane
  sf.speed = sf.u_plane.norm();
  if (sf.speed <= 1e-9) return sf;
  sf.mach = sf.speed / speed_of_sound_mps;
  const SectionStall ss = stall_at(stall_[static_cast<std::size_t>(st.surface)], af->machs(), sf.mach);
  const double a0 = alpha0_[static_cast<std::size_t>(st.surface)];
  // fast_atan2: within 1e-13 rad of std::atan2 for a seventh of its instructions; the weight
  // and the section lookups are continuous in alpha, so the loads move by rounding only.
  const double alpha = fast_atan2(sf.u_plane.dot(st.normal), sf.u_plane.dot(st.chord_dir)) + a0;  // chord line
  sf.alpha_rad = alpha;
  double w = 0.0;
  if (alpha > ss.alpha_max_rad) w = (alpha - ss.alpha_max_rad) / kBlend_rad;
  if (alpha < ss.alpha_min_rad) w = (ss.alpha_min_rad - alpha) / kBlend_rad;
  if (std::abs(alpha) > 0.5 * kPi) w = 1.0;  // flow from the trailing edge
  sf.weight = std::min(w, 1.0);
  return sf;
}

// gamma = Y6 q + y_ext and the two induced components likewise (header: the q-parts).
void VortexLattice::q_parts(const Matrix6& y6, const Matrix6& v_n6, const Matrix6& v_m6, const Eigen::VectorXd& y_ext,
                            const Eigen::VectorXd& v_n_ext, const Eigen::VectorXd& v_m_ext, Workspace& ws) const {
  if (avx2_products_) {
    const int n = panel_count();
    const std::span<const int> six(column_index_.data(), 6);
    ws.y = y_ext;
    add_columns_avx2(y6.data(), y6.outerStride(), n, six, ws.q.data(), ws.y.data());
    ws.v_n = v_n_ext;
    ws.v_m = v_m_ext;
    add_lattice_columns_avx2(v_n6.data(), v_m6.data(), v_n6.outerStride(), n, six, ws.q.data(), ws.v_n.data(),
                             ws.v_m.data());
  } else {
    ws.y.noalias() = y6 * ws.q;
    ws.y += y_ext;
    ws.v_n.noalias() = v_n6 * ws.q;
    ws.v_n += v_n_ext;
    ws.v_m.noalias() = v_m6 * ws.q;
    ws.v_m += v_m_ext;
  }
}

void VortexLattice::evaluate(const VortexLatticeInput& in, Workspace& ws,
                             VortexLatticeOutput& out) const {
  const int n = panel_count(), k = static_cast<int>(control_rows_.size());
  if (static_cast<int>(in.deflection_rad.size()) != control_count()) {
    throw std::invalid_argument("vortex lattice: expected " + std::to_string(control_count()) +
                                " control deflections");
  }
  const bool ext = !in.vel_external_body_mps.empty();
  if (ext && static_cast<int>(in.vel_external_body_mps.size()) != n) {
    throw std::invalid_argument("vortex lattice: vel_external_body_mps needs one entry per panel");
  }
  const Mat3& G = in.wind_gradient_body_per_s;
  const bool graded = !G.isZero(0.0);
  auto onset = [&](const Vec3& p, int i) {
    Vec3 u = in.vel_air_body_mps - in.omega_body_radps.cross(p);
    if (ext) u += in.vel_external_body_mps[static_cast<std::size_t>(i)];
    if (graded) u += G * panels_[static_cast<std::size_t>(i)].control_point;
    return u;
  };
  // Flow tangency at the undeflected normals: A0 gamma = r = N6 q + r_ext (header).
  // The external part, kept while r_ext stays the same.
  bool same_external = ws.valid_external;
  for (int i = 0; i < n; ++i) {
    const double r = ext ? -in.vel_external_body_mps[static_cast<std::size_t>(i)].dot(
                               panels_[static_cast<std::size_t>(i)].normal)
                         : 0.0;
    if (!(r == ws.r_ext[i])) same_external = false;
    ws.r_ext[i] = r;
  }
  if (!same_external) {
    ws.y_ext.setZero();
    if (avx2_products_) {
      int reached = 0;
      for (int j = 0; j < n; ++j) {
        if (ws.r_ext[j] != 0.0) ws.external_columns[reached++] = j;
      }
      const std::span<const int> all(column_index_.data(), static_cast<std::size_t>(n));
      add_columns_avx2(a0_inv_.data(), a0_inv_.outerStride(), n,
                       std::span<const int>(ws.external_columns.data(), static_cast<std::size_t>(reached)),
                       ws.r_ext.data(), ws.y_ext.data());
      ws.v_n_ext.setZero();
      ws.v_m_ext.setZero();
      add_lattice_columns_avx2(w_n_.data(), w_m_.data(), w_n_.outerStride(), n, all, ws.y_ext.data(),
                               ws.v_n_ext.data(), ws.v_m_ext.data());
      ws.bs_ext.setZero();
      add_columns_avx2(b_s_.data(), b_s_.outerStride(), k, all, ws.y_ext.data(), ws.bs_ext.data());
    } else {
      for (int j = 0; j < n; ++j) {
        if (ws.r_ext[j] != 0.0) ws.y_ext += a0_inv_.col(j) * ws.r_ext[j];
      }
      ws.v_n_ext.noalias() = w_n_ * ws.y_ext;
      ws.v_m_ext.noalias() = w_m_ * ws.y_ext;
      ws.bs_ext.noalias() = b_s_ * ws.y_ext;
    }
    ws.valid_external = true;
    ws.ext_d_valid = false;  // the deflected rows' part was for another external field
  }
  // The external part with the gradient's (the wind_gradient input, header).
  const Eigen::VectorXd* y_ext = &ws.y_ext;
  const Eigen::VectorXd* v_n_ext = &ws.v_n_ext;
  const Eigen::VectorXd* v_m_ext = &ws.v_m_ext;
  const Eigen::VectorXd* bs_ext = &ws.bs_ext;
  if (graded) {
    Eigen::Matrix<double, 9, 1> g;
    g << G(0, 0), G(0, 1), G(0, 2), G(1, 0), G(1, 1), G(1, 2), G(2, 0), G(2, 1), G(2, 2);
    ws.y_ext_g = ws.y_ext;
    ws.y_ext_g.noalias() += y9_ * g;
    ws.v_n_ext_g = ws.v_n_ext;
    ws.v_n_ext_g.noalias() += w_n_y9_ * g;
    ws.v_m_ext_g = ws.v_m_ext;
    ws.v_m_ext_g.noalias() += w_m_y9_ * g;
    ws.bs_ext_g = ws.bs_ext;
    ws.bs_ext_g.noalias() += bs_y9_ * g;
    y_ext = &ws.y_ext_g;
    v_n_ext = &ws.v_n_ext_g;
    v_m_ext = &ws.v_m_ext_g;
    bs_ext = &ws.bs_ext_g;
  }
  ws.q << in.vel_air_body_mps, in.omega_body_radps;
  bool deflected = false;
  for (double d : in.deflection_rad) deflected = deflected || d != 0.0;
  if (deflected && k > 0) {
    // Deflected rows: the right-hand side also turns with the normal,
    // r_i(d) = cos d r_i - sin d (u . l x n0), so A(d) gamma = r(d) with
    // A(d) = A0 + E_S V; handled by Woodbury (see the header). The deflected right-hand
    // side is r + E_S dr, dr = (c - 1) r_S + s q_S; with V y = (c - 1) r_S + s B_S y,
    // Woodbury gives gamma = y - H C^-1 (V y - dr) and V y - dr = s (B_S y - q_S),
    // where B_S y - q_S = D6 q + f: D6 = B_S P6 - M6 (q_S = M6 q - u_ext . m),
    // f = B_S y_ext + u_ext . m. So z = C^-1 s (D6 q + f) = Z6 q + z_f, and gamma and
    // the induced velocities are again n x 6 matrices times q plus the external part,
    // kept while the deflections (and the external field) stay.
    bool same_deflections = ws.valid_capacitance && ws.capacitance_avx2 == avx2_products_;
    for (int c = 0; c < control_count(); ++c) {
      if (!(ws.deflections[c] == in.deflection_rad[static_cast<std::size_t>(c)])) same_deflections = false;
      ws.deflections[c] = in.deflection_rad[static_cast<std::size_t>(c)];
    }
    if (!same_deflections) {
      for (int r = 0; r < k; ++r) {
        const int i = control_rows_[static_cast<std::size_t>(r)];
        const double d = in.deflection_rad[static_cast<std::size_t>(panels_[static_cast<std::size_t>(i)].control)];
        const double c = std::cos(d), s = std::sin(d);
        ws.sin_d[r] = s;
        for (int q = 0; q < k; ++q) ws.capacitance(r, q) = s * g_(r, q) + (r == q ? c : 0.0);
      }
      ws.s_d6.noalias() = ws.sin_d.asDiagonal() * d6_;
      ws.y6 = p6_;
      ws.v_n6 = w_n_p6_;
      ws.v_m6 = w_m_p6_;
      if (avx2_products_) {
        // A singular capacitance (never seen) gives non-finite circulations on either path,
        // which the simulation's divergence guard stops.
        lu_factor_avx2(ws.capacitance.data(), ws.capacitance.outerStride(), k, ws.lu_pivots.data());
        ws.z6 = ws.s_d6;
        lu_solve_avx2(ws.capacitance.data(), ws.capacitance.outerStride(), k, ws.lu_pivots.data(), ws.z6.data(),
                      ws.z6.outerStride(), 6);
        subtract_product_6_avx2(h_.data(), h_.outerStride(), n, k, ws.z6.data(), ws.z6.outerStride(), ws.y6.data(),
                                ws.y6.outerStride());
        subtract_product_6_avx2(w_n_h_.data(), w_n_h_.outerStride(), n, k, ws.z6.data(), ws.z6.outerStride(),
                                ws.v_n6.data(), ws.v_n6.outerStride());
        subtract_product_6_avx2(w_m_h_.data(), w_m_h_.outerStride(), n, k, ws.z6.data(), ws.z6.outerStride(),
                                ws.v_m6.data(), ws.v_m6.outerStride());
      } else {
        ws.lu.compute(ws.capacitance);
        ws.z6 = ws.lu.solve(ws.s_d6);
        ws.y6.noalias() -= h_ * ws.z6;
        ws.v_n6.noalias() -= w_n_h_ * ws.z6;
        ws.v_m6.noalias() -= w_m_h_ * ws.z6;
      }
      ws.valid_capacitance = true;
      ws.capacitance_avx2 = avx2_products_;
    }
    if (!same_deflections || !ws.ext_d_valid || graded || ws.ext_d_graded) {
      for (int r = 0; r < k; ++r) {
        const int i = control_rows_[static_cast<std::size_t>(r)];
        const VortexPanel& p = panels_[static_cast<std::size_t>(i)];
        double u_m = ext ? in.vel_external_body_mps[static_cast<std::size_t>(i)].dot(p.normal_rate) : 0.0;
        if (graded) u_m += (G * p.control_point).dot(p.normal_rate);
        ws.vy[r] = ws.sin_d[r] * ((*bs_ext)[r] + u_m);
      }
      if (avx2_products_) {
        ws.z = ws.vy;
        lu_solve_avx2(ws.capacitance.data(), ws.capacitance.outerStride(), k, ws.lu_pivots.data(), ws.z.data(),
                      ws.z.size(), 1);
      } else {
        ws.z = ws.lu.solve(ws.vy);
      }
      ws.y_ext_d = *y_ext;
      ws.y_ext_d.noalias() -= h_ * ws.z;
      ws.v_n_ext_d = *v_n_ext;
      ws.v_n_ext_d.noalias() -= w_n_h_ * ws.z;
      ws.v_m_ext_d = *v_m_ext;
      ws.v_m_ext_d.noalias() -= w_m_h_ * ws.z;
      ws.ext_d_valid = true;
      ws.ext_d_graded = graded;  // a gradient's part holds for this call only
    }
    q_parts(ws.y6, ws.v_n6, ws.v_m6, ws.y_ext_d, ws.v_n_ext_d, ws.v_m_ext_d, ws);
  } else {
    q_parts(p6_, w_n_p6_, w_m_p6_, *y_ext, *v_n_ext, *v_m_ext, ws);
  }
  out.gamma = ws.y;

  // Each strip's weight of plain strip theory (header; from the onset flow alone).
  // The panels of strips at weight 1 carry no lattice force: their induced velocities
  // are not needed.
  int active = 0;
  for (std::size_t si = 0; si < strips_.size(); ++si) {
    const VortexStrip& st = strips_[si];
    StripFlow& sf = ws.strip_flow[si];
    sf = strip_flow(st, onset(bound_mid_[static_cast<std::size_t>(st.first_panel)], st.first_panel),
                    in.speed_of_sound_mps);
    if (sf.weight < 1.0) active += st.panel_count;
  }

  // Strip correction from the section tables (see the header).
  int scaled = 0;
  for (std::size_t si = 0; si < strips_.size(); ++si) {
    const VortexStrip& st = strips_[si];
    const AirfoilTable* af = airfoils_[static_cast<std::size_t>(st.surface)].get();
    const double speed = ws.strip_flow[si].u_full.norm();
    double gamma_sum = 0.0;
    for (int q = 0; q < st.panel_count; ++q) gamma_sum += out.gamma[st.first_panel + q];
    const double alpha_e = speed > 0.0 ? 2.0 * gamma_sum / (speed * st.chord_m) / (2.0 * kPi) : 0.0;
    out.strip_alpha_e_rad[si] = alpha_e;
    if (af == nullptr || speed <= 0.0) continue;
    const double a0 = alpha0_[static_cast<std::size_t>(st.surface)];
    const double mach = speed / in.speed_of_sound_mps;
    // The section's lift envelope: CLmax up to the stall angle, the table beyond it
    // (and the same on the negative side); the strip keeps the lattice's lift while
    // under it.
    const SectionStall ss = stall_at(stall_[static_cast<std::size_t>(st.surface)], af->machs(), mach);
    const double alpha = a0 + alpha_e;
    double cap;
    if (alpha_e >= 0.0) {
      cap = alpha <= ss.alpha_max_rad ? ss.cl_max : af->lookup(alpha, mach).cl;
    } else {
      cap = alpha >= ss.alpha_min_rad ? ss.cl_min : af->lookup(alpha, mach).cl;
    }
    const double cl_pot = 2.0 * kPi * alpha_e;
    const double scale = std::abs(cl_pot) > std::abs(cap) || cap * cl_pot < 0.0 ? cap / cl_pot : 1.0;
    if (scale == 1.0) continue;
    for (int q = 0; q < st.panel_count; ++q) {
      const int j = st.first_panel + q;
      ws.dgamma[j] = (scale - 1.0) * out.gamma[j];
      ws.scaled_panels[scaled++] = j;
      out.gamma[j] *= scale;
    }
  }
  // What the scaled circulations change in the induced velocities: column by column
  // for a few, one product when many are scaled (a stalled wing), and only where a
  // lattice force is still wanted: the rows of the runs of strips under weight 1 (in the
  // hover and on the ground most of the wing is in plain strip theory). Each row's sum is
  // the same as in the whole product (Eigen's column-major kernel sums a row over the
  // same blocks of columns whatever rows it is given), so this is exact to the bit.
  // With AVX2 (lattice_columns.h) the scaled columns only, sixteen rows at a time, fused:
  // the same sums rounded differently.
  if (scaled > 0 && active > 0) {
    const std::span<const int> columns(ws.scaled_panels.data(), static_cast<std::size_t>(scaled));
    for (std::size_t si = 0; si < strips_.size();) {
      if (ws.strip_flow[si].weight >= 1.0) {
        ++si;
        continue;
      }
      const int r0 = strips_[si].first_panel;
      int r1 = r0;
      for (; si < strips_.size() && ws.strip_flow[si].weight < 1.0 && strips_[si].first_panel == r1; ++si) {
        r1 += strips_[si].panel_count;
      }
      const int rows = r1 - r0;
      if (avx2_products_) {
        add_lattice_columns_avx2(w_n_.data() + r0, w_m_.data() + r0, w_n_.outerStride(), rows, columns,
                                 ws.dgamma.data(), ws.v_n.data() + r0, ws.v_m.data() + r0);
      } else if (8 * scaled > n) {  // many scaled: one product
        ws.v_n.segment(r0, rows).noalias() += w_n_.middleRows(r0, rows) * ws.dgamma;
        ws.v_m.segment(r0, rows).noalias() += w_m_.middleRows(r0, rows) * ws.dgamma;
      } else {
        for (int a = 0; a < scaled; ++a) {
          const int j = ws.scaled_panels[a];
          ws.v_n.segment(r0, rows) += w_n_.col(j).segment(r0, rows) * ws.dgamma[j];
          ws.v_m.segment(r0, rows) += w_m_.col(j).segment(r0, rows) * ws.dgamma[j];
        }
      }
    }
  }
  for (int a = 0; a < scaled; ++a) ws.dgamma[ws.scaled_panels[a]] = 0.0;

  // Kutta-Joukowski at each bound midpoint with the local velocity (of the induced
  // part only the components normal to the vortex count, see the header).
  out.force_body_n.setZero();
  out.moment_body_nm.setZero();
  out.profile_force_body_n.setZero();
  if (avx2_products_ && n > 0) {
    for (int i = 0; i < n; ++i) {  // live where the scalar loop below does not skip
      const double w = ws.strip_flow[static_cast<std::size_t>(panels_[static_cast<std::size_t>(i)].strip)].weight;
      ws.kj_live[static_cast<std::size_t>(i)] = w >= 1.0 ? 0.0 : 1.0;
    }
    static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3s are read as consecutive doubles");
    const double* u_ext = ext ? in.vel_external_body_mps.data()->data() : nullptr;
    if (graded) {  // the gradient's part with the external velocity (onset above)
      for (int i = 0; i < n; ++i) {
        const auto iu = static_cast<std::size_t>(i);
        ws.kj_external[iu] = (ext ? in.vel_external_body_mps[iu] : Vec3::Zero()) + G * panels_[iu].control_point;
      }
      u_ext = ws.kj_external.data()->data();
    }
    const BoundVortexArrays b{bound_components_[0].data(), bound_components_[1].data(), bound_components_[2].data(),
                              bound_components_[3].data(), bound_components_[4].data(), bound_components_[5].data(),
                              bound_components_[6].data(), bound_components_[7].data(), bound_components_[8].data(),
                              bound_components_[9].data(), bound_components_[10].data(), bound_components_[11].data()};
    kutta_joukowski_avx2(b, n, in.vel_air_body_mps.data(), in.omega_body_radps.data(), in.density_kgpm3,
                         out.gamma.data(), ws.v_n.data(), ws.v_m.data(), ws.kj_live.data(), u_ext,
                         out.panel_force_body_n.data()->data(), out.force_body_n.data(), out.moment_body_nm.data());
  }
  for (int i = 0; i < n && !avx2_products_; ++i) {
    const VortexPanel& p = panels_[static_cast<std::size_t>(i)];
    if (ws.strip_flow[static_cast<std::size_t>(p.strip)].weight >= 1.0) {
      out.panel_force_body_n[static_cast<std::size_t>(i)].setZero();
      continue;
    }
    const Vec3& mid = bound_mid_[static_cast<std::size_t>(i)];
    const Vec3 v = onset(mid, i) + ws.v_n[i] * p.normal + ws.v_m[i] * p.normal_rate;
    const Vec3 f = (in.density_kgpm3 * out.gamma[i]) * v.cross(bound_vector_[static_cast<std::size_t>(i)]);
    out.panel_force_body_n[static_cast<std::size_t>(i)] = f;
    out.force_body_n += f;
    out.moment_body_nm += mid.cross(f);
  }
  // Per strip: profile drag along the onset flow at the strip's first bound-vortex
  // midpoint, then, beyond the attached range, the blend into strip theory (header).
  for (std::size_t si = 0; si < strips_.size(); ++si) {
    const VortexStrip& st = strips_[si];
    const AirfoilTable* af = airfoils_[static_cast<std::size_t>(st.surface)].get();
    if (af == nullptr) continue;
    const Vec3& mid = bound_mid_[static_cast<std::size_t>(st.first_panel)];
    const StripFlow& sf = ws.strip_flow[si];
    const Vec3& u_full = sf.u_full;
    const double a0 = alpha0_[static_cast<std::size_t>(st.surface)];
    const double full_speed = u_full.norm();
    if (full_speed <= 0.0) continue;
    const double cd = af->lookup(a0 + out.strip_alpha_e_rad[si], full_speed / in.speed_of_sound_mps).cd;
    const Vec3 f = (0.5 * in.density_kgpm3 * full_speed * cd * st.chord_m * st.width_m) * u_full;
    out.panel_force_body_n[static_cast<std::size_t>(st.first_panel)] += f;
    out.profile_force_body_n += f;
    out.force_body_n += f;
    out.moment_body_nm += mid.cross(f);

    const double w = sf.weight, speed = sf.speed, mach = sf.mach, alpha = sf.alpha_rad;
    const Vec3& u = sf.u_plane;
    if (w <= 0.0) continue;
    const SectionCoefficients c = af->lookup(alpha, mach);
    const Vec3 e_drag = u / speed;
    const Vec3 e_lift = u.cross(st.span_axis).normalized();
    const Vec3 f_strip = (0.5 * in.density_kgpm3 * speed * speed * st.chord_m * st.width_m) *
                         (c.cl * e_lift + c.cd * e_drag);
    Vec3 f_lattice = Vec3::Zero();
    for (int q = 0; q < st.panel_count; ++q) {
      f_lattice += out.panel_force_body_n[static_cast<std::size_t>(st.first_panel + q)];
    }
    const Vec3 df = w * (f_strip - f_lattice);
    out.panel_force_body_n[static_cast<std::size_t>(st.first_panel)] += df;
    out.force_body_n += df;
    out.moment_body_nm += mid.cross(df);
  }
}

}  // namespace evtol
