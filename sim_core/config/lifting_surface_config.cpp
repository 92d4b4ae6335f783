#include "sim_core/config/lifting_surface_config.h"

#include <cmath>
#include <sstream>

#include <filesystem>

#include "sim_core/config/airfoil_loader.h"
#include "sim_core/math/units.h"

namespace evtol {
namespace {

double angle_deg(MapReader& m, const std::string& key, double limit_deg) {
  ConfigNode c = m.required(key);
  const double v = c.as_double();
  if (!(std::abs(v) < limit_deg)) {
    std::ostringstream os;
    os << "must be within (-" << limit_deg << ", " << limit_deg << ") deg, got " << v;
    c.fail(os.str());
  }
  return deg_to_rad(v);
}

}  // namespace

LiftingSurfaceParams read_lifting_surface(const ConfigNode& node, const std::string& base_dir) {
  MapReader m(node);
  LiftingSurfaceParams s;
  s.name = m.required_string("name");
  {
    const ConfigNode af = m.required("airfoil");
    const std::string file = (std::filesystem::path(base_dir) / m.required_string("airfoil_dir") /
                              (af.as_string() + ".yaml")).string();
    if (!std::filesystem::exists(file)) af.fail("airfoil file '" + file + "' does not exist");
    s.airfoil = load_airfoil(file);
  }
  s.span_m = m.positive("span_m");
  s.root_chord_m = m.positive("root_chord_m");
  s.elliptic = m.choice("planform", {"trapezoidal", "elliptic"}) == "elliptic";
  s.taper = m.positive("taper");
  s.sweep_quarter_chord_rad = angle_deg(m, "sweep_quarter_chord_deg", 80.0);
  s.dihedral_rad = angle_deg(m, "dihedral_deg", 90.001);
  s.incidence_rad = angle_deg(m, "incidence_deg", 45.0);
  s.tip_twist_rad = angle_deg(m, "tip_twist_deg", 45.0);
  const ConfigNode pos = m.required("root_quarter_chord_body_m");
  const std::vector<double> p = pos.as_doubles();
  if (p.size() != 3) pos.fail("expected [x, y, z]");
  s.root_quarter_chord_body_m = Vec3(p[0], p[1], p[2]);
  s.symmetric = m.required("symmetric").as_bool();
  MapReader panels(m.required("panels"));
  s.panels_spanwise = panels.positive_int("spanwise_per_side");
  s.panels_chordwise = panels.positive_int("chordwise");
  panels.finish();

  const ConfigNode controls = m.required("controls");
  for (const ConfigNode& c : controls.elements()) {
    MapReader cm(c);
    ControlSurfaceParams cs;
    cs.name = cm.required_string("name");
    const ConfigNode range = cm.required("span_fraction");
    const std::vector<double> r = range.as_doubles();
    if (r.size() != 2 || !(r[0] >= 0.0 && r[0] < r[1] && r[1] <= 1.0)) {
      range.fail("expected [from, to] with 0 <= from < to <= 1");
    }
    cs.span_from = r[0];
    cs.span_to = r[1];
    const ConfigNode cf = cm.required("chord_fraction");
    const double f = cf.as_double();
    if (!(f > 0.0 && f < 1.0)) cf.fail("must be within (0, 1)");
    if (s.control_chord_fraction != 0.0 && f != s.control_chord_fraction) {
      cf.fail("all controls of a surface share one chord fraction (the last chordwise row)");
    }
    s.control_chord_fraction = f;
    const std::string side = s.symmetric ? cm.choice("side", {"both", "left", "right"})
                                         : cm.choice("side", {"right"});
    cs.side = side == "both" ? ControlSurfaceParams::Side::kBoth
              : side == "left" ? ControlSurfaceParams::Side::kLeft
                               : ControlSurfaceParams::Side::kRight;
    cm.finish();
    s.controls.push_back(cs);
  }
  if (!s.controls.empty() && s.panels_chordwise < 2) {
    m.required("panels").fail("controls need chordwise >= 2 (they are the last row)");
  }
  m.finish();
  return s;
}

std::vector<LiftingSurfaceParams> load_lifting_surfaces_file(const std::string& path, bool allow_propellers) {
  const ConfigNode root = ConfigNode::load_file(path);
  MapReader top(root);
  if (auto p = top.optional("propellers"); p && !allow_propellers) {
    p->fail("a wing file's propellers are for `evtol_analyze wing --propeller`; an aircraft's rotors are its "
            "components (use a wing file without propellers)");
  }
  const ConfigNode list = top.required("surfaces");
  std::vector<LiftingSurfaceParams> out;
  for (const ConfigNode& s : list.elements()) {
    out.push_back(read_lifting_surface(s, std::filesystem::path(path).parent_path().string()));
  }
  if (out.empty()) list.fail("expected at least one surface");
  top.finish();
  return out;
}

}  // namespace evtol
