#pragma once
// FlightGear's native FDM packet, version 24, as FlightGear 2020.3 reads it: the struct
// FGNetFDM of src/Network/net_fdm.hxx (FG_NET_FDM_VERSION 24; unchanged on the 2020.3
// branch, FlightGear 2024.1 moved to version 25) is 408 bytes, every field in network
// byte order (a double as one big-endian 64-bit word, a float as a 32-bit one), sent over
// UDP to an fgfs started with
//   fgfs --fdm=null --native-fdm=socket,in,HZ,127.0.0.1,PORT,udp
// so FlightGear only draws what we fly. FGNativeFDM::process() takes a datagram only when
// it is exactly sizeof(FGNetFDM) long; FGNetFDM2Props() (src/Network/native_fdm.cxx)
// then swaps the bytes and, when version == 24, writes the property tree. What each field
// is and what FlightGear does with it (offset: field, what we send):
//   0 version (24); 4 padding
//   8 longitude, 16 latitude [rad, double] -> /position/longitude-deg, latitude-deg
//   24 altitude [m MSL, double] -> /position/altitude-ft (x 1/0.3048)
//   32 agl [m] -> /position/altitude-agl-ft; FlightGear uses its own terrain when <= -9000.
//      We send the height above the sim's flat ground (-down of the NED position).
//   36 phi, 40 theta, 44 psi [rad] -> /orientation/roll-, pitch-, heading-deg: the 3-2-1
//      Euler angles of the body (FRD) in the local NED frame; psi in [0, 2 pi).
//   48 alpha [rad] -> /orientation/alpha-deg; 52 beta [rad] -> /orientation/side-slip-rad
//   56 phidot, 60 thetadot, 64 psidot [rad/s] -> /orientation/roll-, pitch-, yaw-rate-degps:
//      Euler angle rates (JSBSim fills them from FGAuxiliary::GetEulerRates), not p, q, r.
//   68 vcas [kt] -> /velocities/airspeed-kt (what the airspeed indicator shows). The
//      truth carries true airspeed only: we send the calibrated airspeed of that TAS in
//      the ISA standard day at the sim's altitude (sim_core/sensors/air_data.h's
//      isentropic relations; VehicleState carries no temperature offset).
//   72 climb_rate [ft/s] -> /velocities/vertical-speed-fps: -v_down
//   76 v_north, 80 v_east, 84 v_down [ft/s] -> /velocities/speed-north-, east-, down-fps
//   88 v_body_u, 92 v_body_v, 96 v_body_w [ft/s] -> /velocities/uBody-, vBody-, wBody-fps:
//      the velocity relative to the Earth in body axes (JSBSim: FGPropagate::GetUVW). Until
//      FlightGear commit ecfdf354f (2013, still version 24) they were named
//      v_wind_body_north/east/down, "relative to the local airmass", yet already written
//      from and read into uBody/vBody/wBody; the commit renamed them to what they carry.
//   100 A_X_pilot, 104 A_Y_pilot, 108 A_Z_pilot [ft/s^2] -> /accelerations/pilot/x-, y-,
//      z-accel-fps_sec: specific force (non-gravitational force / mass) in body axes, -g
//      on z at rest. JSBSim gives it at the pilot's eye point; we send it at the CG.
//   112 stall_warning [0..1] -> /sim/alarms/stall-warning: 0 (the truth has no stall model)
//   116 slip_deg -> /instrumentation/slip-skid-ball/indicated-slip-skid, and FlightGear sets
//      that instrument's override, so the ball shows only this number: we send what
//      SlipSkidBall::update() (src/Instrumentation/slip_skid_ball.cxx) would compute from
//      the same accelerations, 10 * A_Y / max(-A_Z, 1), without its low-pass.
//   120 num_engines (FlightGear loops over it into 4-slot arrays: at most 4), 124
//      eng_state[4] (0 off, 1 cranking, 2 running) -> /engines/engine[i]/running, cranking;
//      140 rpm[4] [rev/min] -> rpm; then fuel_flow, fuel_px, egt, cht, mp_osi, tit,
//      oil_temp, oil_px [4] each at 156..284 -> the engine's properties: 0. The first
//      four rotors are the engines (running above 1 rad/s).
//   284 num_tanks, 288 fuel_quantity[4] -> /consumables/fuel/tank[i]: 0 tanks.
//   304 num_wheels, 308 wow[3], 320 gear_pos[3], 332 gear_steer[3], 344 gear_compression[3]
//      -> /gear/gear[i]/wow, position-norm, steering-norm, compression-norm: one wheel,
//      the sim's weight on wheels, gear down.
//   356 cur_time, 360 warp, 364 visibility: byte-swapped but ignored by 2020.3 (the code
//      that would read them is commented out): 0.
//   368 elevator, elevator_trim_tab, left_flap, right_flap, left_aileron, right_aileron,
//      rudder, nose_wheel, speedbrake, spoilers (to 404) -> /surface-positions/*-pos-norm:
//      0 (which of an aircraft's surfaces is FlightGear's elevator or rudder is not known
//      to this code yet).

#include <array>
#include <cstdint>
#include <optional>

#include "idl/contract/vehicle_truth.h"

namespace evtol::flightgear {

inline constexpr std::size_t kNetFdmSize = 408;
inline constexpr std::uint32_t kNetFdmVersion = 24;

struct NetFdmExtras {
  bool weight_on_wheels = false;
  double agl_m = 0.0;
  // Where FlightGear draws the vehicle: none, where the sim has it (the truth's geodetic
  // position, from the scenario origin); else the truth's NED position placed at this
  // point by the sim's own flat-Earth relation (ned_to_geodetic, sim_core/environment/geodesy.h),
  // e.g. on scenery FlightGear has. Only the drawing moves: air data stay the sim's.
  std::optional<GeodeticOrigin> render_origin;
};

std::array<std::uint8_t, kNetFdmSize> encode_net_fdm(const VehicleTruth& t, const NetFdmExtras& x);

// Calibrated airspeed of a true airspeed in the ISA standard day at altitude_msl_m
// (clamped to the ISA's -2000..32000 m), by the pitot-static relations of
// sim_core/sensors/air_data.h: equal to TAS at sea level.
double calibrated_airspeed_mps(double true_airspeed_mps, double altitude_msl_m);

}  // namespace evtol::flightgear
