#include "sim_core/sim/actuator_faults.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "common/number_text.h"

namespace evtol {
namespace {

constexpr std::array<const char*, 6> kActuatorFaultModeNames = {"none", "stuck", "rate_limit", "effectiveness", "hard_over",
                                                   "reversed"};

// The channel's value in a set of controls (const or not); a rotor's drive command is its
// throttle where the rotors take throttle.
template <class Controls>
auto& value_of(Controls& c, int channel, int n, bool throttle) {
  const auto i = static_cast<std::size_t>(channel % n);
  switch (channel / n) {
    case 0: return throttle ? c.rotor_throttle[i] : c.rotor_speed_radps[i];
    case 1: return c.rotor_collective_rad[i];
    case 2: return c.tilt_cmd_rad[i];
    default: return c.deflection_rad[static_cast<std::size_t>(channel - 3 * n)];
  }
}

}  // namespace

const char* to_string(ActuatorFaultMode m) { return kActuatorFaultModeNames[static_cast<std::size_t>(m)]; }

std::optional<ActuatorFaultMode> actuator_fault_mode_named(std::string_view name) {
  for (std::size_t i = 1; i < kActuatorFaultModeNames.size(); ++i) {
    if (name == kActuatorFaultModeNames[i]) return static_cast<ActuatorFaultMode>(i);
  }
  return std::nullopt;
}

ActuatorFaultStage::ActuatorFaultStage(const ActuatorLayout& layout, std::vector<double> nominal_rate_per_s)
    : rotors_(layout.rotor_names), surfaces_(layout.surface_names), limits_(layout.limits) {
  const std::size_t n = 3 * rotors_.size() + surfaces_.size();
  modes_.assign(n, ActuatorFaultMode::kNone);
  values_.assign(n, 0.0);
  nominal_rate_ = nominal_rate_per_s.empty() ? std::vector<double>(n, std::numeric_limits<double>::infinity())
                                             : std::move(nominal_rate_per_s);
  if (nominal_rate_.size() != n) throw std::invalid_argument("actuator rates: one per channel");
  for (double r : nominal_rate_) nominal_rated_ += std::isfinite(r) ? 1 : 0;
}

double ActuatorFaultStage::rate_of(std::size_t c) const {
  const double fault = modes_[c] == ActuatorFaultMode::kRateLimit ? values_[c] : std::numeric_limits<double>::infinity();
  return std::min(fault, nominal_rate_[c]);
}

std::string ActuatorFaultStage::channel_name(int channel) const {
  const int n = static_cast<int>(rotors_.size());
  if (channel < 0 || channel >= channel_count()) return "channel " + std::to_string(channel);
  static constexpr std::array<const char*, 3> kRotorParts = {"speed:", "collective:", "tilt:"};
  if (channel < 3 * n) {
    const char* part = channel < n && limits_.throttle_rotors ? "throttle:" : kRotorParts[static_cast<std::size_t>(channel / n)];
    return part + rotors_[static_cast<std::size_t>(channel % n)];
  }
  return "surface:" + surfaces_[static_cast<std::size_t>(channel - 3 * n)];
}

std::optional<int> ActuatorFaultStage::channel_named(std::string_view name) const {
  for (int c = 0; c < channel_count(); ++c) {
    if (channel_name(c) == name) return c;
  }
  return std::nullopt;
}

void ActuatorFaultStage::set(int channel, ActuatorFaultMode m, double value) {
  if (channel < 0 || channel >= channel_count()) {
    throw std::invalid_argument("actuator fault: channel " + std::to_string(channel) + " out of 0.." +
                                std::to_string(channel_count() - 1));
  }
  const std::string what = "actuator fault " + channel_name(channel) + " " + to_string(m);
  if (!std::isfinite(value)) throw std::invalid_argument(what + ": value is not finite");
  const int n = static_cast<int>(rotors_.size());
  const bool speed = channel < n;
  if (m == ActuatorFaultMode::kRateLimit && !(value > 0.0)) {
    throw std::invalid_argument(what + ": the rate must be > 0 per second, got " + number_text(value));
  }
  if (m == ActuatorFaultMode::kEffectiveness && !(value >= 0.0 && value <= 1.0)) {
    throw std::invalid_argument(what + ": the effectiveness must be in 0..1, got " + number_text(value));
  }
  if (m == ActuatorFaultMode::kHardOver && value != 1.0 && value != -1.0) {
    throw std::invalid_argument(what + ": the direction must be +1 (to the maximum) or -1 (the minimum), got " +
                                number_text(value));
  }
  const char* drive = limits_.throttle_rotors ? "a rotor throttle" : "a rotor speed";
  if (m == ActuatorFaultMode::kReversed && speed) throw std::invalid_argument(what + ": " + drive + " cannot reverse");
  if (m == ActuatorFaultMode::kStuck && speed && value < 0.0) {
    throw std::invalid_argument(what + ": " + drive + " is >= 0, got " + number_text(value));
  }
  if (m == ActuatorFaultMode::kStuck && speed && limits_.throttle_rotors && value > 1.0) {
    throw std::invalid_argument(what + ": a rotor throttle is <= 1, got " + number_text(value));
  }
  const auto c = static_cast<std::size_t>(channel);
  if (modes_[c] == ActuatorFaultMode::kNone) ++active_;
  if (modes_[c] == ActuatorFaultMode::kRateLimit) --rate_limited_;
  if (m == ActuatorFaultMode::kRateLimit) ++rate_limited_;
  modes_[c] = m;
  values_[c] = value;
}

void ActuatorFaultStage::clear() {
  std::fill(modes_.begin(), modes_.end(), ActuatorFaultMode::kNone);
  active_ = rate_limited_ = 0;
}

void ActuatorFaultStage::clear(int channel) {
  if (channel < 0 || channel >= channel_count()) return;
  const auto c = static_cast<std::size_t>(channel);
  if (modes_[c] != ActuatorFaultMode::kNone) --active_;
  if (modes_[c] == ActuatorFaultMode::kRateLimit) --rate_limited_;
  modes_[c] = ActuatorFaultMode::kNone;
}

std::vector<std::string> ActuatorFaultStage::active() const {
  std::vector<std::string> out;
  for (int c = 0; c < channel_count(); ++c) {
    const ActuatorFaultMode m = modes_[static_cast<std::size_t>(c)];
    if (m == ActuatorFaultMode::kNone) continue;
    std::string f = channel_name(c);
    f.append(":").append(to_string(m));
    if (m != ActuatorFaultMode::kReversed) f.append(":").append(number_text(values_[static_cast<std::size_t>(c)]));
    out.push_back(std::move(f));
  }
  return out;
}

void ActuatorFaultStage::target(const AircraftControls& command, AircraftControls& out) const {
  out = command;
  if (active_ == 0) return;
  const int n = static_cast<int>(rotors_.size());
  for (int c = 0; c < channel_count(); ++c) {
    const ActuatorFaultMode m = modes_[static_cast<std::size_t>(c)];
    if (m == ActuatorFaultMode::kNone || m == ActuatorFaultMode::kRateLimit) continue;
    const double v = values_[static_cast<std::size_t>(c)];
    double& x = value_of(out, c, n, limits_.throttle_rotors);
    const CommandRange& r = c < n ? (limits_.throttle_rotors ? CommandLimits::kThrottle : limits_.rotor_speed_radps)
                            : c < 2 * n ? limits_.collective_rad
                            : c < 3 * n ? limits_.tilt_rad[static_cast<std::size_t>(c - 2 * n)]
                                        : limits_.deflection_rad;
    switch (m) {
      case ActuatorFaultMode::kStuck: x = v; break;
      case ActuatorFaultMode::kEffectiveness: x *= v; break;
      case ActuatorFaultMode::kHardOver: x = v > 0.0 ? r.max : r.min; break;
      case ActuatorFaultMode::kReversed: x = -x; break;
      default: break;
    }
  }
}

void ActuatorFaultStage::merge(const AircraftControls& target, AircraftControls& effective) const {
  if (!rate_limited()) {
    effective = target;
    return;
  }
  const int n = static_cast<int>(rotors_.size());
  for (int c = 0; c < channel_count(); ++c) {
    if (!std::isfinite(rate_of(static_cast<std::size_t>(c)))) value_of(effective, c, n, limits_.throttle_rotors) = value_of(target, c, n, limits_.throttle_rotors);
  }
}

void ActuatorFaultStage::step(const AircraftControls& target, AircraftControls& effective, double dt_s) const {
  const int n = static_cast<int>(rotors_.size());
  for (int c = 0; c < channel_count(); ++c) {
    const double rate = rate_of(static_cast<std::size_t>(c));
    if (!std::isfinite(rate)) continue;
    const double max_step = rate * dt_s;
    double& x = value_of(effective, c, n, limits_.throttle_rotors);
    x += std::clamp(value_of(target, c, n, limits_.throttle_rotors) - x, -max_step, max_step);
  }
}

}  // namespace evtol
