#include "io_adapters/can/can_hil.h"

#include <cmath>
#include <functional>
#include <set>

#include "sim_core/math/units.h"
#include "sim_core/environment/air_data_relations.h"

namespace evtol::can {
namespace {

constexpr std::size_t kRemembered = 64;

struct SensorField {
  std::string name;
  std::function<double(const SensorFrame&)> get;
  std::function<void(SensorFrame&, double)> set;
};

const std::vector<SensorField>& sensor_fields() {
  static const std::vector<SensorField> f = [] {
    std::vector<SensorField> v;
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      const std::string a = axes[i];
      v.push_back({"specific_force_" + a + "_mps2", [i](const SensorFrame& s) { return s.imu.specific_force_body_mps2[i]; },
                   [i](SensorFrame& s, double x) { s.imu.specific_force_body_mps2[i] = x; }});
      v.push_back({"angular_rate_" + a + "_radps", [i](const SensorFrame& s) { return s.imu.angular_rate_body_radps[i]; },
                   [i](SensorFrame& s, double x) { s.imu.angular_rate_body_radps[i] = x; }});
      v.push_back({"magnetic_field_" + a + "_gauss", [i](const SensorFrame& s) { return s.magnetic_field_body_gauss[i]; },
                   [i](SensorFrame& s, double x) { s.magnetic_field_body_gauss[i] = x; }});
    }
    v.push_back({"pressure_altitude_m", [](const SensorFrame& s) { return s.baro.pressure_altitude_m; },
                 [](SensorFrame& s, double x) { s.baro.pressure_altitude_m = x; }});
    v.push_back({"static_temperature_k", [](const SensorFrame& s) { return s.baro.temperature_k; },
                 [](SensorFrame& s, double x) { s.baro.temperature_k = x; }});
    v.push_back({"static_pressure_pa", [](const SensorFrame& s) { return s.baro.pressure_pa; },
                 [](SensorFrame& s, double x) { s.baro.pressure_pa = x; }});
    v.push_back({"differential_pressure_pa", [](const SensorFrame& s) { return s.air.differential_pressure_pa; },
                 [](SensorFrame& s, double x) { s.air.differential_pressure_pa = x; }});
    v.push_back({"latitude_deg", [](const SensorFrame& s) { return s.gnss.position.latitude_deg; },
                 [](SensorFrame& s, double x) { s.gnss.position.latitude_deg = x; }});
    v.push_back({"longitude_deg", [](const SensorFrame& s) { return s.gnss.position.longitude_deg; },
                 [](SensorFrame& s, double x) { s.gnss.position.longitude_deg = x; }});
    v.push_back({"altitude_msl_m", [](const SensorFrame& s) { return s.gnss.position.altitude_msl_m; },
                 [](SensorFrame& s, double x) { s.gnss.position.altitude_msl_m = x; }});
    v.push_back({"fix_type", [](const SensorFrame& s) { return static_cast<double>(s.gnss.fix_type); },
                 [](SensorFrame& s, double x) { s.gnss.fix_type = static_cast<int>(x); }});
    v.push_back({"satellites", [](const SensorFrame& s) { return static_cast<double>(s.gnss.satellites); },
                 [](SensorFrame& s, double x) { s.gnss.satellites = static_cast<int>(x); }});
    v.push_back({"horizontal_accuracy_m", [](const SensorFrame& s) { return s.gnss.horizontal_accuracy_m; },
                 [](SensorFrame& s, double x) { s.gnss.horizontal_accuracy_m = x; }});
    v.push_back({"vertical_accuracy_m", [](const SensorFrame& s) { return s.gnss.vertical_accuracy_m; },
                 [](SensorFrame& s, double x) { s.gnss.vertical_accuracy_m = x; }});
    const char* vel[] = {"vel_north_mps", "vel_east_mps", "vel_down_mps"};
    for (int i = 0; i < 3; ++i) {
      v.push_back({vel[i], [i](const SensorFrame& s) { return s.gnss.vel_ned_mps[i]; },
                   [i](SensorFrame& s, double x) { s.gnss.vel_ned_mps[i] = x; }});
    }
    v.push_back({"fix_time_us", [](const SensorFrame& s) { return static_cast<double>(s.gnss.fix_time_ns / 1000); },
                 [](SensorFrame& s, double x) { s.gnss.fix_time_ns = static_cast<std::int64_t>(x) * 1000; }});
    v.push_back({"sample_time_us", [](const SensorFrame& s) { return static_cast<double>(s.time_ns / 1000); },
                 [](SensorFrame& s, double x) { s.time_ns = static_cast<std::int64_t>(x) * 1000; }});
    return v;
  }();
  return f;
}

const SensorField* sensor_field(const std::string& n) {
  for (const SensorField& f : sensor_fields()) {
    if (n == f.name) return &f;
  }
  return nullptr;
}

// "collective_deg_3" -> ("collective_deg", 3); index -1 without a numeric suffix.
std::pair<std::string, int> indexed(const std::string& n) {
  const auto u = n.rfind('_');
  if (u == std::string::npos || u + 1 >= n.size()) return {n, -1};
  for (std::size_t i = u + 1; i < n.size(); ++i) {
    if (n[i] < '0' || n[i] > '9') return {n, -1};
  }
  if (n.size() - u - 1 > 6) return {n, -1};  // no aircraft has a million rotors: not an index
  return {n.substr(0, u), std::stoi(n.substr(u + 1))};
}

std::string at(const Dbc& d, int line) { return d.file + ":" + std::to_string(line); }

CanFrame frame_for(const DbcMessage& m) {
  CanFrame f;
  f.id = m.id;
  f.extended = m.extended;
  f.fd = m.length > 8;
  f.len = static_cast<std::uint8_t>(m.length);
  return f;
}

std::uint64_t u64(double v) { return v > 0.0 ? static_cast<std::uint64_t>(std::llround(v)) : 0; }

}  // namespace

CanHilLayout::CanHilLayout(Dbc dbc, int r, int s, std::string sim_node, std::string fc_node)
    : rotors(r), surfaces(s), dbc_(std::move(dbc)) {
  std::set<std::string> commanded;
  for (const DbcMessage& m : dbc_.messages) {
    if (m.transmitter == sim_node) {
      sim_messages.push_back(&m);
      for (const DbcSignal& sg : m.signals) {
        if (!sensor_field(sg.name)) {
          throw DbcError(at(dbc_, sg.line) + ": signal " + sg.name + " of " + m.name + " (sent by " + sim_node +
                         ") is not a sensor quantity this adapter knows (io_adapters/can/can_hil.h)");
        }
        if (sg.name == "sample_time_us") {
          if (sync) throw DbcError(at(dbc_, sg.line) + ": sample_time_us in two messages");
          sync = &m;
        }
      }
    } else if (m.transmitter == fc_node) {
      fc_messages.push_back(&m);
      for (const DbcSignal& sg : m.signals) {
        const auto [base, i] = indexed(sg.name);
        const bool per_rotor = base == "collective_deg" || base == "tilt_deg" || base == "rotor_speed_radps";
        bool ok = (per_rotor && i >= 0 && i < rotors) || (base == "surface_deg" && i >= 0 && i < surfaces) ||
                  sg.name == "rotor_speed_radps" || sg.name == "armed" || sg.name == "answered_time_us";
        if (!ok) {
          throw DbcError(at(dbc_, sg.line) + ": signal " + sg.name + " of " + m.name + " (sent by " + fc_node +
                         ") is not a command of this aircraft (" + std::to_string(rotors) + " rotors, " +
                         std::to_string(surfaces) + " surfaces; io_adapters/can/can_hil.h)");
        }
        if (!commanded.insert(sg.name).second) throw DbcError(at(dbc_, sg.line) + ": " + sg.name + " in two messages");
        if (sg.name == "answered_time_us") status = &m;
      }
    }
  }
  const std::string whole = dbc_.file;
  if (!sync) throw DbcError(whole + ": no message of " + sim_node + " carries sample_time_us (the sync)");
  if (!status) throw DbcError(whole + ": no message of " + fc_node + " carries answered_time_us (the status)");
  auto need = [&](const std::string& n) {
    if (!commanded.count(n)) throw DbcError(whole + ": no signal " + n + ": the aircraft's actuator would have no command");
  };
  for (int i = 0; i < rotors; ++i) {
    need("collective_deg_" + std::to_string(i));
    need("tilt_deg_" + std::to_string(i));
    if (!commanded.count("rotor_speed_radps")) need("rotor_speed_radps_" + std::to_string(i));
  }
  for (int k = 0; k < surfaces; ++k) need("surface_deg_" + std::to_string(k));
  need("armed");
}

CanSimSession::CanSimSession(const CanHilLayout& layout, ActuatorLayout actuators)
    : layout_(layout), actuators_(std::move(actuators)) {
  if (layout.rotors != actuators_.rotor_count() || layout.surfaces != actuators_.control_surface_count()) {
    throw DbcError(layout.dbc().file + ": a layout for " + std::to_string(layout.rotors) + " rotors and " +
                   std::to_string(layout.surfaces) + " surfaces; the aircraft has " +
                   std::to_string(actuators_.rotor_count()) + " and " +
                   std::to_string(actuators_.control_surface_count()));
  }
  if (actuators_.limits.throttle_rotors) {
    throw DbcError(layout.dbc().file + ": the CAN layout carries rotor speeds; the aircraft '" +
                   actuators_.aircraft_name + "' takes rotor throttle (no throttle signals yet)");
  }
}

std::vector<CanFrame> CanSimSession::encode_sample(const SensorFrame& s) {
  std::vector<CanFrame> out;
  const std::int64_t t_ms = s.time_ns / 1000000;
  auto encode = [&](const DbcMessage& m) {
    CanFrame f = frame_for(m);
    for (const DbcSignal& sg : m.signals) {
      if (!sg.encode(sensor_field(sg.name)->get(s), {f.data.data(), f.len})) ++stats_.saturated;
    }
    out.push_back(f);
  };
  for (const DbcMessage* m : layout_.sim_messages) {
    if (m == layout_.sync) continue;
    if (m->cycle_time_ms <= 0 || t_ms % m->cycle_time_ms == 0) encode(*m);
  }
  encode(*layout_.sync);
  const std::uint64_t t_us = s.time_ns > 0 ? static_cast<std::uint64_t>(s.time_ns / 1000) : 0;
  sent_.push_back({t_us, {s.frame, s.time_ns}});
  if (sent_.size() > kRemembered) sent_.pop_front();
  stats_.frames_sent += out.size();
  return out;
}

std::vector<CanAnswer> CanSimSession::receive(const std::vector<CanFrame>& frames) {
  std::vector<CanAnswer> answers;
  for (const CanFrame& f : frames) {
    ++stats_.frames_received;
    const DbcMessage* m = layout_.dbc().message(f.id, f.extended);
    bool ours = false;
    for (const DbcMessage* c : layout_.fc_messages) ours = ours || c == m;
    if (!m || !ours || f.remote) {
      ++stats_.unknown_ids;
      continue;
    }
    if (f.len != m->length) {
      ++stats_.wrong_lengths;
      continue;
    }
    for (const DbcSignal& sg : m->signals) values_[sg.name] = sg.decode({f.data.data(), f.len});
    if (m != layout_.status) continue;
    const std::uint64_t t = u64(values_["answered_time_us"]);
    const std::pair<std::uint64_t, std::int64_t>* match = nullptr;
    for (auto it = sent_.rbegin(); it != sent_.rend(); ++it) {
      if (it->first <= t) {
        match = &it->second;
        break;
      }
    }
    if (!match) {
      ++stats_.stale_answers;
      continue;
    }
    CanAnswer a;
    a.frame = match->first;
    a.sim_time_ns = match->second;
    a.controls = actuators_.make_controls();
    bool complete = true;
    auto value = [&](const std::string& n) {
      const auto it = values_.find(n);
      if (it == values_.end()) {
        complete = false;
        return 0.0;
      }
      return it->second;
    };
    for (int i = 0; i < layout_.rotors; ++i) {
      const std::string k = std::to_string(i);
      const auto u = static_cast<std::size_t>(i);
      a.controls.rotor_collective_rad[u] = deg_to_rad(value("collective_deg_" + k));
      a.controls.tilt_cmd_rad[u] = deg_to_rad(value("tilt_deg_" + k));
      a.controls.rotor_speed_radps[u] =
          values_.count("rotor_speed_radps") ? value("rotor_speed_radps") : value("rotor_speed_radps_" + k);
    }
    for (int k = 0; k < layout_.surfaces; ++k) {
      a.controls.deflection_rad[static_cast<std::size_t>(k)] = deg_to_rad(value("surface_deg_" + std::to_string(k)));
    }
    a.armed = value("armed") >= 0.5;
    if (!a.armed) std::fill(a.controls.rotor_speed_radps.begin(), a.controls.rotor_speed_radps.end(), 0.0);
    if (!complete) {  // a status before every command frame arrived once: nothing to apply yet
      ++stats_.incomplete_answers;
      continue;
    }
    ++stats_.answers;
    answers.push_back(std::move(a));
  }
  return answers;
}

std::optional<SensorFrame> CanFcSession::receive(const CanFrame& f) {
  ++stats_.frames_received;
  const DbcMessage* m = layout_.dbc().message(f.id, f.extended);
  bool ours = false;
  for (const DbcMessage* c : layout_.sim_messages) ours = ours || c == m;
  if (!m || !ours || f.remote) {
    ++stats_.unknown_ids;
    return std::nullopt;
  }
  if (f.len != m->length) {
    ++stats_.wrong_lengths;
    return std::nullopt;
  }
  for (const DbcSignal& sg : m->signals) values_[sg.name] = sg.decode({f.data.data(), f.len});
  if (m != layout_.sync) return std::nullopt;
  SensorFrame s;
  for (const auto& [name, v] : values_) sensor_field(name)->set(s, v);
  s.time_ns = static_cast<std::int64_t>(u64(values_["sample_time_us"])) * 1000;
  s.gnss.fix_time_ns = static_cast<std::int64_t>(u64(values_.count("fix_time_us") ? values_["fix_time_us"] : 0.0)) * 1000;
  s.frame = count_++;
  s.new_mask = kSensorImu | kSensorMag | kSensorBaro | kSensorAirData;
  if (values_.count("fix_time_us") && s.gnss.fix_time_ns != last_fix_ns_) {
    s.new_mask |= kSensorGnss;
    last_fix_ns_ = s.gnss.fix_time_ns;
  }
  const double qc = s.air.differential_pressure_pa;
  s.air.indicated_airspeed_mps = air_data::airspeed_from_impact_pressure(qc, air_data::kP0_pa, air_data::kT0_k);
  s.air.true_airspeed_mps = s.baro.pressure_pa > 0.0 && s.baro.temperature_k > 0.0
                                ? air_data::airspeed_from_impact_pressure(qc, s.baro.pressure_pa, s.baro.temperature_k)
                                : 0.0;
  s.vanes_present = false;
  return s;
}

std::vector<CanFrame> CanFcSession::encode_command(const AircraftControls& c, bool armed, std::uint64_t t_us) {
  std::vector<CanFrame> out;
  auto value = [&](const std::string& n) -> double {
    if (n == "armed") return armed ? 1.0 : 0.0;
    if (n == "answered_time_us") return static_cast<double>(t_us);
    if (n == "rotor_speed_radps") return c.rotor_speed_radps.front();
    const auto [base, i] = indexed(n);
    const auto u = static_cast<std::size_t>(i);
    if (base == "collective_deg") return rad_to_deg(c.rotor_collective_rad.at(u));
    if (base == "tilt_deg") return rad_to_deg(c.tilt_cmd_rad.at(u));
    if (base == "rotor_speed_radps") return c.rotor_speed_radps.at(u);
    return rad_to_deg(c.deflection_rad.at(u));  // surface_deg_<k> (the layout checked the names)
  };
  auto encode = [&](const DbcMessage& m) {
    CanFrame f = frame_for(m);
    for (const DbcSignal& sg : m.signals) {
      if (!sg.encode(value(sg.name), {f.data.data(), f.len})) ++stats_.saturated;
    }
    out.push_back(f);
  };
  for (const DbcMessage* m : layout_.fc_messages) {
    if (m != layout_.status) encode(*m);
  }
  encode(*layout_.status);
  stats_.frames_sent += out.size();
  return out;
}

}  // namespace evtol::can
