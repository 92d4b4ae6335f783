#include "sim_core/sim/fault_script.h"

#include <cmath>

#include "common/config_node.h"

namespace evtol {
namespace {

// A time key in seconds or a frame key, whichever is given (exactly one of them).
std::optional<std::uint64_t> frame_of(MapReader& m, const ConfigNode& node, const char* seconds_key,
                                      const char* frame_key, double frame_s, bool required) {
  const auto s = m.optional(seconds_key);
  const auto f = m.optional(frame_key);
  if (s && f) node.fail(std::string("give ") + seconds_key + " or " + frame_key + ", not both");
  if (s) {
    const double t = s->as_double();
    if (!(t >= 0.0 && t < 1e7)) s->fail("expected a time in 0..1e7 s");
    return static_cast<std::uint64_t>(std::llround(t / frame_s));
  }
  if (f) {
    const int k = f->as_int();
    if (k < 0) f->fail("must be >= 0");
    return static_cast<std::uint64_t>(k);
  }
  if (required) node.fail(std::string("expected ") + seconds_key + " or " + frame_key);
  return std::nullopt;
}

}  // namespace

std::vector<ScriptedFault> read_fault_script(const ConfigNode& list, double frame_s) {
  std::vector<ScriptedFault> out;
  if (!list.is_sequence()) list.fail("expected a list of faults, each {at_s: T, <what>: ..., ...}");
  for (const ConfigNode& n : list.elements()) {
    if (!n.is_map()) n.fail("expected a map {at_s: T, <what>: ...}");
    MapReader m(n);
    ScriptedFault f;
    f.where = n.file() + ": " + n.path() + " (line " + std::to_string(n.raw().Mark().line + 1) + ")";
    f.frame = *frame_of(m, n, "at_s", "at_frame", frame_s, true);
    f.until_frame = frame_of(m, n, "until_s", "until_frame", frame_s, false);
    if (f.until_frame && *f.until_frame <= f.frame) n.fail("until must come after at");
    const auto sensor = m.optional("sensor");
    const auto actuator = m.optional("actuator");
    const auto rotor = m.optional("rotor_failure");
    const auto motor = m.optional("motor_failure");
    const auto drive = m.optional("drive_current_limit");
    const auto strings = m.optional("cell_strings_lost");
    const int what = !!sensor + !!actuator + !!rotor + !!motor + !!drive + !!strings;
    if (what != 1) {
      n.fail("expected exactly one of sensor, actuator, rotor_failure, motor_failure, drive_current_limit, "
             "cell_strings_lost");
    }
    if (sensor) {
      f.kind = ScriptedFault::Kind::kSensor;
      const auto c = sensor_channel_named(sensor->as_string());
      if (!c) sensor->fail("unknown sensor '" + sensor->as_string() + "': accel, gyro, magnetometer, barometer, airspeed or gnss");
      f.sensor = *c;
      const ConfigNode mode = m.required("mode");
      const auto md = sensor_fault_mode_named(mode.as_string());
      if (!md) mode.fail("unknown sensor fault mode '" + mode.as_string() + "': freeze, bias, drift, noise_scale, spikes or dropout");
      f.sensor_mode = *md;
      const bool valued = *md != SensorFaultMode::kFreeze && *md != SensorFaultMode::kDropout;
      if (valued) f.value = m.required_double("value");
      if (*md == SensorFaultMode::kSpikes) f.probability = m.required_double("probability");
    } else if (actuator) {
      f.kind = ScriptedFault::Kind::kActuator;
      f.target = actuator->as_string();
      const ConfigNode mode = m.required("mode");
      const auto md = actuator_fault_mode_named(mode.as_string());
      if (!md) mode.fail("unknown actuator fault mode '" + mode.as_string() + "': stuck, rate_limit, effectiveness, hard_over or reversed");
      f.actuator_mode = *md;
      if (*md != ActuatorFaultMode::kReversed) f.value = m.required_double("value");
    } else {
      if (f.until_frame) n.fail("a rotor, motor or powertrain fault stays until a reset or CLEAR_FAULTS: no until");
      if (rotor) f.kind = ScriptedFault::Kind::kRotorFailure, f.target = rotor->as_string();
      if (motor) f.kind = ScriptedFault::Kind::kMotorFailure, f.target = motor->as_string();
      if (drive) {
        f.kind = ScriptedFault::Kind::kDriveCurrentLimit;
        f.target = drive->as_string();
        f.value = m.required_double("value");
      }
      if (strings) {
        f.kind = ScriptedFault::Kind::kCellStringsLost;
        const int k = strings->as_int();
        if (k < 1) strings->fail("must be >= 1");
        f.value = k;
      }
    }
    m.finish();
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace evtol
