#pragma once
// `evtol_analyze pulse`: the paper's 5.3 experiment, comparing the interference classes
// (its Fig. 22). The aircraft is trimmed in level flight at V (tilt from the schedule
// unless given), once per variant, then flown open loop with the controls frozen at the
// trim, except the elevator (every surface control named *ruddervator* or *elevator*):
// +elevator_deg (trailing edge down) for pulse_s, then back.
//
//   evtol_analyze pulse --aircraft FILE --speed V [--tilt-deg T] [--tip-speed-mps 150]
//       [--elevator-deg 3] [--pulse-s 0.5] [--duration-s 5] [--csv OUT.csv] [--png OUT.png]
//
// Variants: none, wing (propeller-wing only), tail (propeller-tail only), propeller
// (propeller-propeller only), all. CSV: t_s, then per variant pitch_deg_<v>, q_degps_<v>
// (pitch attitude change from the trim and pitch rate). stdout: per variant the trim's
// pitch and elevator and the largest |pitch change| and |q|. --png plots both time
// histories with tools/plots/plot_pulse.py.

#include <optional>
#include <string>
#include <vector>

namespace evtol::app {

struct PulseOptions {
  std::string aircraft_file;
  double speed_mps = 0.0;
  std::optional<double> tilt_deg;
  double tip_speed_mps = 150.0;
  double elevator_deg = 3.0, pulse_s = 0.5, duration_s = 5.0;
  std::optional<std::string> csv_path, png_path;
};

struct PulseVariant {
  std::string name;
  double trim_pitch_deg = 0.0, trim_elevator_deg = 0.0;
  double max_pitch_change_deg = 0.0, max_rate_degps = 0.0;
  std::vector<double> pitch_deg, q_degps;
};

struct PulseAnalysis {
  std::vector<double> t_s;
  std::vector<PulseVariant> variants;
};

PulseAnalysis run_pulse_analysis(const PulseOptions& o);
void write_pulse_csv(const std::string& path, const PulseAnalysis& a);
void plot_pulse_png(const std::string& csv_path, const std::string& png_path, const std::string& title);

}  // namespace evtol::app
