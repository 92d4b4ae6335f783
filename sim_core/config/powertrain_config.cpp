#include "sim_core/config/powertrain_config.h"

#include <algorithm>
#include <filesystem>
#include <numbers>

#include "sim_core/config/battery_config.h"
#include "sim_core/config/motor_config.h"

namespace evtol {

namespace fs = std::filesystem;

namespace {

std::string normalised_existing_file(MapReader& m, const std::string& key, const std::string& base) {
  const ConfigNode n = m.required(key);
  const std::string file = (fs::path(base) / n.as_string()).lexically_normal().string();
  if (!fs::exists(file)) n.fail("no such file: " + file);
  return file;
}

double fraction(MapReader& m, const std::string& key, bool zero_ok) {
  const ConfigNode n = m.required(key);
  const double v = n.as_double();
  if (!(v <= 1.0) || (zero_ok ? !(v >= 0.0) : !(v > 0.0))) {
    n.fail(std::string("must be in ") + (zero_ok ? "[0, 1]" : "(0, 1]") + ", got " + std::to_string(v));
  }
  return v;
}

}  // namespace

PowertrainParams read_powertrain(const ConfigNode& node, const std::string& base, const std::vector<std::string>& rotor_names) {
  MapReader m(node);
  PowertrainParams p;
  p.command = m.choice("command", {"speed", "throttle"}) == "speed" ? DriveCommandKind::kSpeed : DriveCommandKind::kThrottle;
  {
    MapReader b(m.required("battery"));
    p.battery.cell = load_cell_file(normalised_existing_file(b, "cell", base));
    p.battery.name = p.battery.cell.name;
    p.battery.n_series = b.positive_int("series");
    p.battery.n_parallel = b.positive_int("parallel");
    p.battery.initial_soc = fraction(b, "initial_soc", true);
    const ConfigNode t = b.required("temperature_c");
    const double c = t.as_double();
    if (!(c > -60.0 && c < 100.0)) t.fail("must be a cell temperature in (-60, 100) C, got " + std::to_string(c));
    p.battery.temperature_k = c + 273.15;
    b.finish();
  }
  std::vector<int> covered(rotor_names.size(), 0);
  std::vector<ElectricDriveParams> by_rotor(rotor_names.size());
  const ConfigNode drives = m.required("drives");
  for (const ConfigNode& d : drives.elements()) {
    MapReader r(d);
    ElectricDriveParams e;
    const ConfigNode which = r.required("rotors");
    std::vector<std::size_t> idx;
    if (!which.is_sequence() && which.as_string() == "all") {
      for (std::size_t i = 0; i < rotor_names.size(); ++i) idx.push_back(i);
    } else {
      if (!which.is_sequence()) which.fail("expected 'all' or a list of rotor names");
      for (const ConfigNode& n : which.elements()) {
        const auto it = std::find(rotor_names.begin(), rotor_names.end(), n.as_string());
        if (it == rotor_names.end()) n.fail("'" + n.as_string() + "' is not one of the aircraft's rotors");
        idx.push_back(static_cast<std::size_t>(it - rotor_names.begin()));
      }
    }
    e.motor = load_motor_file(normalised_existing_file(r, "motor", base));
    e.gear_ratio = r.positive("gear_ratio");
    e.gear_efficiency = fraction(r, "gear_efficiency", false);
    e.drive_efficiency = fraction(r, "drive_efficiency", false);
    e.max_modulation = fraction(r, "max_modulation", false);
    e.drive_max_current_a = r.positive("drive_max_current_a");
    e.speed_bandwidth_radps = 2.0 * std::numbers::pi * r.positive("speed_bandwidth_hz");
    e.rotor_inertia_kgm2 = r.positive("rotor_inertia_kgm2");
    e.regenerative = r.required("regenerative").as_bool();
    e.torque_feedforward = r.required("torque_feedforward").as_bool();
    e.command = p.command;
    r.finish();
    for (std::size_t i : idx) {
      if (covered[i]++) which.fail("rotor '" + rotor_names[i] + "' has a drive already");
      by_rotor[i] = e;
    }
  }
  for (std::size_t i = 0; i < rotor_names.size(); ++i) {
    if (!covered[i]) drives.fail("rotor '" + rotor_names[i] + "' has no drive");
  }
  p.drives = std::move(by_rotor);
  m.finish();
  return p;
}

}  // namespace evtol
