#include "io_adapters/mavlink/channel_map.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "common/config_node.h"
#include "sim_core/math/units.h"

namespace evtol::mavlink {

ChannelMap load_channel_map(const std::string& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  MapReader top(root);
  MapReader m(top.required("channel_map"));
  ChannelMap map;
  map.rotors = m.positive_int("rotors");
  map.surfaces = m.required("surfaces").as_int();
  if (map.surfaces < 0) m.required("surfaces").fail("must be >= 0");
  std::set<std::pair<int, int>> driven;  // (actuator kind, index)
  std::set<int> controls;
  for (const ConfigNode& c : m.required("channels").elements()) {
    MapReader cr(c);
    ChannelMapping ch;
    const ConfigNode cn = cr.required("control");
    ch.control = cn.as_int();
    if (ch.control < 0 || ch.control > 15) cn.fail("must be 0..15 (HIL_ACTUATOR_CONTROLS has 16 controls)");
    if (!controls.insert(ch.control).second) cn.fail("control " + std::to_string(ch.control) + " is mapped twice");
    const std::string kind =
        cr.choice("drives", {"rotor_speed_radps", "throttle", "collective_deg", "tilt_deg", "surface_deg"});
    ch.drives = kind == "rotor_speed_radps" ? Actuator::kRotorSpeed
                : kind == "throttle"        ? Actuator::kThrottle
                : kind == "collective_deg"  ? Actuator::kCollective
                : kind == "tilt_deg"        ? Actuator::kTilt
                                            : Actuator::kSurface;
    const bool rotor_drive = ch.drives == Actuator::kRotorSpeed || ch.drives == Actuator::kThrottle;
    const double unit = rotor_drive ? 1.0 : kRadPerDeg;  // config in deg
    const int count = ch.drives == Actuator::kSurface ? map.surfaces : map.rotors;
    const ConfigNode in = cr.required("index");
    if (!in.is_sequence() && in.as_string() == "all") {
      for (int i = 0; i < count; ++i) ch.index.push_back(i);
    } else {
      for (const ConfigNode& e : in.elements()) {
        const int i = e.as_int();
        if (i < 0 || i >= count) e.fail("index " + std::to_string(i) + " out of 0.." + std::to_string(count - 1));
        ch.index.push_back(i);
      }
    }
    if (ch.index.empty()) in.fail("drives nothing");
    for (int i : ch.index) {
      if (!driven.insert({static_cast<int>(ch.drives), i}).second) {
        in.fail(kind + " " + std::to_string(i) + " is driven by two channels");
      }
    }
    ch.scale = cr.required_double("scale") * unit;
    if (ch.scale == 0.0) cr.required("scale").fail("must not be 0");
    ch.offset = cr.required_double("offset") * unit;
    ch.min = cr.required_double("min") * unit;
    ch.max = cr.required_double("max") * unit;
    if (!(ch.min < ch.max)) cr.required("max").fail("must be above min");
    if (ch.drives == Actuator::kRotorSpeed && ch.min < 0.0) cr.required("min").fail("rotor speed must be >= 0");
    if (ch.drives == Actuator::kThrottle && (ch.min < 0.0 || ch.max > 1.0)) {
      cr.required(ch.min < 0.0 ? "min" : "max").fail("a throttle is 0..1");
    }
    if (const auto d = cr.optional("disarmed")) {
      if (rotor_drive) d->fail("a rotor's speed or throttle is 0 while disarmed; no disarmed value to give");
      ch.disarmed = d->as_double() * unit;
      if (!(*ch.disarmed >= ch.min && *ch.disarmed <= ch.max)) d->fail("must lie within min..max");
    }
    cr.finish();
    map.channels.push_back(std::move(ch));
  }
  {
    MapReader d(m.required("defaults"));
    map.default_rotor_speed_radps = d.non_negative("rotor_speed_radps");
    // Optional: 0 (a motor with no channel is off; a speed-commanded aircraft takes none).
    if (const auto t = d.optional("throttle")) {
      map.default_throttle = t->as_double();
      if (!(map.default_throttle >= 0.0 && map.default_throttle <= 1.0)) t->fail("a throttle is 0..1");
    }
    map.default_collective_rad = deg_to_rad(d.required_double("collective_deg"));
    map.default_tilt_rad = deg_to_rad(d.required_double("tilt_deg"));
    map.default_surface_rad = deg_to_rad(d.required_double("surface_deg"));
    d.finish();
  }
  m.finish();
  top.finish();
  return map;
}

bool ChannelMap::drives_throttle() const {
  return std::any_of(channels.begin(), channels.end(), [](const ChannelMapping& c) { return c.drives == Actuator::kThrottle; });
}

bool ChannelMap::drives_rotor_speed() const {
  return std::any_of(channels.begin(), channels.end(), [](const ChannelMapping& c) { return c.drives == Actuator::kRotorSpeed; });
}

void check_channel_map(const ChannelMap& map, const ActuatorLayout& a) {
  if (map.rotors != a.rotor_count() || map.surfaces != a.control_surface_count()) {
    throw std::invalid_argument("channel map for " + std::to_string(map.rotors) + " rotors and " +
                                std::to_string(map.surfaces) + " surfaces, the aircraft has " +
                                std::to_string(a.rotor_count()) + " and " + std::to_string(a.control_surface_count()));
  }
  const bool throttle = a.limits.throttle_rotors;
  if (throttle && (map.drives_rotor_speed() || map.default_rotor_speed_radps != 0.0)) {
    throw std::invalid_argument("channel map drives rotor speeds (or defaults one above 0), the aircraft '" +
                                a.aircraft_name + "' takes rotor throttle");
  }
  if (!throttle && (map.drives_throttle() || map.default_throttle != 0.0)) {
    throw std::invalid_argument("channel map drives rotor throttles (or defaults one above 0), the aircraft '" +
                                a.aircraft_name + "' takes rotor speed");
  }
}

MappedCommand map_actuator_controls(const ChannelMap& map, const Message& msg, const ActuatorLayout& a) {
  if (msg.def().id != hil_actuator_controls().id) throw std::invalid_argument("not a HIL_ACTUATOR_CONTROLS message");
  check_channel_map(map, a);
  MappedCommand out;
  AircraftControls& c = out.controls;
  c = a.make_controls();
  std::fill(c.rotor_speed_radps.begin(), c.rotor_speed_radps.end(), map.default_rotor_speed_radps);
  std::fill(c.rotor_collective_rad.begin(), c.rotor_collective_rad.end(), map.default_collective_rad);
  std::fill(c.tilt_cmd_rad.begin(), c.tilt_cmd_rad.end(), map.default_tilt_rad);
  std::fill(c.deflection_rad.begin(), c.deflection_rad.end(), map.default_surface_rad);
  std::fill(c.rotor_throttle.begin(), c.rotor_throttle.end(), map.default_throttle);
  out.armed = (static_cast<int>(msg.get("mode")) & 128) != 0;
  for (const ChannelMapping& ch : map.channels) {
    double u = msg.get("controls", ch.control);
    if (!std::isfinite(u)) u = 0.0;  // a NaN control holds the channel at its offset
    const double v = !out.armed && ch.disarmed
                         ? *ch.disarmed
                         : std::clamp(ch.offset + ch.scale * std::clamp(u, -1.0, 1.0), ch.min, ch.max);
    for (int i : ch.index) {
      const auto k = static_cast<std::size_t>(i);
      switch (ch.drives) {
        case Actuator::kRotorSpeed: c.rotor_speed_radps[k] = v; break;
        case Actuator::kCollective: c.rotor_collective_rad[k] = v; break;
        case Actuator::kTilt: c.tilt_cmd_rad[k] = v; break;
        case Actuator::kSurface: c.deflection_rad[k] = v; break;
        case Actuator::kThrottle: c.rotor_throttle[k] = v; break;
      }
    }
  }
  if (!out.armed) {
    std::fill(c.rotor_speed_radps.begin(), c.rotor_speed_radps.end(), 0.0);
    std::fill(c.rotor_throttle.begin(), c.rotor_throttle.end(), 0.0);
  }
  return out;
}

Message encode_actuator_controls(const ChannelMap& map, const AircraftControls& c, bool armed,
                                 std::uint64_t time_usec) {
  Message m(hil_actuator_controls());
  m.set_u64("time_usec", time_usec);
  for (const ChannelMapping& ch : map.channels) {
    const auto k = static_cast<std::size_t>(ch.index.front());
    double v = 0.0;
    switch (ch.drives) {
      case Actuator::kRotorSpeed: v = c.rotor_speed_radps.at(k); break;
      case Actuator::kCollective: v = c.rotor_collective_rad.at(k); break;
      case Actuator::kTilt: v = c.tilt_cmd_rad.at(k); break;
      case Actuator::kSurface: v = c.deflection_rad.at(k); break;
      case Actuator::kThrottle: v = c.rotor_throttle.at(k); break;
    }
    m.set("controls", std::clamp((v - ch.offset) / ch.scale, -1.0, 1.0), ch.control);
  }
  m.set("mode", armed ? 129 : 1);
  m.set_u64("flags", 1);
  return m;
}

}  // namespace evtol::mavlink
