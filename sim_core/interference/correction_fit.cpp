#include "sim_core/interference/correction_fit.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <stdexcept>

#include <Eigen/LU>

#include "common/config_node.h"
#include "sim_core/math/units.h"

namespace evtol {
namespace {

Vec3 vec3(const ConfigNode& n) {
  const auto v = n.as_doubles();
  if (v.size() != 3) n.fail("expected [x, y, z]");
  return Vec3(v[0], v[1], v[2]);
}

Vec3 unit(const ConfigNode& n) {
  const Vec3 v = vec3(n);
  if (std::abs(v.norm() - 1.0) > 1e-6) n.fail("must be a unit vector");
  return v;
}

std::vector<Vec3> vec3_list(const ConfigNode& n) {
  std::vector<Vec3> out;
  for (const ConfigNode& e : n.elements()) out.push_back(vec3(e));
  return out;
}

Slipstream wake_for(const SlipstreamModel& model, const SlipstreamReference& ref, const SlipstreamReferenceCase& c,
                    double ka, double kt) {
  SlipstreamInput in;
  in.normal_body = Vec3::UnitZ();  // hub axes: the rotor pushes air along +z_hub
  in.spin_body = Vec3::UnitZ();    // sense only sets the swirl's sign; the fit sees both
  in.vel_air_hub_body_mps = c.vel_air_hub_mps;
  in.induced_mps = c.induced_mps;
  in.torque_nm = c.torque_nm;
  in.density_kgpm3 = c.density_kgpm3;
  in.radius_m = ref.radius_m;
  in.axial_scale = ka;
  in.tangential_scale = kt;
  return Slipstream(model, in);
}

StripLoads model_loads(const SlipstreamModel& model, const SlipstreamReference& ref, const SlipstreamReferenceCase& c,
                       double ka, double kt) {
  const Slipstream w = wake_for(model, ref, c, ka, kt);
  std::vector<Vec3> v;
  for (const Vec3& p : c.points_hub_m) v.push_back(w.velocity_body(p));
  return strip_loads(ref, c, v);
}

}  // namespace

SlipstreamReference load_slipstream_reference(const std::string& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  MapReader top(root);
  MapReader m(top.required("slipstream_reference"));
  SlipstreamReference r;
  r.rotor = m.required_string("rotor");
  r.source = m.required_string("source");
  r.radius_m = m.positive("radius_m");
  {
    MapReader w(m.required("wing"));
    r.chord_m = w.positive("chord_m");
    r.chord_hub = unit(w.required("chord_hub"));
    r.lift_hub = unit(w.required("lift_hub"));
    if (std::abs(r.chord_hub.dot(r.lift_hub)) > 1e-6) w.required("lift_hub").fail("must be normal to chord_hub");
    w.finish();
  }
  const ConfigNode cases = m.required("cases");
  for (const ConfigNode& cn : cases.elements()) {
    MapReader c(cn);
    SlipstreamReferenceCase k;
    k.tilt_rad = deg_to_rad(c.required_double("tilt_deg"));
    k.mu = c.non_negative("mu");
    k.alpha_s_rad = deg_to_rad(c.required_double("alpha_s_deg"));
    k.vel_air_hub_mps = vec3(c.required("vel_air_hub_mps"));
    k.induced_mps = c.positive("induced_mps");
    k.torque_nm = c.non_negative("torque_nm");
    k.density_kgpm3 = c.positive("density_kgpm3");
    const ConfigNode pn = c.required("points_hub_m");
    k.points_hub_m = vec3_list(pn);
    const ConfigNode vn = c.required("velocity_hub_mps");
    k.velocity_hub_mps = vec3_list(vn);
    if (k.points_hub_m.size() < 3) pn.fail("needs at least 3 control points");
    if (k.velocity_hub_mps.size() != k.points_hub_m.size()) {
      vn.fail("expected one velocity per control point (" + std::to_string(k.points_hub_m.size()) + "), got " +
              std::to_string(k.velocity_hub_mps.size()));
    }
    c.finish();
    r.cases.push_back(std::move(k));
  }
  if (r.cases.empty()) cases.fail("needs at least one case");
  m.finish();
  top.finish();
  return r;
}

StripLoads strip_loads(const SlipstreamReference& ref, const SlipstreamReferenceCase& c,
                       const std::vector<Vec3>& induced) {
  const Vec3 lateral = ref.chord_hub.cross(ref.lift_hub);
  const std::size_t n = c.points_hub_m.size();
  StripLoads out;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = c.points_hub_m[i];
    const double lo = i > 0 ? 0.5 * (p - c.points_hub_m[i - 1]).norm() : 0.0;
    const double hi = i + 1 < n ? 0.5 * (c.points_hub_m[i + 1] - p).norm() : 0.0;
    const double dy = (i == 0 ? hi : lo) + (i + 1 == n ? lo : hi);
    const Vec3 U = c.vel_air_hub_mps + induced[i];
    const double uc = U.dot(ref.chord_hub), ul = U.dot(ref.lift_hub);
    const double alpha = std::atan2(ul, uc);
    const double l = 0.5 * c.density_kgpm3 * (uc * uc + ul * ul) * ref.chord_m * dy * 2.0 * std::numbers::pi *
                     std::sin(alpha);
    out.lift_n += l;
    out.roll_nm += l * p.dot(lateral);
  }
  return out;
}

CorrectionFit fit_correction_case(const SlipstreamModel& model, const SlipstreamReference& ref,
                                  const SlipstreamReferenceCase& c, FitTargets targets) {
  CorrectionFit f;
  f.reference = strip_loads(ref, c, c.velocity_hub_mps);
  f.plain = model_loads(model, ref, c, 1.0, 1.0);
  // Scales so the two residuals are comparable: lift in N, rolling moment per radius.
  const double Ls = std::max(1.0, std::abs(f.reference.lift_n)), Ms = Ls * ref.radius_m;
  if (targets == FitTargets::kLift) {
    // One factor on the whole distribution: Newton with a finite-difference slope and
    // a halving line search on |lift residual|.
    auto res = [&](double k) { return (model_loads(model, ref, c, k, k).lift_n - f.reference.lift_n) / Ls; };
    double k = 1.0, r = res(k);
    for (int it = 1; it <= 50; ++it) {
      f.iterations = it;
      if (std::abs(r) < 1e-10) {
        f.converged = true;
        break;
      }
      const double h = 1e-6, slope = (res(k + h) - r) / h;
      if (!(std::abs(slope) > 1e-12)) break;  // the wake does not reach the row: no information
      double t = 1.0, next = res(k - r / slope);
      while (std::abs(next) > std::abs(r) && t > 1e-4) {
        t *= 0.5;
        next = res(k - t * r / slope);
      }
      k -= t * r / slope;
      r = next;
    }
    if (!f.converged && std::abs(r) < 1e-10) f.converged = true;
    f.k_axial = f.k_tangential = k;
    f.fitted = model_loads(model, ref, c, k, k);
    return f;
  }
  auto residual = [&](double ka, double kt) {
    const StripLoads s = model_loads(model, ref, c, ka, kt);
    return Eigen::Vector2d((s.lift_n - f.reference.lift_n) / Ls, (s.roll_nm - f.reference.roll_nm) / Ms);
  };
  Eigen::Vector2d k(1.0, 1.0);
  Eigen::Vector2d r = residual(k[0], k[1]);
  for (int it = 1; it <= 50; ++it) {
    f.iterations = it;
    Eigen::Matrix2d J;
    const double h = 1e-6;
    J.col(0) = (residual(k[0] + h, k[1]) - r) / h;
    J.col(1) = (residual(k[0], k[1] + h) - r) / h;
    Eigen::Vector2d step;
    if (std::abs(J.determinant()) > 1e-12) {
      step = -J.partialPivLu().solve(r);
    } else {  // no swirl information (symmetric row or no torque): the axial factor alone
      step = Eigen::Vector2d(std::abs(J(0, 0)) > 1e-12 ? -r[0] / J(0, 0) : 0.0, 0.0);
    }
    double t = 1.0;
    Eigen::Vector2d next = residual(k[0] + step[0], k[1] + step[1]);
    while (next.norm() > r.norm() && t > 1e-4) {
      t *= 0.5;
      next = residual(k[0] + t * step[0], k[1] + t * step[1]);
    }
    k += t * step;
    r = next;
    if (r.cwiseAbs().maxCoeff() < 1e-10) {
      f.converged = true;
      break;
    }
  }
  f.k_axial = k[0];
  f.k_tangential = k[1];
  f.fitted = model_loads(model, ref, c, k[0], k[1]);
  return f;
}

SlipstreamCorrection fit_correction_table(const SlipstreamModel& model, const SlipstreamReference& ref,
                                          std::vector<CorrectionFit>* fits, FitTargets targets) {
  SlipstreamCorrection t;
  auto add_unique = [](std::vector<double>& g, double v) {
    if (std::none_of(g.begin(), g.end(), [&](double x) { return std::abs(x - v) < 1e-9; })) g.push_back(v);
  };
  for (const auto& c : ref.cases) {
    add_unique(t.tilt_rad, c.tilt_rad);
    add_unique(t.mu, c.mu);
    add_unique(t.alpha_s_rad, c.alpha_s_rad);
  }
  for (auto* g : {&t.tilt_rad, &t.mu, &t.alpha_s_rad}) std::sort(g->begin(), g->end());
  const std::size_t nt = t.tilt_rad.size(), nm = t.mu.size(), na = t.alpha_s_rad.size();
  if (ref.cases.size() != nt * nm * na) {
    throw std::runtime_error("slipstream reference '" + ref.source + "': " + std::to_string(ref.cases.size()) +
                             " cases do not fill the grid of " + std::to_string(nt) + " tilts x " +
                             std::to_string(nm) + " mu x " + std::to_string(na) + " alpha_s");
  }
  t.axial.assign(nt * nm * na, 0.0);
  t.tangential.assign(nt * nm * na, 0.0);
  std::vector<bool> filled(nt * nm * na, false);
  auto index = [](const std::vector<double>& g, double v) {
    return static_cast<std::size_t>(std::find_if(g.begin(), g.end(), [&](double x) { return std::abs(x - v) < 1e-9; }) -
                                    g.begin());
  };
  for (std::size_t n = 0; n < ref.cases.size(); ++n) {
    const auto& c = ref.cases[n];
    const CorrectionFit f = fit_correction_case(model, ref, c, targets);
    const std::string which = "case " + std::to_string(n) + " (tilt " + std::to_string(rad_to_deg(c.tilt_rad)) +
                              " deg, mu " + std::to_string(c.mu) + ", alpha_s " +
                              std::to_string(rad_to_deg(c.alpha_s_rad)) + " deg)";
    if (!f.converged || !(f.k_axial > 0.0) || !(f.k_tangential > 0.0) || f.k_axial > 10.0 || f.k_tangential > 10.0) {
      throw std::runtime_error("slipstream correction: no fit for " + which + " (k_axial " +
                               std::to_string(f.k_axial) + ", k_tangential " + std::to_string(f.k_tangential) + ")");
    }
    const std::size_t k = (index(t.tilt_rad, c.tilt_rad) * nm + index(t.mu, c.mu)) * na + index(t.alpha_s_rad, c.alpha_s_rad);
    if (filled[k]) throw std::runtime_error("slipstream reference: " + which + " appears twice");
    filled[k] = true;
    t.axial[k] = f.k_axial;
    t.tangential[k] = f.k_tangential;
    if (fits) fits->push_back(f);
  }
  return t;
}

void write_slipstream_correction(const SlipstreamCorrection& t, const std::string& rotor, const std::string& source,
                                 const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << std::setprecision(12);
  auto list = [&](const std::vector<double>& v, double scale) {
    f << "[";
    for (std::size_t i = 0; i < v.size(); ++i) f << (i ? ", " : "") << v[i] * scale;
    f << "]";
  };
  f << "# Slipstream correction factors (paper 4.4), written by evtol_fit_correction.\n"
    << "slipstream_correction:\n"
    << "  rotor: " << rotor << "\n"
    << "  source: \"" << source << "\"\n"
    << "  tilt_deg: ";
  list(t.tilt_rad, kDegPerRad);
  f << "\n  mu: ";
  list(t.mu, 1.0);
  f << "\n  alpha_s_deg: ";
  list(t.alpha_s_rad, kDegPerRad);
  f << "\n  axial: ";
  list(t.axial, 1.0);
  f << "\n  tangential: ";
  list(t.tangential, 1.0);
  f << "\n";
}

}  // namespace evtol
