#include "flight_control_stub/mission.h"

#include <cmath>
#include <sstream>

#include "common/config_node.h"
#include "sim_core/math/units.h"

namespace evtol::fcs {
namespace {

double heading_deg(const ConfigNode& n) {
  const double h = n.as_double();
  if (!(h >= 0.0 && h < 360.0)) n.fail("expected a heading in [0, 360) deg");
  return deg_to_rad(h);
}

}  // namespace

const char* to_string(LegKind k) {
  switch (k) {
    case LegKind::kTakeoff: return "takeoff";
    case LegKind::kFly: return "fly";
    case LegKind::kLand: return "land";
  }
  return "?";
}

Mission load_mission_file(const std::string& path) { return load_mission(ConfigNode::load_file(path)); }

Mission load_mission(const ConfigNode& root) {
  const std::string& path = root.file();
  MapReader top(root);
  MapReader r(top.required("mission"));
  top.finish();
  Mission m;
  m.file = path;
  m.name = r.required_string("name");
  const ConfigNode start = r.required("start");
  if (!start.is_map()) {
    if (start.as_string() != "ground") start.fail("expected 'ground' or {height_m, speed_mps, heading_deg}");
    m.starts_on_ground = true;
  } else {
    MapReader s(start);
    m.starts_on_ground = false;
    m.start_height_m = s.positive("height_m");
    m.start_speed_mps = s.non_negative("speed_mps");
    m.start_heading_rad = heading_deg(s.required("heading_deg"));
    s.finish();
  }
  if (auto h = r.optional("home_altitude_msl_m")) {
    m.home_altitude_msl_m = h->as_double();
    if (!(*m.home_altitude_msl_m > -500.0 && *m.home_altitude_msl_m < 9000.0)) h->fail("expected an altitude in (-500, 9000) m");
    if (!m.starts_on_ground) h->fail("a mission that starts in the air has no take-off point (start: ground only)");
  }
  const ConfigNode legs = r.required("legs");
  if (!legs.is_sequence() || legs.elements().empty()) legs.fail("expected a non-empty list of legs");
  double speed = m.start_speed_mps, height = m.start_height_m, heading = m.start_heading_rad;
  for (const ConfigNode& e : legs.elements()) {
    if (!e.is_map() || e.raw().size() != 1) e.fail("expected one of {takeoff: {...}}, {fly: {...}}, {land: {}}");
    MapReader one(e);
    Leg leg;
    leg.line = static_cast<int>(e.raw().Mark().line) + 1;
    if (auto t = one.optional("takeoff")) {
      MapReader lr(*t);
      leg.kind = LegKind::kTakeoff;
      leg.height_m = lr.positive("height_m");
      lr.finish();
      leg.speed_mps = 0.0;
      leg.heading_rad = heading;
      height = leg.height_m;
      speed = 0.0;
    } else if (auto f = one.optional("fly")) {
      MapReader lr(*f);
      leg.kind = LegKind::kFly;
      if (auto v = lr.optional("speed_mps")) {
        speed = v->as_double();
        if (!(speed >= 0.0)) v->fail("must be >= 0");
      }
      if (auto h = lr.optional("height_m")) height = h->as_double();
      if (auto p = lr.optional("heading_deg")) heading = heading_deg(*p);
      if (auto h = lr.optional("hold_s")) {
        leg.hold_s = h->as_double();
        if (!(leg.hold_s >= 0.0)) h->fail("must be >= 0");
      }
      lr.finish();
      leg.speed_mps = speed;
      leg.height_m = height;
      leg.heading_rad = heading;
    } else if (auto l = one.optional("land")) {
      if (!l->is_null()) {
        MapReader lr(*l);
        lr.finish();
      }
      leg.kind = LegKind::kLand;
      leg.speed_mps = 0.0;
      leg.height_m = 0.0;
      leg.heading_rad = heading;
      speed = 0.0;
      height = 0.0;
    } else {
      e.fail("expected a takeoff, fly or land leg");
    }
    one.finish();
    m.legs.push_back(leg);
  }
  r.finish();
  return m;
}

void validate_mission(const Mission& m, const ControllerConfig& c) {
  auto fail = [&](std::size_t i, const std::string& what) {
    std::ostringstream os;
    os << m.file << ": mission.legs[" << i << "] (" << to_string(m.legs[i].kind) << ", line " << m.legs[i].line
       << "): " << what;
    throw ConfigError(os.str());
  };
  if (m.starts_on_ground && m.legs.front().kind != LegKind::kTakeoff) {
    fail(0, "a mission that starts on the ground must begin with a takeoff leg");
  }
  if (!m.starts_on_ground && m.start_speed_mps > c.envelope.max_speed_mps) {
    throw ConfigError(m.file + ": mission.start.speed_mps is above the aircraft's highest trimmed speed");
  }
  bool airborne = !m.starts_on_ground;
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const Leg& l = m.legs[i];
    switch (l.kind) {
      case LegKind::kTakeoff:
        if (airborne) fail(i, "takeoff while airborne");
        if (l.height_m < c.envelope.min_height_m || l.height_m > c.envelope.max_height_m) {
          fail(i, "height_m " + std::to_string(l.height_m) + " is outside the envelope's " +
                      std::to_string(c.envelope.min_height_m) + ".." + std::to_string(c.envelope.max_height_m) + " m");
        }
        airborne = true;
        break;
      case LegKind::kFly:
        if (!airborne) fail(i, "a fly leg needs a takeoff first");
        if (l.speed_mps > c.envelope.max_speed_mps) {
          fail(i, "speed_mps " + std::to_string(l.speed_mps) + " is above the aircraft's highest trimmed speed, " +
                      std::to_string(c.envelope.max_speed_mps) + " m/s (controller feedforward table)");
        }
        if (l.height_m < c.envelope.min_height_m) {
          fail(i, "height_m " + std::to_string(l.height_m) + " is below the lowest flight height, " +
                      std::to_string(c.envelope.min_height_m) + " m above the take-off point");
        }
        if (l.height_m > c.envelope.max_height_m) {
          fail(i, "height_m " + std::to_string(l.height_m) + " is above the envelope's " +
                      std::to_string(c.envelope.max_height_m) + " m");
        }
        break;
      case LegKind::kLand:
        if (!airborne) fail(i, "land while on the ground");
        if (i + 1 != m.legs.size()) fail(i, "land must be the last leg");
        airborne = false;
        break;
    }
  }
}

}  // namespace evtol::fcs
