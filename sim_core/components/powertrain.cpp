#include "sim_core/components/powertrain.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace evtol {

namespace {
constexpr int kBusPasses = 3;  // see powertrain.h, "The bus"
}

Powertrain::Powertrain(PowertrainParams p) : p_(std::move(p)), battery_(p_.battery) {
  if (p_.drives.empty()) throw std::invalid_argument("powertrain: no drives");
  drives_.reserve(p_.drives.size());
  for (ElectricDriveParams& d : p_.drives) {
    d.command = p_.command;
    drives_.emplace_back(d);
  }
}

int Powertrain::state_size() const { return energy_offset() + 1; }

PowertrainOutput Powertrain::make_output() const {
  PowertrainOutput o;
  o.drives.assign(drives_.size(), DriveOutput{});
  return o;
}

void Powertrain::initial_state(std::span<const double> rotor_speed_radps, std::span<const double> load_torque_nm,
                               std::span<double> x) const {
  if (rotor_speed_radps.size() != drives_.size() || load_torque_nm.size() != drives_.size() ||
      x.size() != static_cast<std::size_t>(state_size())) {
    throw std::invalid_argument("powertrain: initial state sized for another aircraft");
  }
  std::fill(x.begin(), x.end(), 0.0);
  battery_.initial_state(x.subspan(static_cast<std::size_t>(battery_offset()),
                                   static_cast<std::size_t>(battery_.state_size())));
  BatteryOutput b;
  battery_.evaluate(x.subspan(static_cast<std::size_t>(battery_offset()), static_cast<std::size_t>(battery_.state_size())),
                    0.0, b, {});
  for (std::size_t i = 0; i < drives_.size(); ++i) {
    const std::span<double> xi = x.subspan(i * ElectricDrive::state_size(), ElectricDrive::state_size());
    drives_[i].initial_state(rotor_speed_radps[i], xi);
    if (p_.command != DriveCommandKind::kSpeed) continue;
    // The speed loop's integral that balances the load at zero speed error. The rotor's
    // acceleration is piecewise linear in it below saturation (the gearbox's efficiency acts
    // one way while the motor drives and the other while it is driven): secant steps from 0,
    // each over a unit interval at the latest estimate, land on the right piece by the
    // second and are exact on it.
    DriveInput in;
    in.command = rotor_speed_radps[i];
    in.load_torque_nm = load_torque_nm[i];
    in.bus_voltage_v = b.terminal_voltage_v;
    DriveOutput o;
    const auto accel = [&](double z) {
      xi[1] = z;
      double d[ElectricDrive::state_size()];
      drives_[i].evaluate(in, xi, o, d);
      return d[0];
    };
    double z = 0.0;
    for (int step = 0; step < 3; ++step) {
      const double a0 = accel(z), slope = accel(z + 1.0) - a0;
      if (!(slope > 0.0)) break;  // saturated: cannot be balanced, left where it is
      z -= a0 / slope;
    }
    xi[1] = z;
  }
}

void Powertrain::reset_battery(std::span<double> x) const {
  battery_.initial_state(x.subspan(static_cast<std::size_t>(battery_offset()),
                                   static_cast<std::size_t>(battery_.state_size())));
  x[static_cast<std::size_t>(energy_offset())] = 0.0;
}

void Powertrain::evaluate(std::span<const double> commands, std::span<const double> load_torque_nm,
                          const PowertrainFaults& faults, std::span<const double> x, PowertrainOutput& out,
                          std::span<double> xdot) const {
  const std::size_t n = drives_.size();
  if (commands.size() != n || load_torque_nm.size() != n || out.drives.size() != n ||
      x.size() != static_cast<std::size_t>(state_size()) ||
      (!xdot.empty() && xdot.size() != static_cast<std::size_t>(state_size()))) {
    throw std::invalid_argument("powertrain: evaluated with inputs sized for another aircraft");
  }
  const std::span<const double> xb =
      x.subspan(static_cast<std::size_t>(battery_offset()), static_cast<std::size_t>(battery_.state_size()));
  // Open-circuit bus first, then the voltage under the demand (powertrain.h, "The bus").
  battery_.evaluate(xb, 0.0, out.battery, {}, faults.strings_lost);
  double bus_v = out.battery.terminal_voltage_v;
  double scale = 1.0;
  const auto stuck = [&](std::size_t i) { return i < faults.rotor_stuck.size() && faults.rotor_stuck[i]; };
  const auto drive_input = [&](std::size_t i) {
    DriveInput in;
    in.command = commands[i];
    in.load_torque_nm = load_torque_nm[i];
    in.bus_voltage_v = bus_v;
    in.current_scale = scale;
    in.motor_failed = (i < faults.motor_failed.size() && faults.motor_failed[i]) || stuck(i);
    in.max_current_scale = i < faults.max_current_scale.size() ? faults.max_current_scale[i] : 1.0;
    return in;
  };
  // Speed mode: the drives' bus power at bus voltage v, their outputs into out.drives.
  const auto demand_at = [&](double v) {
    bus_v = v;
    double demand = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      drives_[i].evaluate(drive_input(i), x.subspan(i * ElectricDrive::state_size(), ElectricDrive::state_size()),
                          out.drives[i], {});
      demand += out.drives[i].bus_power_w;
    }
    return demand;
  };
  if (p_.command == DriveCommandKind::kThrottle) {
    // A throttle drive is a voltage source behind a few tens of milliohms: its current,
    // (duty m V - e) / R, moves by tens of amperes per volt of bus, far more than the pack's
    // resistance lets a fixed-point pass settle. So the bus voltage is solved for: a root of
    // g(v) = v - V_terminal(demand(v)), continuous, and increasing in v except in hard
    // regenerative braking (docs/model/powertrain.md). Bracket: at the open-circuit voltage
    // g >= 0 while the drives draw (above it, when they regenerate, until g >= 0), and one
    // fixed-point step below that, V_terminal(demand(hi)), is a lower bound where g increases
    // (else 0, where no drive draws). Regula falsi keeps the sign change either way.
    // Illinois regula falsi until a point is within 1e-4 V of the root (|g| < 1e-4: 2 mA of
    // motor current with the EMRAX) or the bracket is that narrow, at most 40 iterations; the
    // bus is the point nearest the root. Deterministic either way.
    const double v_oc = out.battery.terminal_voltage_v;
    // The drives' bus power alone at bus voltage v (scale 1; their outputs come from the
    // last pass below).
    const auto throttle_demand = [&](double v) {
      bus_v = v;
      double demand = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        demand += drives_[i].throttle_bus_power_w(drive_input(i), rotor_speed_radps(x, static_cast<int>(i)));
      }
      return demand;
    };
    const auto g = [&](double v) {
      battery_.evaluate(xb, throttle_demand(v), out.battery, {}, faults.strings_lost);
      return v - out.battery.terminal_voltage_v;
    };
    double hi = v_oc, ghi = g(hi);
    for (int k = 0; k < 8 && ghi < 0.0; ++k) ghi = g(hi = 1.5 * hi + 1.0);
    double lo = std::max(0.0, hi - ghi), glo = g(lo);
    if (glo > 0.0) lo = 0.0, glo = g(lo);
    // The bus is the point nearest the root seen (Illinois scales an end's g, not its v).
    double best = std::abs(glo) <= std::abs(ghi) ? lo : hi, best_g = std::min(std::abs(glo), std::abs(ghi));
    int side = 0;
    const auto open = [&] { return hi - lo > 1e-4 && best_g > 1e-4; };
    for (int it = 0; it < 40 && open() && glo < 0.0 && ghi > 0.0; ++it) {
      const double v = (lo * ghi - hi * glo) / (ghi - glo);
      const double gv = g(v);
      if (std::abs(gv) < best_g) best = v, best_g = std::abs(gv);
      if (gv == 0.0) break;
      if (gv < 0.0) {
        lo = v, glo = gv;
        if (side == -1) ghi *= 0.5;
        side = -1;
      } else {
        hi = v, ghi = gv;
        if (side == 1) glo *= 0.5;
        side = 1;
      }
    }
    const double demand = throttle_demand(best);  // leaves bus_v at the root
    out.demanded_power_w = demand;
    battery_.evaluate(xb, demand, out.battery, {}, faults.strings_lost);
    if (out.battery.limited && demand > 0.0) scale = std::clamp(out.battery.available_power_w / demand, 0.0, 1.0);
  }
  for (int pass = 0; pass < kBusPasses && p_.command == DriveCommandKind::kSpeed; ++pass) {
    scale = 1.0;
    const double demand = demand_at(bus_v);
    out.demanded_power_w = demand;
    battery_.evaluate(xb, demand, out.battery, {}, faults.strings_lost);
    if (out.battery.limited && demand > 0.0) scale = std::clamp(out.battery.available_power_w / demand, 0.0, 1.0);
    bus_v = out.battery.terminal_voltage_v;
    // A speed-commanded drive's current depends on the bus only through its voltage limit:
    // when the pack is not limited and every drive's voltage is within its limit at the new
    // bus voltage, another pass would give the same currents.
    if (!out.battery.limited) {
      bool settled = true;
      for (std::size_t i = 0; i < n && settled; ++i) {
        settled = !out.drives[i].voltage_limited &&
                  std::abs(out.drives[i].phase_voltage_v) < p_.drives[i].max_modulation * bus_v;
      }
      if (settled) break;
    }
  }
  // The last pass with the scale found: the drives' derivatives, then the pack's at what
  // they draw.
  double draw = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::span<double> di =
        xdot.empty() ? std::span<double>() : xdot.subspan(i * ElectricDrive::state_size(), ElectricDrive::state_size());
    drives_[i].evaluate(drive_input(i), x.subspan(i * ElectricDrive::state_size(), ElectricDrive::state_size()),
                        out.drives[i], di);
    if (stuck(i) && !di.empty()) std::fill(di.begin(), di.end(), 0.0);
    draw += out.drives[i].bus_power_w;
  }
  const std::span<double> db =
      xdot.empty() ? std::span<double>()
                   : xdot.subspan(static_cast<std::size_t>(battery_offset()), static_cast<std::size_t>(battery_.state_size()));
  battery_.evaluate(xb, draw, out.battery, db, faults.strings_lost);
  out.bus_voltage_v = out.battery.terminal_voltage_v;
  out.current_scale = scale;
  if (!xdot.empty()) xdot[static_cast<std::size_t>(energy_offset())] = out.battery.power_w;
}

}  // namespace evtol
