// FGNetFDM v24 (io_adapters/flightgear/net_fdm.h): 408 bytes, big-endian fields at the
// offsets of FlightGear's net_fdm.hxx, in FlightGear's units (rad, m, ft/s, kt).

#include "io_adapters/flightgear/net_fdm.h"

#include <bit>
#include <cmath>

#include <gtest/gtest.h>

#include "sim_core/math/units.h"

namespace evtol::flightgear {
namespace {

std::uint32_t u32(const std::array<std::uint8_t, kNetFdmSize>& b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) << 24 | static_cast<std::uint32_t>(b[at + 1]) << 16 |
         static_cast<std::uint32_t>(b[at + 2]) << 8 | b[at + 3];
}
double f32(const std::array<std::uint8_t, kNetFdmSize>& b, std::size_t at) { return std::bit_cast<float>(u32(b, at)); }
double f64(const std::array<std::uint8_t, kNetFdmSize>& b, std::size_t at) {
  return std::bit_cast<double>(static_cast<std::uint64_t>(u32(b, at)) << 32 | u32(b, at + 4));
}

TEST(NetFdm, FieldsAtTheirOffsetsInNetworkOrderAndFlightGearUnits) {
  VehicleTruth t;
  t.geodetic = {48.1, 11.6, 620.5};
  t.euler = {0.1, 0.05, -0.5};
  t.vel_ned_mps = Vec3(30.48, 0.0, -3.048);  // 100 ft/s north, climbing 10 ft/s
  t.true_airspeed_mps = 1852.0 / 3600.0 * 60.0;  // 60 kt
  t.specific_force_body_mps2 = Vec3(0.0, 0.0, -9.81);
  t.rotor_speed_radps = {100, 100, 100, 100, 100, 100};
  NetFdmExtras x;
  x.weight_on_wheels = true;
  x.agl_m = 100.0;
  const auto b = encode_net_fdm(t, x);
  EXPECT_EQ(b.size(), 408u);
  EXPECT_EQ(b[0], 0);
  EXPECT_EQ(b[3], 24) << "version 24, big-endian";
  EXPECT_DOUBLE_EQ(f64(b, 8), deg_to_rad(11.6));   // longitude first
  EXPECT_DOUBLE_EQ(f64(b, 16), deg_to_rad(48.1));
  EXPECT_DOUBLE_EQ(f64(b, 24), 620.5);
  EXPECT_FLOAT_EQ(static_cast<float>(f32(b, 32)), 100.0f);
  EXPECT_FLOAT_EQ(static_cast<float>(f32(b, 36)), 0.1f);
  EXPECT_NEAR(f32(b, 44), 2.0 * M_PI - 0.5, 1e-6) << "heading 0..2 pi";
  EXPECT_NEAR(f32(b, 68), 60.0, 1e-4) << "kt";
  EXPECT_NEAR(f32(b, 72), 10.0, 1e-4) << "climb rate ft/s";
  EXPECT_NEAR(f32(b, 76), 100.0, 1e-4) << "v_north ft/s";
  EXPECT_NEAR(f32(b, 108), -9.81 / 0.3048, 1e-3) << "A_Z_pilot ft/s^2";
  EXPECT_EQ(u32(b, 120), 4u) << "four engines at most";
  EXPECT_NEAR(f32(b, 140), 100.0 * 60.0 / (2.0 * M_PI), 1e-3) << "rpm";
  EXPECT_EQ(u32(b, 304), 1u);
  EXPECT_EQ(u32(b, 308), 1u) << "weight on wheels";
}

}  // namespace
}  // namespace evtol::flightgear
