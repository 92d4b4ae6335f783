#pragma once
// Actuator faults (docs/hardening.md, "Fault catalogue"): between the command the sim accepted
// and what the actuator does. A channel is one commanded value, numbered across the aircraft
// as the contract orders them:
//   0 .. n-1       rotor speed of rotor i (rad/s), or its throttle (0..1) where the rotors
//                  take throttle (CommandLimits::throttle_rotors)
//   n .. 2n-1      collective of rotor i (rad)
//   2n .. 3n-1     tilt command of rotor i (rad; the joint's own rate and range still act)
//   3n .. 3n+m-1   deflection of control surface j (rad)
// (n rotors, m surfaces), named "speed:<rotor>" (or "throttle:<rotor>"), "collective:<rotor>", "tilt:<rotor>",
// "surface:<surface>". Modes and their value:
//   stuck          the actuator stays at value (the channel's unit), whatever is commanded
//   rate_limit     it follows the command at no more than value per second (units per s),
//                  from where it was when the fault was set, step by step
//   effectiveness  it gives value (0..1) times the command (a damaged surface, a worn servo)
//   hard_over      it runs to the end of its range, value +1 the maximum, -1 the minimum
//                  (the aircraft file's command_limits, or the rotor's tilt range)
//   reversed       it gives minus the command (a reversed servo wire); not for a rotor speed
// One mode per channel at a time (setting another replaces it).
// Besides the faults, each channel may have a nominal rate (the aircraft file's
// `actuator_rates`): the actuator follows its command at no more than that, always; a
// rate_limit fault lowers it further (the smaller of the two acts).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "idl/contract/aircraft_controls.h"
#include "idl/contract/actuator_layout.h"

namespace evtol {

enum class ActuatorFaultMode { kNone, kStuck, kRateLimit, kEffectiveness, kHardOver, kReversed };
const char* to_string(ActuatorFaultMode m);
std::optional<ActuatorFaultMode> actuator_fault_mode_named(std::string_view name);

class ActuatorFaultStage {
 public:
  // The aircraft's actuators and their limits; `nominal_rate_per_s`: per channel (empty:
  // none), infinity where the actuator has no rate of its own.
  explicit ActuatorFaultStage(const ActuatorLayout& layout, std::vector<double> nominal_rate_per_s = {});

  int channel_count() const { return static_cast<int>(modes_.size()); }
  std::string channel_name(int channel) const;
  // The channel named "collective:outer_front_right" (see above), or nullopt.
  std::optional<int> channel_named(std::string_view name) const;

  // Throws std::invalid_argument naming the channel and what is wrong with the value.
  void set(int channel, ActuatorFaultMode m, double value);
  void clear();               // every channel
  void clear(int channel);    // one
  bool any() const { return active_ > 0; }
  // Whether any channel follows its command at a finite rate (step() moves it).
  bool rate_limited() const { return rate_limited_ > 0 || nominal_rated_ > 0; }
  std::vector<std::string> active() const;  // "surface:ruddervator_left:stuck:0.1"

  // What the actuators aim for, given the command: every mode but rate_limit, whose
  // channels are the command (their motion is step()'s).
  void target(const AircraftControls& command, AircraftControls& target) const;
  // `effective` = `target` on every channel that is not rate-limited.
  void merge(const AircraftControls& target, AircraftControls& effective) const;
  // One step of dt s: each rate-limited channel of `effective` moves toward `target`.
  void step(const AircraftControls& target, AircraftControls& effective, double dt_s) const;

 private:
  std::vector<std::string> rotors_, surfaces_;
  CommandLimits limits_;
  std::vector<ActuatorFaultMode> modes_;
  std::vector<double> values_;
  std::vector<double> nominal_rate_;
  int active_ = 0, rate_limited_ = 0, nominal_rated_ = 0;
  double rate_of(std::size_t c) const;  // per second; infinity: none
};

}  // namespace evtol
