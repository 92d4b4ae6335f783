#include "sim_core/aircraft/aircraft_config.h"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>

#include <Eigen/Eigenvalues>

#include "common/config_node.h"
#include "sim_core/config/fuselage_config.h"
#include "sim_core/config/lifting_surface_config.h"
#include "sim_core/config/rotor_config.h"
#include "sim_core/interference/propeller_wing.h"
#include "sim_core/config/powertrain_config.h"
#include "sim_core/math/interpolation.h"
#include "sim_core/math/units.h"

namespace evtol {
namespace {

namespace fs = std::filesystem;

Vec3 read_vec3(MapReader& m, const std::string& key) {
  const ConfigNode n = m.required(key);
  const auto v = n.as_doubles();
  if (v.size() != 3) n.fail("expected [x, y, z]");
  return {v[0], v[1], v[2]};
}

std::string existing_file(MapReader& m, const std::string& key, const std::string& base) {
  const ConfigNode n = m.required(key);
  const std::string file = (fs::path(base) / n.as_string()).string();
  if (!fs::exists(file)) n.fail("file '" + file + "' does not exist");
  return file;
}

using Reader = std::function<void(MapReader&, const std::string& base, AircraftParams&)>;

void read_rotor(MapReader& m, const std::string& base, AircraftParams& a) {
  RotorMount mount;
  mount.name = m.required_string("name");
  mount.rotor = load_rotor_file(existing_file(m, "rotor", base));
  mount.rotor.name = mount.name;
  mount.rotor.direction = m.choice("direction", {"ccw", "cw"}) == "ccw" ? RotationDirection::kCounterClockwise
                                                                       : RotationDirection::kClockwise;
  mount.rotor.hub_pos_body_m = read_vec3(m, "hub_position_body_m");
  mount.rotor.q_body_hub = Quat::Identity();  // thrust up at zero tilt
  MapReader t(m.required("tilt"));
  TiltJointParams& j = mount.joint;
  j.pivot_body_m = read_vec3(t, "pivot_body_m");
  const ConfigNode axis_node = t.required("axis_body");
  const auto ax = axis_node.as_doubles();
  if (ax.size() != 3 || Vec3(ax[0], ax[1], ax[2]).norm() < 1e-9) axis_node.fail("expected a non-zero [x, y, z]");
  j.axis_body = Vec3(ax[0], ax[1], ax[2]).normalized();
  const CommandRange range = read_tilt_range(t.required("range_deg"));
  j.tilt = {range.min, range.max, deg_to_rad(t.positive("rate_limit_deg_s")), t.positive("time_constant_s")};
  j.slide = {0.0, 0.0, 1.0, 1.0};  // no prismatic travel unless a later key adds it
  t.finish();
  j.hub_pos_body_m_at_zero = mount.rotor.hub_pos_body_m;
  j.q_body_hub_at_zero = mount.rotor.q_body_hub;
  a.rotors.push_back(std::move(mount));
  a.command_limits.tilt_rad.push_back(range);
}

void read_surfaces(MapReader& m, const std::string& base, AircraftParams& a) {
  for (auto& s : load_lifting_surfaces_file(existing_file(m, "file", base))) a.surfaces.push_back(s);
}

void read_fuselage(MapReader& m, const std::string& base, AircraftParams& a) {
  a.fuselages.push_back(load_fuselage_file(existing_file(m, "file", base)));
}

void read_gear(MapReader& m, const std::string&, AircraftParams& a) {
  a.gear.slip_speed_mps = m.positive("slip_speed_mps");
  for (const ConfigNode& c : m.required("contacts").elements()) {
    MapReader cm(c);
    GroundContactParams g;
    g.pos_body_m = read_vec3(cm, "position_body_m");
    g.stiffness_npm = cm.positive("stiffness_npm");
    g.damping_nspm = cm.non_negative("damping_nspm");
    g.friction_coefficient = cm.non_negative("friction");
    cm.finish();
    a.gear.contacts.push_back(g);
  }
}

const std::map<std::string, Reader>& registry() {
  static const std::map<std::string, Reader> r = {
      {"rotor", read_rotor},
      {"lifting_surfaces", read_surfaces},
      {"fuselage", read_fuselage},
      {"landing_gear", read_gear},
  };
  return r;
}

}  // namespace

AircraftParams load_aircraft_file(const std::string& path) { return load_aircraft(ConfigNode::load_file(path)); }

AircraftParams load_aircraft(const ConfigNode& root) {
  const std::string& path = root.file();
  MapReader top(root);
  MapReader m(top.required("aircraft"));
  const std::string base = fs::path(path).parent_path().string();
  AircraftParams a;
  a.name = m.required_string("name");
  a.command_limits = read_command_limits(m.required("command_limits"));
  a.body.mass_kg = m.positive("mass_kg");
  {
    const ConfigNode node = m.required("inertia_kgm2");
    MapReader in(node);
    const double xx = in.positive("xx"), yy = in.positive("yy"), zz = in.positive("zz");
    const double xz = in.required_double("xz");
    in.finish();
    a.body.inertia_body_kgm2 << xx, 0.0, -xz, 0.0, yy, 0.0, -xz, 0.0, zz;
    // A rigid body's inertia is positive definite (here: xx zz > xz^2) and its principal
    // moments obey the triangle inequality (each at most the sum of the other two).
    if (!(xx * zz > xz * xz)) {
      node.fail("not positive definite: xx zz = " + std::to_string(xx * zz) + " must exceed xz^2 = " +
                std::to_string(xz * xz));
    }
    const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Mat3>(a.body.inertia_body_kgm2).eigenvalues();
    if (p[0] + p[1] < p[2] * (1.0 - 1e-12)) {
      node.fail("no rigid body has these moments: the principal moments " + std::to_string(p[0]) + ", " +
                std::to_string(p[1]) + ", " + std::to_string(p[2]) + " kg m^2 break the triangle inequality");
    }
  }
  {
    MapReader ts(m.required("tilt_schedule"));
    const ConfigNode sp = ts.required("speed_mps");
    a.tilt_schedule_speed_mps = sp.as_doubles();
    if (a.tilt_schedule_speed_mps.size() < 2 || !strictly_increasing(a.tilt_schedule_speed_mps)) {
      sp.fail("must have at least two strictly increasing entries");
    }
    const ConfigNode td = ts.required("tilt_deg");
    for (double d : td.as_doubles()) a.tilt_schedule_rad.push_back(deg_to_rad(d));
    if (a.tilt_schedule_rad.size() != a.tilt_schedule_speed_mps.size()) {
      td.fail("must have as many entries as speed_mps");
    }
    ts.finish();
  }
  for (const ConfigNode& c : m.required("components").elements()) {
    MapReader cm(c);
    const ConfigNode type = cm.required("type");
    const auto it = registry().find(type.as_string());
    if (it == registry().end()) {
      std::string known;
      for (const auto& [k, v] : registry()) known += (known.empty() ? "" : ", ") + k;
      type.fail("unknown component type '" + type.as_string() + "', expected one of {" + known + "}");
    }
    it->second(cm, base, a);
    cm.finish();
  }
  {
    MapReader ir(m.required("interference"));
    InterferenceParams& ip = a.interference;
    ip.propeller_wing = ir.required("propeller_wing").as_bool();
    ip.propeller_tail = ir.required("propeller_tail").as_bool();
    ip.propeller_propeller = ir.required("propeller_propeller").as_bool();
    ip.field_update = ir.choice("field_update", {"step", "frame"}) == "step" ? InterferenceParams::FieldUpdate::kStep
                                                                             : InterferenceParams::FieldUpdate::kFrame;
    const ConfigNode tails = ir.required("tail_surfaces");
    for (const ConfigNode& t : tails.elements()) {
      ip.tail_surfaces.push_back(t.as_string());
      if (std::none_of(a.surfaces.begin(), a.surfaces.end(), [&](const auto& sf) { return sf.name == t.as_string(); })) {
        t.fail("'" + t.as_string() + "' is not one of the aircraft's lifting surfaces");
      }
    }
    ip.slipstream = read_slipstream_params(ir.required("slipstream"));
    const ConfigNode corr = ir.required("correction");
    if (corr.is_map()) {
      MapReader cr(corr);
      const ConfigNode f = cr.required("file");
      const std::string file = (fs::path(base) / f.as_string()).lexically_normal().string();
      if (!fs::exists(file)) f.fail("no such file: " + file);
      ip.correction = load_slipstream_correction(file);
      ip.has_correction = true;
      const ConfigNode out = cr.required("outside");
      if (out.is_map()) {
        MapReader o(out);
        ip.correction.fade = true;
        ip.correction.fade_mu = o.positive("fade_mu");
        ip.correction.fade_alpha_s_rad = deg_to_rad(o.positive("fade_alpha_s_deg"));
        o.finish();
      } else if (out.as_string() != "hold") {
        out.fail("expected 'hold' or {fade_mu: M, fade_alpha_s_deg: D}");
      }
      cr.finish();
    } else if (corr.as_string() != "none") {
      corr.fail("expected 'none' (plain slipstream model) or {file: correction table, outside: hold | {fade_mu, fade_alpha_s_deg}}");
    }
    ir.finish();
  }
  // Ground effect (components/ground_effect.h); absent: off.
  if (const auto ge = m.optional("ground_effect")) {
    MapReader g(*ge);
    a.ground_effect.rotors = rotor_ground_effect_from_name(g.choice("rotors", {"hayden", "cheeseman_bennett", "off"}));
    a.ground_effect.wing = wing_ground_effect_from_name(g.choice("wing", {"image", "off"}));
    g.finish();
  }
  if (const auto pt = m.optional("powertrain")) {
    std::vector<std::string> names;
    for (const RotorMount& r : a.rotors) names.push_back(r.name);
    a.powertrain = read_powertrain(*pt, base, names);
    a.command_limits.throttle_rotors = a.powertrain->command == DriveCommandKind::kThrottle;
  }
  {
    const ConfigNode node = m.required("actuator_rates");
    MapReader r(node);
    a.actuator_rates.collective_radps = deg_to_rad(r.positive("collective_deg_s"));
    a.actuator_rates.deflection_radps = deg_to_rad(r.positive("surface_deflection_deg_s"));
    if (const auto speed = r.optional("rotor_speed_radps_s")) {
      if (a.powertrain) speed->fail("an aircraft with a powertrain: its drives set how fast the rotor speed changes");
      a.actuator_rates.rotor_speed_radps2 = speed->as_double();
      if (!(a.actuator_rates.rotor_speed_radps2 > 0.0)) speed->fail("must be > 0");
    } else if (!a.powertrain) {
      node.fail("an aircraft without a powertrain states rotor_speed_radps_s (how fast its rotors change speed)");
    }
    r.finish();
  }
  m.finish();
  top.finish();
  return a;
}

}  // namespace evtol
