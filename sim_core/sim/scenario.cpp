#include "sim_core/sim/scenario.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "common/config_node.h"
#include "common/utc_time.h"
#include "sim_core/config/sensor_config.h"
#include "sim_core/math/units.h"

namespace evtol {

const char* to_string(SimModeKind m) { return m == SimModeKind::kLockstep ? "lockstep" : "realtime"; }

const char* to_string(TimeoutPolicyKind p) {
  switch (p) {
    case TimeoutPolicyKind::kHoldLast: return "hold_last";
    case TimeoutPolicyKind::kHoldTrim: return "hold_trim";
    case TimeoutPolicyKind::kStop: return "stop";
  }
  return "?";
}

namespace {

// The `wind:` block (scenario.h). A bad value's error names the file, key and line.
WindFieldParams read_wind_field(const ConfigNode& node) {
  MapReader w(node);
  WindFieldParams p;
  {
    MapReader m(w.required("mean"));
    p.mean.speed_mps = m.non_negative("speed_mps");
    p.mean.from_deg = m.required_double("from_deg");
    p.mean.reference_height_m = m.positive("reference_height_m");
    const std::string shear = m.choice("shear", {"none", "power_law", "log"});
    if (shear == "power_law") {
      p.mean.shear = WindShearKind::kPowerLaw;
      p.mean.exponent = m.non_negative("exponent");
      if (p.mean.exponent >= 1.0) m.required("exponent").fail("a power-law exponent below 1 (1/7 over open ground)");
    } else if (shear == "log") {
      p.mean.shear = WindShearKind::kLog;
      p.mean.roughness_m = m.positive("roughness_m");
      if (p.mean.roughness_m >= p.mean.reference_height_m) {
        m.required("roughness_m").fail("the roughness length must be below reference_height_m");
      }
    }
    m.finish();
  }
  if (const auto gusts = w.optional("gusts")) {
    if (!gusts->is_sequence()) gusts->fail("expected a list of gusts");
    for (const ConfigNode& e : gusts->elements()) {
      MapReader g(e);
      DiscreteGust d;
      d.start_s = g.non_negative("start_s");
      d.rise_s = g.positive("rise_s");
      const ConfigNode a = g.required("amplitude_ned_mps");
      const auto v = a.as_doubles();
      if (v.size() != 3) a.fail("expected [north, east, down] in m/s");
      d.amplitude_ned_mps = Vec3(v[0], v[1], v[2]);
      d.shape = g.choice("shape", {"ramp", "pulse"}) == "ramp" ? GustShape::kRamp : GustShape::kPulse;
      g.finish();
      p.gusts.push_back(d);
    }
  }
  w.finish();
  return p;
}

TurbulenceLevel turbulence_level(const std::string& name) {
  if (name == "light") return TurbulenceLevel::kLight;
  if (name == "moderate") return TurbulenceLevel::kModerate;
  if (name == "severe") return TurbulenceLevel::kSevere;
  throw std::invalid_argument("turbulence: expected light, moderate or severe, got '" + name + "'");
}

// The `turbulence: {field: ...}` block (scenario.h): checked here as the field would be
// when drawn, so a bad grid names its key at load.
TurbulenceFieldGrid read_turbulence_field(const ConfigNode& node) {
  MapReader f(node);
  TurbulenceFieldGrid g;
  g.reference_height_m = f.positive("reference_height_m");
  if (f.optional("spacing_m")) g.spacing_m = f.positive("spacing_m");
  if (const auto c = f.optional("cells")) {
    const std::vector<double> v = c->as_doubles();
    if (v.size() != 3) c->fail("expected three cell counts [x, y, z]");
    for (std::size_t i = 0; i < 3; ++i) {
      if (v[i] != std::floor(v[i]) || v[i] < 4 || v[i] > (1 << 24) || static_cast<long long>(v[i]) % 2 != 0) {
        c->fail("expected even whole counts >= 4");
      }
      g.cells[i] = static_cast<int>(v[i]);
    }
  }
  if (f.optional("line_cells")) g.line_cells = f.positive_int("line_cells");
  TurbulenceFieldParams check;
  check.scales = {1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  check.cells = g.cells;
  check.spacing_m = g.spacing_m;
  check.line_cells = g.line_cells;
  try {
    check_turbulence_field_params(check);
  } catch (const std::invalid_argument& e) {
    node.fail(e.what());
  }
  f.finish();
  return g;
}

// The `turbulence:` block (scenario.h).
AirframeTurbulenceParams read_turbulence(const ConfigNode& node) {
  MapReader t(node);
  AirframeTurbulenceParams p;
  p.form = t.choice("model", {"dryden", "von_karman"}) == "dryden" ? TurbulenceForm::kDryden
                                                                   : TurbulenceForm::kVonKarman;
  p.level = turbulence_level(t.choice("level", {"light", "moderate", "severe"}));
  if (t.optional("wind_20ft_mps")) p.wind_at_20ft_mps = t.non_negative("wind_20ft_mps");
  if (t.optional("min_speed_mps")) p.min_speed_mps = t.positive("min_speed_mps");
  const ConfigNode n = t.required("seed");
  const int seed = n.as_int();
  if (seed < 0) n.fail("must be >= 0");
  p.seed = static_cast<std::uint64_t>(seed);
  if (const auto f = t.optional("field")) p.field = read_turbulence_field(*f);
  t.finish();
  return p;
}

}  // namespace

void set_turbulence(Scenario& s, const std::string& level, std::uint64_t seed) {
  AirframeTurbulenceParams p;
  p.level = turbulence_level(level);
  p.seed = seed;
  s.turbulence = p;
}

Scenario load_scenario_file(const std::string& path) { return load_scenario(ConfigNode::load_file(path)); }

Scenario load_scenario(const ConfigNode& root) {
  namespace fs = std::filesystem;
  const std::string& path = root.file();
  const std::string base = fs::path(path).parent_path().string();
  auto relative = [&](const std::string& p) { return (fs::path(base) / p).lexically_normal().string(); };

  MapReader top(root);
  MapReader m(top.required("scenario"));
  Scenario s;
  s.file = path;
  s.name = m.required_string("name");
  {
    const ConfigNode v = m.required("vehicle_id");
    const int id = v.as_int();
    if (id < 1) v.fail("must be >= 1");
    s.vehicle_id = static_cast<std::uint32_t>(id);
  }
  s.aircraft_file = relative(m.required_string("aircraft"));
  if (!fs::exists(s.aircraft_file)) m.required("aircraft").fail("no such file: " + s.aircraft_file);
  {
    const ConfigNode sn = m.required("sensors");
    const std::string f = relative(sn.as_string());
    if (!fs::exists(f)) sn.fail("no such file: " + f);
    s.sensors = load_sensor_file(f);
  }
  {
    const ConfigNode n = m.required("seed");
    const int seed = n.as_int();
    if (seed < 0) n.fail("must be >= 0");
    s.seed = static_cast<std::uint64_t>(seed);
  }
  {
    MapReader o(m.required("origin"));
    s.origin.latitude_deg = o.required_double("latitude_deg");
    s.origin.longitude_deg = o.required_double("longitude_deg");
    s.origin.altitude_msl_m = o.required_double("altitude_msl_m");
    if (std::abs(s.origin.latitude_deg) > 89.0) o.required("latitude_deg").fail("must be within +-89 deg");
    if (std::abs(s.origin.longitude_deg) > 180.0) o.required("longitude_deg").fail("must be within +-180 deg");
    o.finish();
  }
  {
    const std::string utc = "2026-01-01T00:00:00Z";
    const auto node = m.optional("start_utc");
    try {
      s.start_utc_usec = parse_utc_usec(node ? node->as_string() : utc);
    } catch (const std::invalid_argument& e) {
      node->fail(e.what());
    }
  }
  {
    MapReader i(m.required("initial"));
    const std::string kind = i.choice("kind", {"trim", "ground"});
    s.initial.heading_rad = deg_to_rad(i.required_double("heading_deg"));
    if (kind == "trim") {
      s.initial.rotor_speed_radps = i.positive("rotor_speed_radps");
      s.initial.kind = InitialCondition::Kind::kTrim;
      s.initial.airspeed_mps = i.non_negative("airspeed_mps");
      s.initial.altitude_m = i.positive("altitude_m");
    } else {
      s.initial.kind = InitialCondition::Kind::kGround;
      s.initial.rotor_speed_radps = i.non_negative("rotor_speed_radps");  // 0: at rest
      s.initial.collective_rad = deg_to_rad(i.required_double("collective_deg"));
    }
    i.finish();
  }
  {
    const auto uniform = m.optional("wind_ned_mps");
    const auto field = m.optional("wind");
    if (uniform.has_value() == field.has_value()) {
      m.node().fail("give exactly one of wind_ned_mps (uniform, steady) and wind (mean wind, shear, gusts)");
    }
    if (uniform) {
      const auto v = uniform->as_doubles();
      if (v.size() != 3) uniform->fail("expected [north, east, down] in m/s");
      s.wind_ned_mps = Vec3(v[0], v[1], v[2]);
    } else {
      s.wind = read_wind_field(*field);
    }
  }
  if (const auto t = m.optional("turbulence")) s.turbulence = read_turbulence(*t);
  s.temperature_offset_k = m.required_double("temperature_offset_k");
  {
    MapReader t(m.required("timing"));
    s.mode = t.choice("mode", {"lockstep", "realtime"}) == "lockstep" ? SimModeKind::kLockstep
                                                                      : SimModeKind::kRealtime;
    s.frame_s = t.positive("frame_s");
    s.steps_per_frame = t.positive_int("steps_per_frame");
    const double ns = s.frame_s * 1e9 / s.steps_per_frame;
    if (std::abs(ns - std::round(ns)) > 1e-3) t.required("frame_s").fail("the step length must be a whole number of ns");
    t.finish();
  }
  {
    MapReader l(m.required("lockstep"));
    s.command_timeout_s = l.positive("command_timeout_s");
    const std::string p = l.choice("timeout_policy", {"hold_last", "hold_trim", "stop"});
    s.timeout_policy = p == "hold_last" ? TimeoutPolicyKind::kHoldLast
                       : p == "hold_trim" ? TimeoutPolicyKind::kHoldTrim
                                          : TimeoutPolicyKind::kStop;
    l.finish();
  }
  s.no_controller = m.choice("no_controller", {"hold", "free_run"}) == "hold" ? NoControllerPolicy::kHold
                                                                            : NoControllerPolicy::kFreeRun;
  s.status_period_frames = m.positive_int("status_period_frames");
  if (const auto f = m.optional("faults")) s.faults = read_fault_script(*f, s.frame_s);
  m.finish();
  top.finish();
  try {  // the sensor rates must divide this scenario's frame rate
    SensorSuite check(s.sensors, s.origin, s.frame_s, 0);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(path + ": scenario.sensors: " + e.what());
  }
  return s;
}

}  // namespace evtol
