#include "sim_core/interference/interference.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/config_node.h"
#include "sim_core/math/interpolation.h"
#include "sim_core/math/units.h"

namespace evtol {
namespace {

// Index and weight of v in a strictly increasing grid, held at the ends.
void grid_bracket(const std::vector<double>& g, double v, std::size_t& i, double& w) {
  if (g.size() == 1 || v <= g.front()) {
    i = 0;
    w = 0.0;
    return;
  }
  if (v >= g.back()) {
    i = g.size() - 2;
    w = 1.0;
    return;
  }
  i = static_cast<std::size_t>(std::upper_bound(g.begin(), g.end(), v) - g.begin()) - 1;
  w = (v - g[i]) / (g[i + 1] - g[i]);
}

}  // namespace

void SlipstreamCorrection::lookup(double t, double m, double a, double& ka, double& kt) const {
  std::size_t it, im, ia;
  double wt, wm, wa;
  grid_bracket(tilt_rad, t, it, wt);
  grid_bracket(mu, m, im, wm);
  grid_bracket(alpha_s_rad, a, ia, wa);
  const std::size_t nm = mu.size(), na = alpha_s_rad.size();
  auto at = [&](const std::vector<double>& v, std::size_t i, std::size_t j, std::size_t k) {
    i = std::min(i, tilt_rad.size() - 1);
    j = std::min(j, nm - 1);
    k = std::min(k, na - 1);
    return v[(i * nm + j) * na + k];
  };
  auto tri = [&](const std::vector<double>& v) {
    double s = 0.0;
    for (int di = 0; di < 2; ++di) {
      for (int dj = 0; dj < 2; ++dj) {
        for (int dk = 0; dk < 2; ++dk) {
          const double w = (di ? wt : 1.0 - wt) * (dj ? wm : 1.0 - wm) * (dk ? wa : 1.0 - wa);
          if (w != 0.0) s += w * at(v, it + di, im + dj, ia + dk);
        }
      }
    }
    return s;
  };
  ka = tri(axial);
  kt = tri(tangential);
  if (fade) {
    // Distance beyond the grid in mu and alpha_s, as a fraction of the fade margin.
    auto beyond = [](const std::vector<double>& g, double v, double margin) {
      const double d = std::max({0.0, g.front() - v, v - g.back()});
      return std::clamp(d / margin, 0.0, 1.0);
    };
    const double w = (1.0 - beyond(mu, m, fade_mu)) * (1.0 - beyond(alpha_s_rad, a, fade_alpha_s_rad));
    ka = 1.0 + w * (ka - 1.0);
    kt = 1.0 + w * (kt - 1.0);
  }
}

SlipstreamCorrection load_slipstream_correction(const std::string& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  MapReader top(root);
  MapReader m(top.required("slipstream_correction"));
  m.required_string("rotor");
  m.required_string("source");
  SlipstreamCorrection c;
  auto grid = [&](const std::string& key, double scale) {
    const ConfigNode n = m.required(key);
    std::vector<double> g = n.as_doubles();
    if (g.empty() || !strictly_increasing(g)) n.fail("must be a strictly increasing list with >= 1 entry");
    for (double& v : g) v *= scale;
    return g;
  };
  c.tilt_rad = grid("tilt_deg", kRadPerDeg);
  c.mu = grid("mu", 1.0);
  c.alpha_s_rad = grid("alpha_s_deg", kRadPerDeg);
  const std::size_t n = c.tilt_rad.size() * c.mu.size() * c.alpha_s_rad.size();
  for (const char* key : {"axial", "tangential"}) {
    const ConfigNode v = m.required(key);
    std::vector<double> vals = v.as_doubles();
    if (vals.size() != n) {
      v.fail("expected " + std::to_string(n) + " values (tilt_deg x mu x alpha_s_deg), got " +
             std::to_string(vals.size()));
    }
    for (double x : vals) {
      if (!(x > 0.0 && x < 10.0)) v.fail("correction factors must lie in (0, 10), got " + std::to_string(x));
    }
    (std::string(key) == "axial" ? c.axial : c.tangential) = vals;
  }
  m.finish();
  top.finish();
  return c;
}

void rotor_flow_angles(const Vec3& vel_air_hub, const Vec3& normal, double tip_speed, double& mu, double& alpha_s) {
  const Vec3 n = normal.normalized();
  const double vn = vel_air_hub.dot(n);  // > 0: air through the disc the way the rotor pushes it
  const double vp = (vel_air_hub - vn * n).norm();
  mu = tip_speed > 0.0 ? vp / tip_speed : 0.0;
  alpha_s = -std::atan2(vn, vp);
}

}  // namespace evtol
