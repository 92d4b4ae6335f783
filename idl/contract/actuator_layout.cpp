#include "idl/contract/actuator_layout.h"

#include <filesystem>

#include "common/config_node.h"

namespace evtol {

AircraftControls ActuatorLayout::make_controls() const {
  AircraftControls c;
  const auto nr = rotor_names.size();
  c.rotor_speed_radps.assign(nr, 0.0);
  c.rotor_collective_rad.assign(nr, 0.0);
  c.tilt_cmd_rad.assign(nr, 0.0);
  c.deflection_rad.assign(surface_names.size(), 0.0);
  c.rotor_throttle.assign(nr, 0.0);
  return c;
}

std::string ActuatorLayout::command_error(const AircraftControls& c) const {
  return evtol::command_error(c, limits, rotor_names.size(), surface_names.size(), aircraft_name);
}

ActuatorLayout load_actuator_layout(const std::string& aircraft_file) {
  namespace fs = std::filesystem;
  const ConfigNode root = ConfigNode::load_file(aircraft_file);
  const ConfigNode aircraft = root.child("aircraft");
  if (!aircraft.is_map()) root.fail("expected a map 'aircraft'");
  ActuatorLayout l;
  MapReader m(aircraft);
  l.aircraft_name = m.required_string("name");
  l.limits = read_command_limits(m.required("command_limits"));
  // Throttle or speed: the powertrain's `command` (sim_core/config/powertrain_config.h).
  if (const auto pt = m.optional("powertrain")) {
    if (const auto command = MapReader(*pt).optional("command")) {
      l.limits.throttle_rotors = command->as_string() == "throttle";
    }
  }
  const std::string base = fs::path(aircraft_file).parent_path().string();
  for (const ConfigNode& c : m.required("components").elements()) {
    MapReader cm(c);
    const std::string type = cm.required_string("type");
    if (type == "rotor") {
      l.rotor_names.push_back(cm.required_string("name"));
      l.limits.tilt_rad.push_back(read_tilt_range(MapReader(cm.required("tilt")).required("range_deg")));
    } else if (type == "lifting_surfaces") {
      const ConfigNode f = cm.required("file");
      const std::string file = (fs::path(base) / f.as_string()).string();
      if (!fs::exists(file)) f.fail("file '" + file + "' does not exist");
      const ConfigNode surfaces_root = ConfigNode::load_file(file);
      MapReader top(surfaces_root);
      for (const ConfigNode& s : top.required("surfaces").elements()) {
        MapReader sm(s);
        for (const ConfigNode& ctl : sm.required("controls").elements()) {
          l.surface_names.push_back(MapReader(ctl).required_string("name"));
        }
      }
    }
  }
  return l;
}

}  // namespace evtol
