#pragma once
// GNSS receiver: a position/velocity solution at its own rate, `latency_s` old when it
// is delivered. Geodetic position from the NED offset by the local flat-Earth
// relation with the WGS-84 radii of curvature at the origin (meridian M, prime
// vertical N; accurate to well under a metre over tens of km):
//   lat = lat0 + north / (M + h0),  lon = lon0 + east / ((N + h0) cos lat0),  h = h0 - down.
// White noise per axis (horizontal, vertical, velocity 1-sigma); the reported
// accuracies are those sigmas.
// The truth history is a ring of fixed capacity made at construction (no allocation
// while running); latency is rounded to whole frames.

#include <cstdint>
#include <vector>

#include "sim_core/math/frames.h"
#include "sim_core/sensors/random.h"
#include "sim_core/sensors/sensor_truth.h"

namespace evtol {

struct GeodeticOrigin {
  double latitude_deg = 0.0, longitude_deg = 0.0, altitude_msl_m = 0.0;
};

struct Geodetic {
  double latitude_deg = 0.0, longitude_deg = 0.0, altitude_msl_m = 0.0;
};

Geodetic ned_to_geodetic(const GeodeticOrigin& origin, const Vec3& pos_ned_m);

struct GnssParams {
  double rate_hz = 10.0;
  double latency_s = 0.0;
  double horizontal_noise_m = 0.0;
  double vertical_noise_m = 0.0;
  double velocity_noise_mps = 0.0;
  int satellites = 12;
};

struct GnssMeasurement {
  int fix_type = 0;  // 0 none, 3 3-D
  int satellites = 0;
  std::int64_t fix_time_ns = 0;
  Geodetic position;
  Vec3 vel_ned_mps = Vec3::Zero();
  double horizontal_accuracy_m = 0.0, vertical_accuracy_m = 0.0, speed_accuracy_mps = 0.0;
};

class Gnss {
 public:
  // frame_s: the simulation's frame; latency is held as whole frames.
  Gnss(const GnssParams& p, const GeodeticOrigin& origin, double frame_s, std::uint64_t seed);

  // Called once per frame with that frame's truth (fills the latency history).
  void record(const SensorTruth& t);
  // The solution delivered now: computed from the truth latency_frames() ago (the
  // oldest recorded while the history is still shorter).
  GnssMeasurement measure();
  int latency_frames() const { return latency_frames_; }
  void clear_history() { count_ = 0; }

 private:
  GnssParams p_;
  GeodeticOrigin origin_;
  Random rng_;
  int latency_frames_ = 0;
  std::vector<SensorTruth> ring_;
  std::size_t head_ = 0, count_ = 0;
};

}  // namespace evtol
