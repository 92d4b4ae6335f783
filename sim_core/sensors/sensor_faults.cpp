#include "sim_core/sensors/sensor_faults.h"

#include <cmath>
#include <stdexcept>

#include "common/number_text.h"
#include "sim_core/environment/air_data_relations.h"
#include "sim_core/environment/atmosphere.h"
#include "sim_core/environment/geodesy.h"
#include "sim_core/sensors/sensor_suite.h"

namespace evtol {
namespace {

constexpr std::array<const char*, kSensorChannels> kChannelNames = {"accel",     "gyro",     "magnetometer",
                                                                     "barometer", "airspeed", "gnss"};
constexpr std::array<const char*, kSensorFaultModes> kSensorFaultModeNames = {"freeze",      "bias",   "drift",
                                                                   "noise_scale", "spikes", "dropout"};
constexpr std::array<std::uint32_t, kSensorChannels> kMaskBits = {kSensorImu,  kSensorImu,     kSensorMag,
                                                                  kSensorBaro, kSensorAirData, kSensorGnss};

}  // namespace

const char* to_string(SensorChannel c) { return kChannelNames[static_cast<std::size_t>(c)]; }
const char* to_string(SensorFaultMode m) { return kSensorFaultModeNames[static_cast<std::size_t>(m)]; }

std::optional<SensorChannel> sensor_channel_named(std::string_view name) {
  for (int i = 0; i < kSensorChannels; ++i) {
    if (name == kChannelNames[static_cast<std::size_t>(i)]) return static_cast<SensorChannel>(i);
  }
  return std::nullopt;
}

std::optional<SensorFaultMode> sensor_fault_mode_named(std::string_view name) {
  for (int i = 0; i < kSensorFaultModes; ++i) {
    if (name == kSensorFaultModeNames[static_cast<std::size_t>(i)]) return static_cast<SensorFaultMode>(i);
  }
  return std::nullopt;
}

SensorFaultStage::SensorFaultStage(const SensorSuiteParams& p, std::uint64_t seed)
    : rng_(seed ^ 0x5f3759df0badc0deULL) {
  noise_sigma_ = {p.imu.accel_noise_mps2,  p.imu.gyro_noise_radps, p.magnetometer.noise_gauss,
                  p.barometer.pressure_noise_pa, p.air_data.differential_pressure_noise_pa,
                  std::max(p.gnss.horizontal_noise_m, p.gnss.vertical_noise_m)};
  gnss_velocity_sigma_ = p.gnss.velocity_noise_mps;
}

void SensorFaultStage::set(SensorChannel c, SensorFaultMode m, double value, double probability,
                           std::int64_t now_ns, const SensorFrame& last) {
  const std::string what = std::string(to_string(c)) + " " + to_string(m);
  if (!std::isfinite(value) || !std::isfinite(probability)) throw std::invalid_argument(what + ": value is not finite");
  if (m == SensorFaultMode::kNoiseScale && !(value >= 1.0 && value <= 1000.0)) {
    throw std::invalid_argument(what + ": the noise scale must be in 1..1000, got " + number_text(value));
  }
  if (m == SensorFaultMode::kSpikes && !(probability > 0.0 && probability <= 1.0)) {
    throw std::invalid_argument(what + ": the spike probability must be in (0, 1], got " + number_text(probability));
  }
  Setting& s = at(c, m);
  if (!s.active) ++active_count_;
  s = {true, value, probability, now_ns};
  if (m == SensorFaultMode::kFreeze) frozen_[static_cast<std::size_t>(c)] = last;
}

void SensorFaultStage::clear() {
  for (auto& channel : settings_) channel.fill(Setting{});
  active_count_ = 0;
}

void SensorFaultStage::clear(SensorChannel c, SensorFaultMode m) {
  Setting& s = at(c, m);
  if (s.active) --active_count_;
  s = Setting{};
}

std::vector<std::string> SensorFaultStage::active() const {
  std::vector<std::string> out;
  for (int c = 0; c < kSensorChannels; ++c) {
    for (int m = 0; m < kSensorFaultModes; ++m) {
      const Setting& s = at(static_cast<SensorChannel>(c), static_cast<SensorFaultMode>(m));
      if (!s.active) continue;
      // (append, not operator+: GCC 12's -Wrestrict misreads the inlined concatenation)
      std::string f(kChannelNames[static_cast<std::size_t>(c)]);
      f.append(":").append(kSensorFaultModeNames[static_cast<std::size_t>(m)]);
      const auto mode = static_cast<SensorFaultMode>(m);
      if (mode != SensorFaultMode::kFreeze && mode != SensorFaultMode::kDropout) f.append(":").append(number_text(s.value));
      if (mode == SensorFaultMode::kSpikes) f.append("@").append(number_text(s.probability));
      out.push_back(std::move(f));
    }
  }
  return out;
}

void SensorFaultStage::apply(SensorFrame& out, const SensorFrame& previous, const SensorTruth& truth) {
  if (active_count_ == 0) return;
  for (int c = 0; c < kSensorChannels; ++c) apply_channel(static_cast<SensorChannel>(c), out, previous, truth);
}

void SensorFaultStage::apply_channel(SensorChannel c, SensorFrame& out, const SensorFrame& previous,
                                     const SensorTruth& truth) {
  const std::size_t ci = static_cast<std::size_t>(c);
  const auto& modes = settings_[ci];
  bool any = false;
  for (const Setting& s : modes) any = any || s.active;
  if (!any) return;
  const bool fresh = (out.new_mask & kMaskBits[ci]) != 0;
  const double t_s = static_cast<double>(out.time_ns) * 1e-9;

  // The offset each axis gets: bias, drift, extra noise, spikes.
  const auto offset = [&]() {
    Vec3 d = Vec3::Zero();
    if (const Setting& s = modes[static_cast<std::size_t>(SensorFaultMode::kBias)]; s.active) d.array() += s.value;
    if (const Setting& s = modes[static_cast<std::size_t>(SensorFaultMode::kDrift)]; s.active) {
      d.array() += s.value * (t_s - static_cast<double>(s.since_ns) * 1e-9);
    }
    if (const Setting& s = modes[static_cast<std::size_t>(SensorFaultMode::kNoiseScale)]; s.active) {
      const double extra = noise_sigma_[ci] * std::sqrt(s.value * s.value - 1.0);
      for (int i = 0; i < 3; ++i) d[i] += extra * rng_.normal();
    }
    if (const Setting& s = modes[static_cast<std::size_t>(SensorFaultMode::kSpikes)]; s.active) {
      if (rng_.uniform() < s.probability) {
        for (int i = 0; i < 3; ++i) d[i] += rng_.uniform() < 0.5 ? -s.value : s.value;
      }
    }
    return d;
  };
  const bool frozen = modes[static_cast<std::size_t>(SensorFaultMode::kFreeze)].active;
  const SensorFrame& held = frozen_[ci];

  if (fresh) {
    switch (c) {
      case SensorChannel::kAccel:
        if (frozen) out.imu.specific_force_body_mps2 = held.imu.specific_force_body_mps2;
        out.imu.specific_force_body_mps2 += offset();
        break;
      case SensorChannel::kGyro:
        if (frozen) out.imu.angular_rate_body_radps = held.imu.angular_rate_body_radps;
        out.imu.angular_rate_body_radps += offset();
        break;
      case SensorChannel::kMagnetometer:
        if (frozen) out.magnetic_field_body_gauss = held.magnetic_field_body_gauss;
        out.magnetic_field_body_gauss += offset();
        break;
      case SensorChannel::kBarometer:
        if (frozen) out.baro = held.baro;
        out.baro.pressure_pa += offset().x();
        out.baro.pressure_altitude_m = isa_pressure_altitude(std::max(out.baro.pressure_pa, 1.0));
        break;
      case SensorChannel::kAirspeed: {
        if (frozen) {
          out.air.differential_pressure_pa = held.air.differential_pressure_pa;
          out.air.indicated_airspeed_mps = held.air.indicated_airspeed_mps;
          out.air.true_airspeed_mps = held.air.true_airspeed_mps;
        }
        const double d = offset().x();
        if (d != 0.0) {
          out.air.differential_pressure_pa += d;
          out.air.indicated_airspeed_mps = air_data::airspeed_from_impact_pressure(
              out.air.differential_pressure_pa, air_data::kP0_pa, air_data::kT0_k);
          out.air.true_airspeed_mps = air_data::airspeed_from_impact_pressure(
              out.air.differential_pressure_pa, truth.air.pressure_pa, truth.air.temperature_k);
        }
        break;
      }
      case SensorChannel::kGnss: {
        if (frozen) {
          out.gnss.position = held.gnss.position;
          out.gnss.vel_ned_mps = held.gnss.vel_ned_mps;
        }
        const Vec3 d = offset();
        if (d != Vec3::Zero()) {
          const GeodeticOrigin here{out.gnss.position.latitude_deg, out.gnss.position.longitude_deg,
                                    out.gnss.position.altitude_msl_m};
          out.gnss.position = ned_to_geodetic(here, d);
        }
        if (const Setting& s = modes[static_cast<std::size_t>(SensorFaultMode::kNoiseScale)]; s.active) {
          const double extra = gnss_velocity_sigma_ * std::sqrt(s.value * s.value - 1.0);
          for (int i = 0; i < 3; ++i) out.gnss.vel_ned_mps[i] += extra * rng_.normal();
          out.gnss.horizontal_accuracy_m *= s.value;
          out.gnss.vertical_accuracy_m *= s.value;
          out.gnss.speed_accuracy_mps *= s.value;
        }
        break;
      }
    }
  }
  if (modes[static_cast<std::size_t>(SensorFaultMode::kDropout)].active) {
    switch (c) {
      case SensorChannel::kAccel: out.imu.specific_force_body_mps2 = previous.imu.specific_force_body_mps2; break;
      case SensorChannel::kGyro: out.imu.angular_rate_body_radps = previous.imu.angular_rate_body_radps; break;
      case SensorChannel::kMagnetometer: out.magnetic_field_body_gauss = previous.magnetic_field_body_gauss; break;
      case SensorChannel::kBarometer: out.baro = previous.baro; break;
      case SensorChannel::kAirspeed: out.air = previous.air; break;
      case SensorChannel::kGnss:
        // A receiver without a fix still reports: no fix, no satellites.
        if (fresh) {
          out.gnss.fix_type = 0;
          out.gnss.satellites = 0;
        }
        return;
    }
    const bool imu = c == SensorChannel::kAccel || c == SensorChannel::kGyro;
    const bool both_imu_out =
        imu && at(c == SensorChannel::kAccel ? SensorChannel::kGyro : SensorChannel::kAccel, SensorFaultMode::kDropout).active;
    // The IMU's one bit goes only when both its parts are out.
    if (!imu || both_imu_out) out.new_mask &= ~kMaskBits[ci];
  }
}

}  // namespace evtol
