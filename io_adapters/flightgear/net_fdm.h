#pragma once
// FlightGear's native FDM packet, version 24 (FlightGear src/Network/net_fdm.hxx,
// FG_NET_FDM_VERSION 24): 408 bytes, every field in network byte order (doubles and floats
// byte-swapped as 64- and 32-bit words), sent over UDP to an fgfs started with
//   fgfs --fdm=null --native-fdm=socket,in,HZ,,PORT,udp
// so FlightGear only draws what we fly. Layout (byte offsets):
//   0 version, 4 padding; 8 longitude, 16 latitude [rad], 24 altitude MSL [m] (doubles);
//   32 agl [m], 36 phi, 40 theta, 44 psi, 48 alpha, 52 beta [rad]; 56 phidot, 60 thetadot,
//   64 psidot [rad/s], 68 vcas [kt], 72 climb rate [ft/s], 76 v_north, 80 v_east, 84 v_down,
//   88-96 the same relative to the air mass [ft/s]; 100-108 body accelerations [ft/s^2];
//   112 stall warning, 116 slip [deg]; 120 num_engines, 124 eng_state[4], 140 rpm[4], then
//   fuel flow, fuel pressure, EGT, CHT, MP, TIT, oil temperature, oil pressure [4] each;
//   284 num_tanks, 288 fuel_quantity[4]; 304 num_wheels, 308 wow[3], 320 gear_pos[3],
//   332 gear_steer[3], 344 gear_compression[3]; 356 cur_time, 360 warp, 364 visibility [m];
//   368 elevator, elevator trim, left/right flap, left/right aileron, rudder, nose wheel,
//   speedbrake, spoilers (normalised -1..1).
// We fill position, attitude, rates, air data, velocities, accelerations, the first four
// rotors as engines (rpm) and the gear's weight on wheels; the rest is zero (the control
// surfaces too: which of an aircraft's surfaces is FlightGear's elevator or rudder is
// not known to this code yet).

#include <array>
#include <cstdint>

#include "sim_core/sim/vehicle_truth.h"

namespace evtol::flightgear {

inline constexpr std::size_t kNetFdmSize = 408;
inline constexpr std::uint32_t kNetFdmVersion = 24;

struct NetFdmExtras {
  bool weight_on_wheels = false;
  double agl_m = 0.0;
  std::uint32_t unix_time = 0;        // 0: FlightGear keeps its own clock
};

std::array<std::uint8_t, kNetFdmSize> encode_net_fdm(const VehicleTruth& t, const NetFdmExtras& x);

}  // namespace evtol::flightgear
