#include "io_adapters/flightgear/net_fdm.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "sim_core/environment/atmosphere.h"
#include "sim_core/math/units.h"
#include "sim_core/environment/air_data_relations.h"

namespace evtol::flightgear {
namespace {

constexpr double kFtPerM = 1.0 / 0.3048;  // international foot (SimGear's SG_FEET_TO_METER)
constexpr double kKtPerMps = 3600.0 / 1852.0;

class Writer {
 public:
  explicit Writer(std::array<std::uint8_t, kNetFdmSize>& b) : b_(b) {}
  void u32(std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b_[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
  }
  void f32(std::size_t at, double v) { u32(at, std::bit_cast<std::uint32_t>(static_cast<float>(v))); }
  void f64(std::size_t at, double v) {
    const auto u = std::bit_cast<std::uint64_t>(v);
    for (int i = 0; i < 8; ++i) b_[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(u >> (56 - 8 * i));
  }
  void vec3_ft(std::size_t at, const Vec3& v_m) {
    for (int i = 0; i < 3; ++i) f32(at + 4 * static_cast<std::size_t>(i), v_m[i] * kFtPerM);
  }

 private:
  std::array<std::uint8_t, kNetFdmSize>& b_;
};

}  // namespace

double calibrated_airspeed_mps(double true_airspeed_mps, double altitude_msl_m) {
  const AtmosphereSample air = isa(std::clamp(altitude_msl_m, -2000.0, 32000.0));
  const double qc = air_data::impact_pressure_pa(true_airspeed_mps, air.pressure_pa, air.temperature_k);
  return air_data::airspeed_from_impact_pressure(qc, air_data::kP0_pa, air_data::kT0_k);
}

std::array<std::uint8_t, kNetFdmSize> encode_net_fdm(const VehicleTruth& t, const NetFdmExtras& x) {
  std::array<std::uint8_t, kNetFdmSize> b{};
  Writer w(b);
  w.u32(0, kNetFdmVersion);
  const Geodetic at = x.render_origin ? ned_to_geodetic(*x.render_origin, t.pos_ned_m) : t.geodetic;
  w.f64(8, deg_to_rad(at.longitude_deg));
  w.f64(16, deg_to_rad(at.latitude_deg));
  w.f64(24, at.altitude_msl_m);
  w.f32(32, x.agl_m);
  w.f32(36, t.euler.roll_rad);
  w.f32(40, t.euler.pitch_rad);
  w.f32(44, t.euler.yaw_rad < 0.0 ? t.euler.yaw_rad + 2.0 * kPi : t.euler.yaw_rad);
  w.f32(48, t.angle_of_attack_rad);
  w.f32(52, t.sideslip_rad);
  // Euler angle rates from the body rates: the 3-2-1 kinematic equations (Stevens & Lewis,
  // "Aircraft Control and Simulation"); the unit test checks them by finite differences.
  const double phi = t.euler.roll_rad, theta = t.euler.pitch_rad;
  const double p = t.omega_body_radps.x(), q = t.omega_body_radps.y(), r = t.omega_body_radps.z();
  const double ct = std::max(std::cos(theta), 1e-6);
  w.f32(56, p + (q * std::sin(phi) + r * std::cos(phi)) * std::tan(theta));
  w.f32(60, q * std::cos(phi) - r * std::sin(phi));
  w.f32(64, (q * std::sin(phi) + r * std::cos(phi)) / ct);
  // Air data from where the sim flies (t.geodetic), not where FlightGear draws it.
  w.f32(68, calibrated_airspeed_mps(t.true_airspeed_mps, t.geodetic.altitude_msl_m) * kKtPerMps);
  w.f32(72, -t.vel_ned_mps.z() * kFtPerM);
  w.vec3_ft(76, t.vel_ned_mps);
  w.vec3_ft(88, t.vel_body_mps);
  w.vec3_ft(100, t.specific_force_body_mps2);
  // 112 stall_warning: 0. 116: the slip-skid ball, SlipSkidBall::update()'s formula.
  const double a_y = t.specific_force_body_mps2.y() * kFtPerM, a_z = t.specific_force_body_mps2.z() * kFtPerM;
  w.f32(116, a_y / std::max(-a_z, 1.0) * 10.0);
  const std::size_t engines = std::min<std::size_t>(t.rotor_speed_radps.size(), 4);
  w.u32(120, static_cast<std::uint32_t>(engines));
  for (std::size_t i = 0; i < engines; ++i) {
    w.u32(124 + 4 * i, t.rotor_speed_radps[i] > 1.0 ? 2 : 0);  // running / off
    w.f32(140 + 4 * i, radps_to_rpm(t.rotor_speed_radps[i]));
  }
  w.u32(304, 1);
  w.u32(308, x.weight_on_wheels ? 1 : 0);
  w.f32(320, 1.0);  // gear down
  return b;
}

}  // namespace evtol::flightgear
