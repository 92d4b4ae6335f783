#pragma once
// `evtol_analyze slipstream`: one rotor's time-averaged slipstream (paper 4.1,
// interference/slipstream.h) at a level-flight trim of the whole aircraft, sampled on a
// plane through the hub.
//
//   evtol_analyze slipstream --aircraft FILE --rotor N|NAME --speed V [--tilt-deg T]
//       [--tip-speed-mps 150] [--plane xz|xy] [--extent-r 6] [--points 121]
//       [--csv OUT.csv] [--png OUT.png]
//
// The aircraft is trimmed (analysis/trim.h) at V m/s true airspeed, ISA 100 m, tilt T
// (default: the aircraft's tilt schedule at V), rotor speed = tip speed / R of rotor 0,
// collective guess 15 deg up to 40 m/s and 30 deg above. The rotor (0-based index or
// name) gets its wake from the trimmed state the way Aircraft::compute_wakes builds it
// (tilt-joint hub pose, inflow-state v_i, momentum torque estimate, VPM correction when
// the aircraft has one).
//
// The plane holds the wake axis (the skewed axis of slipstream.h; the disc normal when
// the wake is inactive) and a lateral direction: `xz` body z, or body x where the axis is
// closer to z than to x (hover), made orthogonal to the axis; `xy` body y the same way.
// Samples: s_axis from -R to 2 extent_r R, s_lateral from -extent_r R to extent_r R,
// `points` each (points^2 rows). In this plane s_axis and |s_lateral| are the model's
// wake coordinates x and r.
//
// CSV columns (body axes, origin at the CG; velocities are what the wake adds):
//   s_axis_m, s_lateral_m       position in the plane, from the hub
//   x_body_m, y_body_m, z_body_m
//   u_body_mps, v_body_mps, w_body_mps
//   axial_mps                   component along the disc normal (+z_hub, the way the
//                               rotor pushes the air)
//   swirl_mps                   magnitude of the rest
//   zone                        contraction (x < x0), zfe (x0 <= x < x_d), zef (x >= x_d),
//                               outside (upstream or beyond the wake's reach)
// stdout: the rotor's v_i, momentum and blade-element thrust, x0, x_d, and the axial
// increment on the axis at x = 0, x0, x_d, 2 x_d.
// --png draws the axial increment on the plane with tools/plots/plot_slipstream.py
// (python3 with matplotlib; without --csv the CSV goes to a temporary file beside the PNG).

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim_core/apps/analysis_table.h"
#include "sim_core/math/frames.h"

namespace evtol::app {

struct SlipstreamAnalysisOptions {
  std::string aircraft_path;
  std::string rotor;  // 0-based index or name
  double speed_mps = 0.0;
  std::optional<double> tilt_deg;  // default: the aircraft's tilt schedule
  double tip_speed_mps = 150.0;
  enum class Plane { kXz, kXy } plane = Plane::kXz;
  double extent_r = 6.0;  // half-width of the plane in rotor radii
  int points = 121;       // per side
  std::optional<std::string> csv_path, png_path;
};

// --rotor names no rotor of the aircraft. A command-line error (exit 2), found only once
// the aircraft file is read.
class UnknownRotorError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct SlipstreamSample {
  double s_axis_m = 0.0, s_lateral_m = 0.0;
  Vec3 pos_body_m = Vec3::Zero();
  Vec3 vel_body_mps = Vec3::Zero();
  double axial_mps = 0.0, swirl_mps = 0.0;
  const char* zone = "outside";
};

struct SlipstreamAnalysis {
  std::vector<Table> tables;  // for stdout
  std::vector<SlipstreamSample> grid;
  std::string title;          // aircraft, rotor, speed (for the plot)
  double radius_m = 0.0, x0_m = 0.0, xd_m = 0.0;
  std::array<double, 2> disc_chord_m{};  // (s_axis, s_lateral) of one end of the disc's trace
  bool active = false;
};

// Throws UnknownRotorError (see above), evtol::ConfigError for bad files and
// std::runtime_error when the trim does not converge (the message names speed and tilt).
SlipstreamAnalysis run_slipstream_analysis(const SlipstreamAnalysisOptions& o);

void write_slipstream_csv(const std::string& path, const std::vector<SlipstreamSample>& grid);

// Runs tools/plots/plot_slipstream.py on a CSV of write_slipstream_csv(); throws
// std::runtime_error when python3 or matplotlib is missing or the script fails.
void plot_slipstream_png(const std::string& csv_path, const std::string& png_path, const SlipstreamAnalysis& a);

}  // namespace evtol::app
