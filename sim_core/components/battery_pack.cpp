#include "sim_core/components/battery_pack.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/number_text.h"
#include "sim_core/math/interpolation.h"

namespace evtol {
namespace {

// A finite value strictly above zero (NaN fails).
bool positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

BatteryPack::BatteryPack(BatteryPackParams p) : p_(std::move(p)) {
  const std::string who = "battery pack '" + p_.name + "': ";
  auto fail = [&](const std::string& what) { throw std::invalid_argument(who + what); };
  const CellParams& c = p_.cell;

  if (p_.n_series <= 0) fail("n_series must be > 0, got " + std::to_string(p_.n_series));
  if (p_.n_parallel <= 0) fail("n_parallel must be > 0, got " + std::to_string(p_.n_parallel));
  if (!positive(c.capacity_ah)) fail("cell capacity_ah must be > 0, got " + number_text(c.capacity_ah));
  if (c.soc.size() < 2 || c.soc.size() != c.ocv_v.size()) {
    fail("cell OCV table needs >= 2 points and one ocv_v per soc, got " + std::to_string(c.soc.size()) +
         " soc and " + std::to_string(c.ocv_v.size()) + " ocv_v");
  }
  for (std::size_t i = 0; i < c.soc.size(); ++i) {
    if (!std::isfinite(c.soc[i])) fail("cell soc[" + std::to_string(i) + "] must be finite");
    if (!positive(c.ocv_v[i]))
      fail("cell ocv_v[" + std::to_string(i) + "] must be > 0, got " + number_text(c.ocv_v[i]));
    if (i > 0 && !(c.soc[i] > c.soc[i - 1])) {
      fail("cell soc must be strictly increasing, got " + number_text(c.soc[i - 1]) + " then " + number_text(c.soc[i]) +
           " at index " + std::to_string(i));
    }
    if (i > 0 && c.ocv_v[i] < c.ocv_v[i - 1]) {
      fail("cell ocv_v must be non-decreasing in soc, got " + number_text(c.ocv_v[i - 1]) + " then " +
           number_text(c.ocv_v[i]) + " at index " + std::to_string(i));
    }
  }
  if (c.soc.front() > 0.0 || c.soc.back() < 1.0) {
    fail("cell soc table must cover 0..1, got " + number_text(c.soc.front()) + ".." + number_text(c.soc.back()));
  }
  if (!positive(c.r0_ohm)) fail("cell r0_ohm must be > 0, got " + number_text(c.r0_ohm));
  if (c.rc.empty()) fail("cell needs at least one RC pair");
  for (std::size_t k = 0; k < c.rc.size(); ++k) {
    if (!positive(c.rc[k].resistance_ohm)) {
      fail("cell rc[" + std::to_string(k) + "].resistance_ohm must be > 0, got " +
           number_text(c.rc[k].resistance_ohm));
    }
    if (!positive(c.rc[k].capacitance_f)) {
      fail("cell rc[" + std::to_string(k) + "].capacitance_f must be > 0, got " +
           number_text(c.rc[k].capacitance_f));
    }
  }
  if (!positive(c.min_voltage_v)) fail("cell min_voltage_v must be > 0, got " + number_text(c.min_voltage_v));
  if (!(std::isfinite(c.max_voltage_v) && c.max_voltage_v > c.min_voltage_v)) {
    fail("cell max_voltage_v must be > min_voltage_v (" + number_text(c.min_voltage_v) + "), got " +
         number_text(c.max_voltage_v));
  }
  if (!positive(c.max_discharge_current_a)) {
    fail("cell max_discharge_current_a must be > 0, got " + number_text(c.max_discharge_current_a));
  }
  if (!(std::isfinite(c.resistance_activation_k) && c.resistance_activation_k >= 0.0)) {
    fail("cell resistance_activation_k must be >= 0, got " + number_text(c.resistance_activation_k));
  }
  if (!positive(c.reference_temperature_k)) {
    fail("cell reference_temperature_k must be > 0, got " + number_text(c.reference_temperature_k));
  }
  if (!positive(p_.temperature_k)) fail("temperature_k must be > 0, got " + number_text(p_.temperature_k));
  if (!(p_.initial_soc >= 0.0 && p_.initial_soc <= 1.0)) {
    fail("initial_soc must be in 0..1, got " + number_text(p_.initial_soc));
  }

  // Arrhenius scaling of the resistances at the held temperature; the capacitances are
  // kept, so the time constants scale with the resistances.
  const double scale =
      std::exp(c.resistance_activation_k * (1.0 / p_.temperature_k - 1.0 / c.reference_temperature_k));
  r0_cell_ohm_ = c.r0_ohm * scale;
  rk_cell_ohm_.resize(c.rc.size());
  for (std::size_t k = 0; k < c.rc.size(); ++k) rk_cell_ohm_[k] = c.rc[k].resistance_ohm * scale;
  min_voltage_pack_v_ = c.min_voltage_v * p_.n_series;
  max_voltage_pack_v_ = c.max_voltage_v * p_.n_series;
}

double BatteryPack::capacity_ah() const { return p_.cell.capacity_ah * p_.n_parallel; }

double BatteryPack::nominal_energy_wh() const {
  // Mean OCV over SOC 0..1: the trapezoidal integral of the piecewise-linear table (exact
  // for it), clipped to 0..1 where the table reaches beyond.
  const auto& s = p_.cell.soc;
  double integral_v = 0.0;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double a = std::max(s[i], 0.0), b = std::min(s[i + 1], 1.0);
    if (b <= a) continue;
    integral_v += 0.5 * (cell_ocv_v(a) + cell_ocv_v(b)) * (b - a);
  }
  return capacity_ah() * integral_v * p_.n_series;
}

double BatteryPack::cell_ocv_v(double soc) const {
  const double s = std::isfinite(soc) ? std::clamp(soc, 0.0, 1.0) : 0.0;
  return interp_linear(p_.cell.soc, p_.cell.ocv_v, s);
}

double BatteryPack::open_circuit_voltage_v(double soc) const { return cell_ocv_v(soc) * p_.n_series; }

void BatteryPack::initial_state(std::span<double> x) const {
  check_size(x.size(), "initial_state: x");
  x[0] = p_.initial_soc;
  for (std::size_t k = 0; k < p_.cell.rc.size(); ++k) x[1 + k] = 0.0;
}

void BatteryPack::check_size(std::size_t n, const char* what) const {
  if (n != static_cast<std::size_t>(state_size())) {
    throw std::invalid_argument("battery pack '" + p_.name + "': " + what + " has " + std::to_string(n) +
                                " values, expected state_size() = " + std::to_string(state_size()));
  }
}

BatteryPack::Operating BatteryPack::operating_point(std::span<const double> x, int strings_lost) const {
  Operating o;
  o.soc = x[0];
  // Lost strings (a fault): the others, at the same state, carry the pack's current.
  o.n_parallel = std::max(1, p_.n_parallel - std::max(0, strings_lost));
  o.r_pack_ohm = r0_cell_ohm_ * p_.n_series / o.n_parallel;
  const double max_current_a = p_.cell.max_discharge_current_a * o.n_parallel;
  double v_rc_cell = 0.0;
  for (std::size_t k = 0; k < p_.cell.rc.size(); ++k) v_rc_cell += x[1 + k];
  o.ocv_pack_v = open_circuit_voltage_v(o.soc);
  o.e_pack_v = o.ocv_pack_v - v_rc_cell * p_.n_series;
  // Discharge limit: the smallest of the current limit, the current at which the terminal
  // reaches the minimum cell voltage, and the current of maximum power E / 2R. Empty
  // (SOC <= 0, or not a number) gives nothing.
  if (!(o.soc > 0.0) || !std::isfinite(o.e_pack_v)) {
    o.max_discharge_current_a = 0.0;
  } else {
    const double i_voltage = (o.e_pack_v - min_voltage_pack_v_) / o.r_pack_ohm;
    const double i_power = o.e_pack_v / (2.0 * o.r_pack_ohm);
    o.max_discharge_current_a = std::max(0.0, std::min({max_current_a, i_voltage, i_power}));
  }
  // Charge limit (negative current): the terminal may not rise above the maximum cell
  // voltage; a pack at SOC >= 1 takes no charge.
  if (!(o.soc < 1.0) || !std::isfinite(o.e_pack_v)) {
    o.max_charge_current_a = 0.0;
  } else {
    o.max_charge_current_a = std::max(0.0, (max_voltage_pack_v_ - o.e_pack_v) / o.r_pack_ohm);
  }
  return o;
}

void BatteryPack::write(std::span<const double> x, const Operating& o, double current_a, BatteryOutput& out,
                        std::span<double> xdot) const {
  out.current_a = current_a;
  out.open_circuit_voltage_v = o.ocv_pack_v;
  out.terminal_voltage_v = o.e_pack_v - o.r_pack_ohm * current_a;
  out.power_w = out.terminal_voltage_v * current_a;
  const double i_max = o.max_discharge_current_a;
  out.available_power_w = (o.e_pack_v - o.r_pack_ohm * i_max) * i_max;
  const double i_cell = current_a / o.n_parallel;
  const double cells = static_cast<double>(p_.n_series) * o.n_parallel;
  double loss_cell_w = i_cell * i_cell * r0_cell_ohm_;
  for (std::size_t k = 0; k < rk_cell_ohm_.size(); ++k) loss_cell_w += x[1 + k] * x[1 + k] / rk_cell_ohm_[k];
  out.loss_w = loss_cell_w * cells;
  if (xdot.empty()) return;
  check_size(xdot.size(), "xdot");
  xdot[0] = -i_cell / (3600.0 * p_.cell.capacity_ah);
  for (std::size_t k = 0; k < rk_cell_ohm_.size(); ++k) {
    const double c_f = p_.cell.rc[k].capacitance_f;
    xdot[1 + k] = i_cell / c_f - x[1 + k] / (rk_cell_ohm_[k] * c_f);
  }
}

void BatteryPack::evaluate(std::span<const double> x, double demanded_power_w, BatteryOutput& out,
                           std::span<double> xdot, int strings_lost) const {
  check_size(x.size(), "x");
  const Operating o = operating_point(x, strings_lost);
  const double e = o.e_pack_v, r = o.r_pack_ohm;
  double current_a = 0.0;
  bool limited = false;
  if (demanded_power_w > 0.0) {
    const double i_max = o.max_discharge_current_a;
    const double p_max = (e - r * i_max) * i_max;
    if (demanded_power_w <= p_max) {
      // Smaller root of R i^2 - E i + P = 0, written 2P / (E + sqrt(E^2 - 4RP)) so that it
      // keeps its digits when 4RP << E^2. The discriminant is >= 0 because P <= E^2 / 4R.
      current_a = 2.0 * demanded_power_w / (e + std::sqrt(std::max(0.0, e * e - 4.0 * r * demanded_power_w)));
    } else {
      current_a = i_max;
      limited = true;
    }
  } else if (demanded_power_w < 0.0) {
    // Charge: the same root (the discriminant is > E^2), bounded by the maximum cell voltage.
    const double i_charge =
        (e > 0.0) ? 2.0 * demanded_power_w / (e + std::sqrt(e * e - 4.0 * r * demanded_power_w)) : 0.0;
    if (-i_charge <= o.max_charge_current_a) {
      current_a = i_charge;
    } else {
      current_a = -o.max_charge_current_a;
      limited = true;
    }
  } else if (std::isnan(demanded_power_w)) {
    limited = true;  // no demand that can be served; deliver nothing
  }
  write(x, o, current_a, out, xdot);
  out.limited = limited;
}

void BatteryPack::evaluate_current(std::span<const double> x, double current_a, BatteryOutput& out,
                                   std::span<double> xdot, int strings_lost) const {
  check_size(x.size(), "x");
  const Operating o = operating_point(x, strings_lost);
  write(x, o, std::isfinite(current_a) ? current_a : 0.0, out, xdot);
  out.limited = false;
}

}  // namespace evtol
