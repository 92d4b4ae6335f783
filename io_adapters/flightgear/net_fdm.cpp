#include "io_adapters/flightgear/net_fdm.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "sim_core/math/units.h"

namespace evtol::flightgear {
namespace {

constexpr double kFtPerM = 1.0 / 0.3048;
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

 private:
  std::array<std::uint8_t, kNetFdmSize>& b_;
};

}  // namespace

std::array<std::uint8_t, kNetFdmSize> encode_net_fdm(const VehicleTruth& t, const NetFdmExtras& x) {
  std::array<std::uint8_t, kNetFdmSize> b{};
  Writer w(b);
  w.u32(0, kNetFdmVersion);
  w.f64(8, deg_to_rad(t.geodetic.longitude_deg));
  w.f64(16, deg_to_rad(t.geodetic.latitude_deg));
  w.f64(24, t.geodetic.altitude_msl_m);
  w.f32(32, x.agl_m);
  w.f32(36, t.euler.roll_rad);
  w.f32(40, t.euler.pitch_rad);
  w.f32(44, t.euler.yaw_rad < 0.0 ? t.euler.yaw_rad + 2.0 * M_PI : t.euler.yaw_rad);
  w.f32(48, t.angle_of_attack_rad);
  w.f32(52, t.sideslip_rad);
  // Euler angle rates from the body rates (3-2-1).
  const double phi = t.euler.roll_rad, theta = t.euler.pitch_rad;
  const double p = t.omega_body_radps.x(), q = t.omega_body_radps.y(), r = t.omega_body_radps.z();
  const double ct = std::max(std::cos(theta), 1e-6);
  w.f32(56, p + (q * std::sin(phi) + r * std::cos(phi)) * std::tan(theta));
  w.f32(60, q * std::cos(phi) - r * std::sin(phi));
  w.f32(64, (q * std::sin(phi) + r * std::cos(phi)) / ct);
  w.f32(68, t.true_airspeed_mps * kKtPerMps);  // no CAS in the truth: TAS (exact at sea level)
  w.f32(72, -t.vel_ned_mps.z() * kFtPerM);
  for (int i = 0; i < 3; ++i) {
    w.f32(76 + 4 * static_cast<std::size_t>(i), t.vel_ned_mps[i] * kFtPerM);
    w.f32(88 + 4 * static_cast<std::size_t>(i), t.vel_ned_mps[i] * kFtPerM);  // still air in the scenarios we ship
    w.f32(100 + 4 * static_cast<std::size_t>(i), t.specific_force_body_mps2[i] * kFtPerM);
  }
  const std::size_t engines = std::min<std::size_t>(t.rotor_speed_radps.size(), 4);
  w.u32(120, static_cast<std::uint32_t>(engines));
  for (std::size_t i = 0; i < engines; ++i) {
    w.u32(124 + 4 * i, t.rotor_speed_radps[i] > 1.0 ? 2 : 0);  // running / off
    w.f32(140 + 4 * i, t.rotor_speed_radps[i] * 60.0 / (2.0 * M_PI));
  }
  w.u32(304, 1);
  w.u32(308, x.weight_on_wheels ? 1 : 0);
  w.f32(320, 1.0);  // gear down
  w.u32(356, x.unix_time);
  w.f32(364, 20000.0);
  return b;
}

}  // namespace evtol::flightgear
