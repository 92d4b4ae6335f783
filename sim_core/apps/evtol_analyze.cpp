// evtol_analyze: steady analyses of model components from their config files.
//   evtol_analyze rotor --config FILE [--rpm R | --tip-speed-mps V] [--collective-deg C]
//       [--j-sweep A:B:N | --ct-sweep A:B:N | --collective-sweep A:B:N |
//        --mu-sweep A:B:N [--shaft-deg S] | --thrust-n T --tip-speed-sweep A:B:N]
//       [--altitude-m H] [--csv OUT]
//   evtol_analyze wing --config FILE --alpha-sweep A:B:N [--beta-deg B] [--speed-mps V]
//       [--propeller on|off] [--altitude-m H] [--csv OUT]
//   evtol_analyze slipstream --aircraft FILE --rotor N|NAME --speed V [--tilt-deg T]
//       [--tip-speed-mps VT] [--plane xz|xy] [--extent-r E] [--points N] [--csv OUT] [--png OUT]
//   (and trim, modes, pulse: kUsage below, or evtol_analyze --help)
// Exit codes: 0 ok, 1 bad config or failed solution, 2 bad command line.

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <iostream>
#include <string>
#include <vector>

#include "common/program_info.h"
#include "sim_core/apps/rotor_analysis.h"
#include "sim_core/apps/pulse_analysis.h"
#include "sim_core/apps/slipstream_analysis.h"
#include "sim_core/apps/wing_analysis.h"
#include "sim_core/aircraft/aircraft_config.h"
#include "sim_core/analysis/modes.h"
#include "sim_core/math/units.h"
#include "common/config_node.h"

namespace {

constexpr const char* kUsage =
    "usage: evtol_analyze rotor --config FILE [--rpm R | --tip-speed-mps V] [--collective-deg C]\n"
    "         [--j-sweep A:B:N | --ct-sweep A:B:N | --collective-sweep A:B:N |\n"
    "          --mu-sweep A:B:N [--shaft-deg S] | --thrust-n T --tip-speed-sweep A:B:N]\n"
    "         [--altitude-m H] [--csv OUT]\n"
    "       evtol_analyze wing --config FILE --alpha-sweep A:B:N [--beta-deg B] [--speed-mps V]\n"
    "         [--propeller on|off] [--altitude-m H] [--csv OUT]\n"
    "         (spanwise cl also to OUT with _spanwise before .csv)\n"
    "       evtol_analyze trim|modes --aircraft FILE --speed V --tip-speed-mps VT [--tilt-deg T]\n"
    "         [--altitude-m H] [--collective-guess-deg C] [--csv OUT]\n"
    "       evtol_analyze pulse --aircraft FILE --speed V [--tilt-deg T] [--elevator-deg 3] [--pulse-s 0.5]\n"
    "                 [--duration-s 5] [--csv FILE] [--png FILE]\n"
    "       evtol_analyze slipstream --aircraft FILE --rotor N|NAME --speed V [--tilt-deg T]\n"
    "         [--tip-speed-mps 150] [--plane xz|xy] [--extent-r 6] [--points 121] [--csv OUT] [--png OUT]\n"
    "       evtol_analyze --help | --version\n"
    "Exit codes: 0 ok, 1 bad config or failed solution, 2 bad command line.\n";

struct UsageError {
  std::string message;
};

// The value after option `flag` at args[i]; advances i.
const std::string& next_value(const std::vector<std::string>& args, std::size_t& i, const std::string& flag) {
  if (i + 1 >= args.size()) throw UsageError{flag + ": missing value"};
  return args[++i];
}

double parse_number(const std::string& flag, const std::string& s) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size()) throw std::invalid_argument("trailing");
    return v;
  } catch (const std::exception&) {
    throw UsageError{flag + ": expected a number, got '" + s + "'"};
  }
}

evtol::app::Sweep parse_sweep(const std::string& flag, const std::string& s) {
  const auto a = s.find(':'), b = s.rfind(':');
  if (a == std::string::npos || a == b) throw UsageError{flag + ": expected A:B:N, got '" + s + "'"};
  evtol::app::Sweep w;
  w.from = parse_number(flag, s.substr(0, a));
  w.to = parse_number(flag, s.substr(a + 1, b - a - 1));
  const double n = parse_number(flag, s.substr(b + 1));
  if (n < 1 || n != static_cast<int>(n)) throw UsageError{flag + ": N must be a positive integer"};
  w.count = static_cast<int>(n);
  return w;
}

evtol::app::RotorAnalysisOptions parse(const std::vector<std::string>& args) {
  using Kind = evtol::app::RotorAnalysisOptions::Kind;
  evtol::app::RotorAnalysisOptions o;
  int sweeps = 0;
  bool have_thrust = false, have_tip_sweep = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& f = args[i];
    auto value = [&]() -> const std::string& { return next_value(args, i, f); };
    if (f == "--config") o.config_path = value();
    else if (f == "--rpm") o.rpm = parse_number(f, value());
    else if (f == "--tip-speed-mps") o.tip_speed_mps = parse_number(f, value());
    else if (f == "--collective-deg") o.collective_deg = parse_number(f, value());
    else if (f == "--altitude-m") o.altitude_m = parse_number(f, value());
    else if (f == "--shaft-deg") o.shaft_deg = parse_number(f, value());
    else if (f == "--csv") o.csv_path = value();
    else if (f == "--thrust-n") { o.thrust_n = parse_number(f, value()); have_thrust = true; }
    else if (f == "--j-sweep") { o.kind = Kind::kJ; o.sweep = parse_sweep(f, value()); ++sweeps; }
    else if (f == "--ct-sweep") { o.kind = Kind::kCt; o.sweep = parse_sweep(f, value()); ++sweeps; }
    else if (f == "--collective-sweep") { o.kind = Kind::kCollective; o.sweep = parse_sweep(f, value()); ++sweeps; }
    else if (f == "--mu-sweep") { o.kind = Kind::kMu; o.sweep = parse_sweep(f, value()); ++sweeps; }
    else if (f == "--tip-speed-sweep") { o.kind = Kind::kThrustTipSpeed; o.sweep = parse_sweep(f, value()); ++sweeps; have_tip_sweep = true; }
    else throw UsageError{"unknown option '" + f + "'"};
  }
  if (o.config_path.empty()) throw UsageError{"--config FILE is required"};
  if (sweeps > 1) throw UsageError{"give at most one sweep"};
  if (have_thrust != have_tip_sweep) throw UsageError{"--thrust-n and --tip-speed-sweep go together"};
  if (o.rpm && o.tip_speed_mps) throw UsageError{"give --rpm or --tip-speed-mps, not both"};
  if (!have_tip_sweep && !o.rpm && !o.tip_speed_mps) throw UsageError{"give --rpm or --tip-speed-mps"};
  if (have_thrust && !(o.thrust_n > 0.0)) throw UsageError{"--thrust-n must be > 0"};
  if ((o.rpm && !(*o.rpm > 0.0)) || (o.tip_speed_mps && !(*o.tip_speed_mps > 0.0))) {
    throw UsageError{"rotor speed must be > 0"};
  }
  return o;
}

evtol::app::WingAnalysisOptions parse_wing(const std::vector<std::string>& args) {
  evtol::app::WingAnalysisOptions o;
  bool have_sweep = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& f = args[i];
    auto value = [&]() -> const std::string& { return next_value(args, i, f); };
    if (f == "--config") o.config_path = value();
    else if (f == "--alpha-sweep") { o.alpha_deg = parse_sweep(f, value()); have_sweep = true; }
    else if (f == "--beta-deg") o.beta_deg = parse_number(f, value());
    else if (f == "--speed-mps") o.speed_mps = parse_number(f, value());
    else if (f == "--altitude-m") o.altitude_m = parse_number(f, value());
    else if (f == "--propeller") {
      const std::string& v = value();
      if (v != "on" && v != "off") throw UsageError{"--propeller: expected on or off, got '" + v + "'"};
      o.propellers = v == "on";
    } else if (f == "--csv") o.csv_path = value();
    else throw UsageError{"unknown option '" + f + "'"};
  }
  if (o.config_path.empty()) throw UsageError{"--config FILE is required"};
  if (!have_sweep) throw UsageError{"--alpha-sweep A:B:N is required"};
  if (!(o.speed_mps > 0.0)) throw UsageError{"--speed-mps must be > 0"};
  return o;
}

int run_wing(const std::vector<std::string>& args) {
  evtol::app::WingAnalysisOptions opts;
  try {
    opts = parse_wing(args);
  } catch (const UsageError& e) {
    std::cerr << "evtol_analyze: " << e.message << "\n" << kUsage;
    return 2;
  }
  try {
    const auto [coeffs, span] = evtol::app::run_wing_analysis(opts);
    evtol::app::print_table(std::cout, coeffs);
    evtol::app::print_table(std::cout, span);
    if (opts.csv_path) {
      std::string span_path = *opts.csv_path;
      const auto dot = span_path.rfind(".csv");
      span_path = (dot == std::string::npos ? span_path : span_path.substr(0, dot)) + "_spanwise.csv";
      evtol::app::write_csv(*opts.csv_path, coeffs);
      evtol::app::write_csv(span_path, span);
      std::cout << "# wrote " << *opts.csv_path << " and " << span_path << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "evtol_analyze: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

// trim and modes share their options.
int run_trim(const std::vector<std::string>& args, bool modes) {
  std::string aircraft;
  evtol::TrimRequest r;
  double tip = 0.0;
  std::optional<std::string> csv;
  bool have_speed = false, have_tilt = false;
  try {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& f = args[i];
      auto value = [&]() -> const std::string& { return next_value(args, i, f); };
      if (f == "--aircraft") aircraft = value();
      else if (f == "--speed") { r.airspeed_mps = parse_number(f, value()); have_speed = true; }
      else if (f == "--tilt-deg") { r.tilt_rad = evtol::deg_to_rad(parse_number(f, value())); have_tilt = true; }
      else if (f == "--tip-speed-mps") tip = parse_number(f, value());
      else if (f == "--altitude-m") r.altitude_m = parse_number(f, value());
      else if (f == "--collective-guess-deg") r.collective_guess_rad = evtol::deg_to_rad(parse_number(f, value()));
      else if (f == "--csv") csv = value();
      else throw UsageError{"unknown option '" + f + "'"};
    }
    if (aircraft.empty() || !have_speed || !(tip > 0.0)) {
      throw UsageError{"--aircraft, --speed and --tip-speed-mps (> 0) are required"};
    }
  } catch (const UsageError& e) {
    std::cerr << "evtol_analyze: " << e.message << "\n" << kUsage;
    return 2;
  }
  try {
    const evtol::Aircraft a(evtol::load_aircraft_file(aircraft));
    r.rotor_speed_radps = tip / a.rotor(0).params().radius_m;
    if (!have_tilt) r.tilt_rad = a.params().scheduled_tilt_rad(r.airspeed_mps);
    const evtol::TrimResult t = evtol::trim_level_flight(a, r);
    if (!t.converged) {
      std::cerr << "evtol_analyze: no trim at " << r.airspeed_mps << " m/s, tilt "
                << evtol::rad_to_deg(r.tilt_rad) << " deg (residual " << t.residual_mps2 << " m/s^2)\n";
      return 1;
    }
    evtol::app::Table tab;
    tab.notes.push_back("level flight trim of " + a.params().name + "; pitch control = differential collective "
                        "(front +) and ruddervators (-) in deg");
    tab.columns = {"speed_mps", "tilt_deg", "pitch_deg", "collective_deg", "pitch_control_deg", "residual_mps2"};
    tab.rows.push_back({r.airspeed_mps, evtol::rad_to_deg(r.tilt_rad), evtol::rad_to_deg(t.pitch_rad),
                        evtol::rad_to_deg(t.collective_rad), evtol::rad_to_deg(t.pitch_control_rad), t.residual_mps2});
    if (modes) {
      const evtol::LongitudinalModes m = evtol::longitudinal_modes(a, t);
      tab.notes.push_back("longitudinal modes (states u, w, q, theta; quasi-steady inflow): natural frequency "
                          "rad/s and damping ratio");
      for (const char* c : {"short_period_wn_radps", "short_period_zeta", "phugoid_wn_radps", "phugoid_zeta"}) {
        tab.columns.push_back(c);
      }
      tab.rows.back().insert(tab.rows.back().end(), {m.short_period.natural_frequency_radps, m.short_period.damping_ratio,
                                                     m.phugoid.natural_frequency_radps, m.phugoid.damping_ratio});
    }
    evtol::app::print_table(std::cout, tab);
    if (csv) evtol::app::write_csv(*csv, tab);
  } catch (const std::exception& e) {
    std::cerr << "evtol_analyze: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

evtol::app::SlipstreamAnalysisOptions parse_slipstream(const std::vector<std::string>& args) {
  using Plane = evtol::app::SlipstreamAnalysisOptions::Plane;
  evtol::app::SlipstreamAnalysisOptions o;
  bool have_speed = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& f = args[i];
    auto value = [&]() -> const std::string& { return next_value(args, i, f); };
    if (f == "--aircraft") o.aircraft_path = value();
    else if (f == "--rotor") o.rotor = value();
    else if (f == "--speed") { o.speed_mps = parse_number(f, value()); have_speed = true; }
    else if (f == "--tilt-deg") o.tilt_deg = parse_number(f, value());
    else if (f == "--tip-speed-mps") o.tip_speed_mps = parse_number(f, value());
    else if (f == "--extent-r") o.extent_r = parse_number(f, value());
    else if (f == "--points") {
      const double n = parse_number(f, value());
      if (n < 2 || n > 2001 || n != static_cast<int>(n)) throw UsageError{"--points: expected an integer 2..2001"};
      o.points = static_cast<int>(n);
    } else if (f == "--plane") {
      const std::string& v = value();
      if (v == "xz") o.plane = Plane::kXz;
      else if (v == "xy") o.plane = Plane::kXy;
      else throw UsageError{"--plane: expected xz or xy, got '" + v + "'"};
    } else if (f == "--csv") o.csv_path = value();
    else if (f == "--png") o.png_path = value();
    else throw UsageError{"unknown option '" + f + "'"};
  }
  if (o.aircraft_path.empty()) throw UsageError{"--aircraft FILE is required"};
  if (o.rotor.empty()) throw UsageError{"--rotor N|NAME is required"};
  if (!have_speed) throw UsageError{"--speed V is required"};
  if (!(o.speed_mps >= 0.0)) throw UsageError{"--speed must be >= 0"};
  if (!(o.tip_speed_mps > 0.0)) throw UsageError{"--tip-speed-mps must be > 0"};
  if (!(o.extent_r > 0.0)) throw UsageError{"--extent-r must be > 0"};
  return o;
}

int run_slipstream(const std::vector<std::string>& args) {
  evtol::app::SlipstreamAnalysisOptions opts;
  try {
    opts = parse_slipstream(args);
  } catch (const UsageError& e) {
    std::cerr << "evtol_analyze: " << e.message << "\n" << kUsage;
    return 2;
  }
  std::string temp_csv;
  try {
    const evtol::app::SlipstreamAnalysis a = evtol::app::run_slipstream_analysis(opts);
    for (const auto& t : a.tables) evtol::app::print_table(std::cout, t);
    std::string csv;
    if (opts.csv_path) {
      csv = *opts.csv_path;
    } else if (opts.png_path) {
      csv = temp_csv = *opts.png_path + ".tmp.csv";
    }
    if (!csv.empty()) evtol::app::write_slipstream_csv(csv, a.grid);
    if (opts.csv_path) std::cout << "# wrote " << csv << "\n";
    if (opts.png_path) {
      evtol::app::plot_slipstream_png(csv, *opts.png_path, a);
      std::cout << "# wrote " << *opts.png_path << "\n";
    }
  } catch (const evtol::app::UnknownRotorError& e) {
    std::cerr << "evtol_analyze: " << e.what() << "\n" << kUsage;
    if (!temp_csv.empty()) std::remove(temp_csv.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "evtol_analyze: " << e.what() << "\n";
    if (!temp_csv.empty()) std::remove(temp_csv.c_str());
    return 1;
  }
  if (!temp_csv.empty()) std::remove(temp_csv.c_str());
  return 0;
}

int run_pulse(const std::vector<std::string>& args) {
  evtol::app::PulseOptions o;
  bool have_speed = false;
  try {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& f = args[i];
      auto value = [&]() -> const std::string& { return next_value(args, i, f); };
      if (f == "--aircraft") o.aircraft_file = value();
      else if (f == "--speed") { o.speed_mps = parse_number(f, value()); have_speed = true; }
      else if (f == "--tilt-deg") o.tilt_deg = parse_number(f, value());
      else if (f == "--tip-speed-mps") o.tip_speed_mps = parse_number(f, value());
      else if (f == "--elevator-deg") o.elevator_deg = parse_number(f, value());
      else if (f == "--pulse-s") o.pulse_s = parse_number(f, value());
      else if (f == "--duration-s") o.duration_s = parse_number(f, value());
      else if (f == "--csv") o.csv_path = value();
      else if (f == "--png") o.png_path = value();
      else throw UsageError{"unknown option '" + f + "'"};
    }
    if (o.aircraft_file.empty()) throw UsageError{"--aircraft FILE is required"};
    if (!have_speed || !(o.speed_mps >= 0.0)) throw UsageError{"--speed V (>= 0) is required"};
    if (!(o.duration_s > 0.0 && o.duration_s <= 120.0)) throw UsageError{"--duration-s must be in (0, 120]"};
    if (!(o.pulse_s >= 0.0 && o.pulse_s <= o.duration_s)) throw UsageError{"--pulse-s must be in [0, duration]"};
    if (!(o.tip_speed_mps > 0.0)) throw UsageError{"--tip-speed-mps must be > 0"};
  } catch (const UsageError& e) {
    std::cerr << "evtol_analyze: " << e.message << "\n" << kUsage;
    return 2;
  }
  try {
    const evtol::app::PulseAnalysis a = evtol::app::run_pulse_analysis(o);
    std::printf("# elevator pulse %+.1f deg for %.2f s at %.1f m/s (paper 5.3), controls otherwise frozen\n",
                o.elevator_deg, o.pulse_s, o.speed_mps);
    std::printf("%-10s %12s %14s %18s %16s\n", "variant", "trim_pitch", "trim_elevator", "max_pitch_change", "max_pitch_rate");
    for (const auto& v : a.variants) {
      std::printf("%-10s %12.3f %14.3f %18.3f %16.3f\n", v.name.c_str(), v.trim_pitch_deg, v.trim_elevator_deg,
                  v.max_pitch_change_deg, v.max_rate_degps);
    }
    std::string csv = o.csv_path.value_or(o.png_path ? *o.png_path + ".tmp.csv" : "");
    if (!csv.empty()) evtol::app::write_pulse_csv(csv, a);
    if (o.csv_path) std::printf("# wrote %s\n", csv.c_str());
    if (o.png_path) {
      char title[160];
      std::snprintf(title, sizeof title, "elevator pulse %+.0f deg / %.1f s at %.0f m/s", o.elevator_deg, o.pulse_s,
                    o.speed_mps);
      evtol::app::plot_pulse_png(csv, *o.png_path, title);
      if (!o.csv_path) std::remove(csv.c_str());
      std::printf("# wrote %s\n", o.png_path->c_str());
    }
  } catch (const std::exception& e) {
    std::cerr << "evtol_analyze: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // --help anywhere (also after a command) gives this usage, which covers every command.
  evtol::program::handle_standard_flags(argc, argv, "evtol_analyze", kUsage);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0] == "wing") return run_wing({args.begin() + 1, args.end()});
  if (!args.empty() && args[0] == "trim") return run_trim({args.begin() + 1, args.end()}, false);
  if (!args.empty() && args[0] == "modes") return run_trim({args.begin() + 1, args.end()}, true);
  if (!args.empty() && args[0] == "slipstream") return run_slipstream({args.begin() + 1, args.end()});
  if (!args.empty() && args[0] == "pulse") return run_pulse({args.begin() + 1, args.end()});
  if (args.empty()) {
    std::cerr << "evtol_analyze: give a command\n" << kUsage;
    return 2;
  }
  if (args[0] != "rotor") {
    std::cerr << "evtol_analyze: unknown command '" << args[0] << "'\n" << kUsage;
    return 2;
  }
  evtol::app::RotorAnalysisOptions opts;
  try {
    opts = parse({args.begin() + 1, args.end()});
  } catch (const UsageError& e) {
    std::cerr << "evtol_analyze: " << e.message << "\n" << kUsage;
    return 2;
  }
  try {
    const evtol::app::Table t = evtol::app::run_rotor_analysis(opts);
    evtol::app::print_table(std::cout, t);
    if (opts.csv_path) {
      evtol::app::write_csv(*opts.csv_path, t);
      std::cout << "# wrote " << *opts.csv_path << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "evtol_analyze: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
