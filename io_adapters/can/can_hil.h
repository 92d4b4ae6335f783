#pragma once
// HIL over CAN with the frame layout from a DBC file (io_adapters/can/dbc.h), both sides,
// without a bus or DDS. Signal names are the vocabulary; which frame holds which signal,
// at what scaling and cycle time, is the DBC's business (config/can/paper_evtol.dbc):
//   sent by the sim node ("SIM"): sample_time_us (the sync message, sent last in a
//     sample: the sample is complete), specific_force_{x,y,z}_mps2,
//     angular_rate_{x,y,z}_radps, magnetic_field_{x,y,z}_gauss, pressure_altitude_m,
//     static_temperature_k, static_pressure_pa, differential_pressure_pa, latitude_deg,
//     longitude_deg, altitude_msl_m, fix_type, satellites, horizontal_accuracy_m,
//     vertical_accuracy_m, vel_{north,east,down}_mps, fix_time_us;
//   sent by the controller node ("FC"): collective_deg_<i>, tilt_deg_<i> for every rotor
//     i, surface_deg_<k> for every control surface k, rotor_speed_radps (all rotors) or
//     rotor_speed_radps_<i>, armed, and answered_time_us (the status message, sent last:
//     the command set for the sample of that time is complete; PX4-style lockstep).
// A DBC whose signals are not this vocabulary, or that leaves an actuator of the
// aircraft without a signal, is refused naming the file and line.
// Frames: each sim message goes out when the sample time is a multiple of its cycle
// time (every sample if it has none); the sync message every sample.

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io_adapters/can/can_frame.h"
#include "io_adapters/can/dbc.h"
#include "idl/contract/actuator_layout.h"
#include "idl/contract/sensor_frame.h"

namespace evtol::can {

struct CanHilStats {
  std::uint64_t frames_sent = 0, frames_received = 0, unknown_ids = 0, wrong_lengths = 0, answers = 0,
                stale_answers = 0, incomplete_answers = 0, saturated = 0;
};

struct CanAnswer {
  std::uint64_t frame = 0;
  std::int64_t sim_time_ns = 0;
  AircraftControls controls;
  bool armed = false;
};

// What both sides share: the checked DBC and where each vocabulary name lives.
class CanHilLayout {
 public:
  // Throws DbcError (file:line) for a DBC that does not fit the vocabulary or the aircraft.
  CanHilLayout(Dbc dbc, int rotors, int surfaces, std::string sim_node = "SIM", std::string fc_node = "FC");
  const Dbc& dbc() const { return dbc_; }
  std::vector<const DbcMessage*> sim_messages, fc_messages;  // in DBC order
  const DbcMessage* sync = nullptr;
  const DbcMessage* status = nullptr;
  int rotors = 0, surfaces = 0;

 private:
  Dbc dbc_;
};

class CanSimSession {
 public:
  CanSimSession(const CanHilLayout& layout, ActuatorLayout actuators);
  std::vector<CanFrame> encode_sample(const SensorFrame& s);
  std::vector<CanAnswer> receive(const std::vector<CanFrame>& frames);
  void reset() { sent_.clear(); }
  const CanHilStats& stats() const { return stats_; }

 private:
  const CanHilLayout& layout_;
  ActuatorLayout actuators_;
  std::map<std::string, double> values_;  // the latest command signal values
  std::deque<std::pair<std::uint64_t, std::pair<std::uint64_t, std::int64_t>>> sent_;  // time_us -> frame, ns
  CanHilStats stats_;
};

class CanFcSession {
 public:
  explicit CanFcSession(const CanHilLayout& layout) : layout_(layout) {}
  // The sample the frames complete (at the sync message), if any.
  std::optional<SensorFrame> receive(const CanFrame& f);
  std::vector<CanFrame> encode_command(const AircraftControls& c, bool armed, std::uint64_t answered_time_us);
  const CanHilStats& stats() const { return stats_; }

 private:
  const CanHilLayout& layout_;
  std::map<std::string, double> values_;
  std::int64_t last_fix_ns_ = -1;
  std::uint64_t count_ = 0;
  CanHilStats stats_;
};

}  // namespace evtol::can
