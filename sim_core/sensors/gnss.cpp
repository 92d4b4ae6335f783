#include "sim_core/sensors/gnss.h"

#include <cmath>
#include <stdexcept>

namespace evtol {

Gnss::Gnss(const GnssParams& p, const GeodeticOrigin& origin, double frame_s, std::uint64_t seed)
    : p_(p), origin_(origin), rng_(seed) {
  if (!(frame_s > 0.0) || !(p.latency_s >= 0.0)) {
    throw std::invalid_argument("gnss: the frame must be > 0 s and the latency >= 0 s");
  }
  latency_frames_ = static_cast<int>(std::lround(p.latency_s / frame_s));
  ring_.resize(static_cast<std::size_t>(latency_frames_) + 1);
}

void Gnss::record(const SensorTruth& t) {
  ring_[head_] = t;
  head_ = (head_ + 1) % ring_.size();
  if (count_ < ring_.size()) ++count_;
}

GnssMeasurement Gnss::measure() {
  GnssMeasurement m;
  if (count_ == 0) return m;  // nothing recorded: no fix
  // The oldest entry is latency_frames back once the ring is full.
  const std::size_t n = ring_.size();
  const std::size_t oldest = (head_ + n - count_) % n;
  const SensorTruth& t = ring_[oldest];
  Vec3 pos = t.pos_ned_m;
  pos.x() += rng_.normal(p_.horizontal_noise_m);
  pos.y() += rng_.normal(p_.horizontal_noise_m);
  pos.z() += rng_.normal(p_.vertical_noise_m);
  m.fix_type = 3;
  m.satellites = p_.satellites;
  m.fix_time_ns = t.time_ns;
  m.position = ned_to_geodetic(origin_, pos);
  for (int i = 0; i < 3; ++i) m.vel_ned_mps[i] = t.vel_ned_mps[i] + rng_.normal(p_.velocity_noise_mps);
  m.horizontal_accuracy_m = p_.horizontal_noise_m;
  m.vertical_accuracy_m = p_.vertical_noise_m;
  m.speed_accuracy_mps = p_.velocity_noise_mps;
  return m;
}

}  // namespace evtol
