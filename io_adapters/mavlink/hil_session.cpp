#include "io_adapters/mavlink/hil_session.h"

#include <stdexcept>
#include <string>

#include "io_adapters/mavlink/hil_messages.h"

namespace evtol::mavlink {
namespace {

constexpr std::size_t kRemembered = 64;  // samples an answer may still refer to (1.3 s at 50 Hz)

}  // namespace

HilSimSession::HilSimSession(ChannelMap map, ActuatorLayout layout, HilSessionConfig config)
    : map_(std::move(map)), layout_(std::move(layout)), config_(config) {
  if (map_.rotors != layout_.rotor_count() || map_.surfaces != layout_.control_surface_count()) {
    throw std::invalid_argument("channel map for " + std::to_string(map_.rotors) + " rotors and " +
                                std::to_string(map_.surfaces) + " surfaces, the aircraft has " +
                                std::to_string(layout_.rotor_count()) + " and " +
                                std::to_string(layout_.control_surface_count()));
  }
}

void HilSimSession::append(std::vector<std::uint8_t>& out, const Message& m) {
  const std::vector<std::uint8_t> f = encode_v2(m, seq_.next(), config_.system_id, config_.component_id);
  out.insert(out.end(), f.begin(), f.end());
}

std::vector<std::uint8_t> HilSimSession::encode_sample(const SensorFrame& s, const VehicleTruth* truth) {
  std::vector<std::uint8_t> out;
  if (s.new_mask & kSensorGnss) append(out, hil_gps_from(s));
  append(out, hil_sensor_from(s));
  if (truth && config_.state_every_frames > 0 && s.frame % static_cast<std::uint64_t>(config_.state_every_frames) == 0) {
    append(out, hil_state_quaternion_from(*truth));
  }
  if (s.time_ns >= next_heartbeat_ns_) {
    Message t(system_time());
    t.set("time_boot_ms", static_cast<double>(s.time_ns / 1000000 % 4294967296LL));
    append(out, t);  // time_unix_usec 0: sim time has no calendar
    Message h(heartbeat());
    h.set("type", 21);  // MAV_TYPE_VTOL_TILTROTOR
    h.set("autopilot", 8);  // MAV_AUTOPILOT_INVALID: not an autopilot
    h.set("base_mode", 32);  // MAV_MODE_FLAG_HIL_ENABLED
    h.set("system_status", 4);  // MAV_STATE_ACTIVE
    h.set("mavlink_version", 3);
    append(out, h);
    next_heartbeat_ns_ = s.time_ns + static_cast<std::int64_t>(config_.heartbeat_period_s * 1e9);
  }
  const std::uint64_t t_usec = s.time_ns > 0 ? static_cast<std::uint64_t>(s.time_ns / 1000) : 0;
  sent_.push_back({t_usec, s.frame, s.time_ns});
  if (sent_.size() > kRemembered) sent_.pop_front();
  ++stats_.samples_sent;
  stats_.bytes_sent += out.size();
  return out;
}

std::vector<HilAnswer> HilSimSession::receive(std::span<const std::uint8_t> bytes) {
  stats_.bytes_received += bytes.size();
  std::vector<HilAnswer> answers;
  for (const ParsedFrame& f : parser_.push(bytes)) {
    const std::uint32_t id = f.header.message_id;
    if (id == heartbeat().id) {
      ++stats_.heartbeats_received;
      peer_base_mode_ = static_cast<std::uint8_t>(f.message.get("base_mode"));
      continue;
    }
    if (id != hil_actuator_controls().id) {
      ++stats_.other_messages;
      continue;
    }
    const std::uint64_t t = f.message.get_u64("time_usec");
    const Sent* match = nullptr;
    for (auto it = sent_.rbegin(); it != sent_.rend(); ++it) {
      if (it->time_usec <= t) {
        match = &*it;
        break;
      }
    }
    if (!match) {
      ++stats_.stale_answers;
      continue;
    }
    HilAnswer a;
    a.frame = match->frame;
    a.sim_time_ns = match->time_ns;
    try {
      a.command = map_actuator_controls(map_, f.message, layout_);
    } catch (const std::invalid_argument&) {
      ++stats_.bad_answers;
      continue;
    }
    ++stats_.answers;
    answers.push_back(std::move(a));
  }
  return answers;
}

void HilSimSession::reset() {
  sent_.clear();
  next_heartbeat_ns_ = 0;
}

}  // namespace evtol::mavlink
