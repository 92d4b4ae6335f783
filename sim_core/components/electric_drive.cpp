#include "sim_core/components/electric_drive.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace evtol {

namespace {

// The largest fundamental line-to-line peak an inverter makes from its bus: six-step
// (square-wave) operation, 2 sqrt(3) / pi V_bus (Holmes and Lipo, Pulse Width Modulation for
// Power Converters, 2003, ch. 5: space-vector PWM reaches 1 in its linear range).
constexpr double kSixStepModulation = 1.1026577908435840;  // 2 sqrt(3) / pi

class Checker {
 public:
  explicit Checker(const std::string& name) : name_(name.empty() ? "(unnamed)" : name) {}
  void positive(const char* key, double v) const {
    if (!(v > 0.0) || !std::isfinite(v)) fail(key, "must be > 0", v);
  }
  void non_negative(const char* key, double v) const {
    if (!(v >= 0.0) || !std::isfinite(v)) fail(key, "must be >= 0", v);
  }
  void in_range(const char* key, double v, double lo_excl, double hi_incl, const std::string& what) const {
    if (!(v > lo_excl && v <= hi_incl)) fail(key, what, v);
  }
  [[noreturn]] void fail(const char* key, const std::string& what, double v) const {
    std::ostringstream os;
    os << "drive '" << name_ << "': " << key << " " << what << ", got " << v;
    throw std::invalid_argument(os.str());
  }

 private:
  std::string name_;
};

double finite_or(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

}  // namespace

ElectricDrive::ElectricDrive(ElectricDriveParams p) : p_(std::move(p)) {
  const Checker c(p_.motor.name);
  const MotorParams& m = p_.motor;
  c.positive("motor.kt_nm_per_a", m.kt_nm_per_a);
  c.positive("motor.resistance_ohm", m.resistance_ohm);
  c.non_negative("motor.no_load_current_a", m.no_load_current_a);
  c.positive("motor.no_load_speed_radps", m.no_load_speed_radps);
  c.positive("motor.max_current_a", m.max_current_a);
  if (!(m.no_load_current_a < m.max_current_a)) {
    c.fail("motor.no_load_current_a", "must be below motor.max_current_a", m.no_load_current_a);
  }
  c.non_negative("motor.inertia_kgm2", m.inertia_kgm2);
  c.positive("gear_ratio", p_.gear_ratio);
  c.in_range("gear_efficiency", p_.gear_efficiency, 0.0, 1.0, "must be in (0, 1]");
  c.in_range("drive_efficiency", p_.drive_efficiency, 0.0, 1.0, "must be in (0, 1]");
  c.in_range("max_modulation", p_.max_modulation, 0.0, kSixStepModulation,
             "must be in (0, 1.1027] (six-step: 2 sqrt(3) / pi)");
  c.positive("drive_max_current_a", p_.drive_max_current_a);
  if (p_.command == DriveCommandKind::kSpeed) {
    c.positive("speed_bandwidth_radps", p_.speed_bandwidth_radps);
  } else {
    c.non_negative("speed_bandwidth_radps", p_.speed_bandwidth_radps);
  }
  c.non_negative("rotor_inertia_kgm2", p_.rotor_inertia_kgm2);
  const double j = shaft_inertia_kgm2();
  c.positive("rotor_inertia_kgm2 + gear_ratio^2 motor.inertia_kgm2", j);

  i0_per_radps_ = m.no_load_current_a / m.no_load_speed_radps;
  // The loop's plant is J dw/dt = n eta_g k_t i (the feed-forward takes the load and the
  // no-load current): kp puts the loop's crossover at w_bw, ki its zero at w_bw / 4.
  kp_ = j * p_.speed_bandwidth_radps / (p_.gear_ratio * p_.gear_efficiency * m.kt_nm_per_a);
  ki_ = kp_ * p_.speed_bandwidth_radps / 4.0;
}

double ElectricDrive::shaft_inertia_kgm2() const {
  return p_.rotor_inertia_kgm2 + p_.gear_ratio * p_.gear_ratio * p_.motor.inertia_kgm2;
}

void ElectricDrive::initial_state(double rotor_speed_radps, std::span<double> x) const {
  if (x.size() != static_cast<std::size_t>(state_size())) {
    throw std::invalid_argument("electric drive: state span of " + std::to_string(x.size()) + " values, expected " +
                                std::to_string(state_size()));
  }
  x[0] = rotor_speed_radps;
  x[1] = 0.0;  // with the feed-forward no integral is needed at zero speed error; without it
               // Powertrain::initial_state finds the one that balances the load
}

double ElectricDrive::rotor_torque_nm(double motor_torque_nm, double motor_speed_radps) const {
  const double n = p_.gear_ratio, eta = p_.gear_efficiency;
  return motor_torque_nm * motor_speed_radps >= 0.0 ? n * eta * motor_torque_nm : n * motor_torque_nm / eta;
}

double ElectricDrive::motor_torque_for_nm(double rotor_torque, double rotor_speed_radps) const {
  const double n = p_.gear_ratio, eta = p_.gear_efficiency;
  return rotor_torque * rotor_speed_radps >= 0.0 ? rotor_torque / (n * eta) : rotor_torque * eta / n;
}

double ElectricDrive::throttle_bus_power_w(const DriveInput& in, double rotor_speed_radps) const {
  const MotorParams& m = p_.motor;
  const double bus_v = std::max(finite_or(in.bus_voltage_v, 0.0), 0.0);
  if (in.motor_failed || !(bus_v > 0.0)) return 0.0;
  const double kt = m.kt_nm_per_a, r = m.resistance_ohm;
  const double emf = kt * (p_.gear_ratio * rotor_speed_radps);  // as evaluate() rounds it
  const double i_lim =
      std::min(m.max_current_a, p_.drive_max_current_a * std::clamp(finite_or(in.max_current_scale, 0.0), 0.0, 1.0));
  const double duty = std::clamp(finite_or(in.command, 0.0), 0.0, 1.0);
  const double i = std::clamp((duty * p_.max_modulation * bus_v - emf) / r, p_.regenerative ? -i_lim : 0.0, i_lim);
  const double vi = (emf + r * i) * i;
  return vi >= 0.0 ? vi / p_.drive_efficiency : vi * p_.drive_efficiency;
}

void ElectricDrive::evaluate(const DriveInput& in, std::span<const double> x, DriveOutput& out,
                             std::span<double> xdot) const {
  if (x.size() != static_cast<std::size_t>(state_size()) ||
      (!xdot.empty() && xdot.size() != static_cast<std::size_t>(state_size()))) {
    throw std::invalid_argument("electric drive: evaluated with state spans of another size than " +
                                std::to_string(state_size()));
  }
  const MotorParams& m = p_.motor;
  const double kt = m.kt_nm_per_a, r = m.resistance_ohm;
  const double w = x[0];
  const double wm = p_.gear_ratio * w;
  const double emf = kt * wm;
  const double i0 = i0_per_radps_ * wm;  // signed with the speed: the drag opposes rotation
  const double load = in.load_torque_nm;
  const double bus_v = std::max(finite_or(in.bus_voltage_v, 0.0), 0.0);
  const double v_max = p_.max_modulation * bus_v;
  const double i_lim =
      std::min(m.max_current_a, p_.drive_max_current_a * std::clamp(finite_or(in.max_current_scale, 0.0), 0.0, 1.0));
  const double i_floor = p_.regenerative ? -i_lim : 0.0;

  double i = 0.0, integral_rate = 0.0;
  bool v_limited = false, c_limited = false;
  if (!in.motor_failed && bus_v > 0.0) {
    double i_cmd = 0.0, err = 0.0;
    if (p_.command == DriveCommandKind::kSpeed) {
      err = in.command - w;
      const double i_ff = p_.torque_feedforward ? motor_torque_for_nm(load, w) / kt + i0 : 0.0;
      i_cmd = kp_ * err + ki_ * x[1] + i_ff;
      // Window: the current limits, and v = e + R i within +-m_max V_bus.
      const double lo_v = (-v_max - emf) / r, hi_v = (v_max - emf) / r;
      const double lo = std::max(i_floor, lo_v), hi = std::min(i_lim, hi_v);
      if (lo <= hi) {
        i = std::clamp(i_cmd, lo, hi);
        v_limited = (i_cmd > hi && hi == hi_v) || (i_cmd < lo && lo == lo_v);
        c_limited = (i_cmd > hi && hi != hi_v) || (i_cmd < lo && lo != lo_v);
      } else {
        // The back-EMF alone exceeds the modulation limit (overspeed for this bus): the
        // window is empty. The drive holds the current at the bound nearest the voltage
        // limit; a non-regenerative one turns off (i = 0; its diodes' conduction, which the
        // neglected winding reactance would limit, is not modelled).
        i = std::clamp(emf > 0.0 ? hi_v : lo_v, i_floor, i_lim);
        v_limited = true;
      }
    } else {
      const double duty = std::clamp(finite_or(in.command, 0.0), 0.0, 1.0);
      i_cmd = (duty * v_max - emf) / r;
      i = std::clamp(i_cmd, i_floor, i_lim);
      c_limited = i != i_cmd;
      v_limited = duty >= 1.0 && !c_limited;
    }
    // The battery's limit: a drive drawing power from the bus gets that share of its current.
    const double scale = std::clamp(finite_or(in.current_scale, 0.0), 0.0, 1.0);
    if ((emf + r * i) * i > 0.0 && scale < 1.0) {
      i *= scale;
      c_limited = true;
    }
    if (p_.command == DriveCommandKind::kSpeed) {
      // Conditional integration: hold the integral while the current is cut short in the
      // direction the error pushes it.
      const bool held = (i < i_cmd && err > 0.0) || (i > i_cmd && err < 0.0);
      integral_rate = held ? 0.0 : err;
    }
  }

  const double tm = kt * (i - i0);
  const double tr = rotor_torque_nm(tm, wm);
  const double v = emf + r * i;
  const double vi = v * i;
  const double bus_p = vi >= 0.0 ? vi / p_.drive_efficiency : vi * p_.drive_efficiency;

  out.rotor_speed_radps = w;
  out.motor_speed_radps = wm;
  out.current_a = i;
  out.motor_torque_nm = tm;
  out.rotor_torque_nm = tr;
  out.phase_voltage_v = v;
  out.shaft_power_w = tr * w;
  out.bus_power_w = bus_p;
  out.copper_loss_w = r * i * i;
  out.iron_friction_loss_w = kt * i0 * wm;
  out.gear_loss_w = tm * wm - tr * w;
  out.drive_loss_w = bus_p - vi;
  out.voltage_limited = v_limited;
  out.current_limited = c_limited;

  if (!xdot.empty()) {
    xdot[0] = (tr - load) / shaft_inertia_kgm2();
    xdot[1] = integral_rate;
  }
}

}  // namespace evtol
