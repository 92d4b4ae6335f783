#include "sim_core/sensors/sensor_suite.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace evtol {
namespace {

// Frames per sample of a sensor at rate_hz; the rate must divide the frame rate.
int period_frames(const char* name, double rate_hz, double frame_s) {
  const double frames = 1.0 / (rate_hz * frame_s);
  const long n = std::lround(frames);
  if (!(rate_hz > 0.0) || n < 1 || std::abs(frames - static_cast<double>(n)) > 1e-9) {
    throw std::invalid_argument(std::string("sensor ") + name + ": rate " + std::to_string(rate_hz) +
                                " Hz must divide the frame rate " + std::to_string(1.0 / frame_s) + " Hz");
  }
  return static_cast<int>(n);
}

std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t sensor) {
  return seed ^ (0x9e3779b97f4a7c15ULL * (sensor + 1));
}

}  // namespace

SensorSuite::SensorSuite(const SensorSuiteParams& p, const GeodeticOrigin& origin, double frame_s,
                         std::uint64_t seed)
    : p_(p),
      frame_s_(frame_s),
      mag_period_(period_frames("magnetometer", p.magnetometer_rate_hz, frame_s)),
      baro_period_(period_frames("barometer", p.barometer_rate_hz, frame_s)),
      air_period_(period_frames("air_data", p.air_data_rate_hz, frame_s)),
      gnss_period_(period_frames("gnss", p.gnss.rate_hz, frame_s)),
      imu_(p.imu, stream_seed(seed, 0)),
      mag_(p.magnetometer, stream_seed(seed, 1)),
      baro_(p.barometer, stream_seed(seed, 2)),
      air_(p.air_data, stream_seed(seed, 3)),
      gnss_(p.gnss, origin, frame_s, stream_seed(seed, 4)),
      faults_(p, stream_seed(seed, 5)) {
  out_.vanes_present = p.air_data.vanes;
}

const SensorFrame& SensorSuite::sample(std::uint64_t frame, const SensorTruth& truth) {
  const double dt = first_ ? 0.0 : frame_s_;
  first_ = false;
  if (faults_.any()) previous_ = out_;
  out_.frame = frame;
  out_.time_ns = truth.time_ns;
  out_.new_mask = kSensorImu;
  out_.imu = imu_.measure(truth, dt);
  gnss_.record(truth);
  auto due = [frame](int period) { return frame % static_cast<std::uint64_t>(period) == 0; };
  if (due(mag_period_)) {
    out_.magnetic_field_body_gauss = mag_.measure(truth);
    out_.new_mask |= kSensorMag;
  }
  if (due(baro_period_)) {
    out_.baro = baro_.measure(truth);
    out_.new_mask |= kSensorBaro;
  }
  if (due(air_period_)) {
    out_.air = air_.measure(truth);
    out_.new_mask |= kSensorAirData;
  }
  if (due(gnss_period_)) {
    out_.gnss = gnss_.measure();
    out_.new_mask |= kSensorGnss;
  }
  faults_.apply(out_, previous_, truth);
  return out_;
}

}  // namespace evtol
