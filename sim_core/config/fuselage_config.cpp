#include "sim_core/config/fuselage_config.h"

#include "common/config_node.h"
#include "sim_core/math/interpolation.h"
#include "sim_core/math/units.h"

namespace evtol {

FuselageParams load_fuselage_file(const std::string& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  MapReader m(root);
  FuselageParams p;
  p.name = m.required_string("name");
  m.required_string("source");
  p.reference_area_m2 = m.positive("reference_area_m2");
  p.reference_length_m = m.positive("reference_length_m");
  const ConfigNode rp = m.required("reference_point_body_m");
  const auto r = rp.as_doubles();
  if (r.size() != 3) rp.fail("expected [x, y, z]");
  p.reference_point_body_m = Vec3(r[0], r[1], r[2]);
  auto grid = [&](const std::string& key, double lo, double hi) {
    const ConfigNode n = m.required(key);
    std::vector<double> g = n.as_doubles();
    if (g.size() < 2 || !strictly_increasing(g)) n.fail("must be strictly increasing with >= 2 entries");
    if (g.front() > lo || g.back() < hi) {
      n.fail("must cover " + std::to_string(static_cast<int>(lo)) + " to " +
             std::to_string(static_cast<int>(hi)) + " deg");
    }
    for (double& v : g) v = deg_to_rad(v);
    return g;
  };
  p.alpha_rad = grid("alpha_deg", -180.0, 180.0);
  p.beta_rad = grid("beta_deg", -90.0, 90.0);
  const char* names[6] = {"cx", "cy", "cz", "cl", "cm", "cn"};
  for (int k = 0; k < 6; ++k) {
    const ConfigNode t = m.required(names[k]);
    const auto rows = t.elements();
    if (rows.size() != p.beta_rad.size()) {
      t.fail("expected " + std::to_string(p.beta_rad.size()) + " rows (one per beta_deg), got " +
             std::to_string(rows.size()));
    }
    for (const ConfigNode& row : rows) {
      const auto v = row.as_doubles();
      if (v.size() != p.alpha_rad.size()) {
        row.fail("expected " + std::to_string(p.alpha_rad.size()) + " values (one per alpha_deg), got " +
                 std::to_string(v.size()));
      }
      p.table[k].insert(p.table[k].end(), v.begin(), v.end());
    }
  }
  m.finish();
  return p;
}

}  // namespace evtol
