#pragma once
// Ground truth of the aircraft at one instant (what VehicleState carries over DDS).

#include <cstdint>
#include <vector>

#include "idl/contract/loads.h"
#include "sim_core/environment/geodesy.h"
#include "sim_core/math/frames.h"

namespace evtol {

struct VehicleTruth {
  std::uint64_t frame = 0;
  std::int64_t time_ns = 0;
  Vec3 pos_ned_m = Vec3::Zero();
  Geodetic geodetic;
  Quat q_ned_body = Quat::Identity();
  EulerAngles euler;
  Vec3 vel_ned_mps = Vec3::Zero(), vel_body_mps = Vec3::Zero(), omega_body_radps = Vec3::Zero();
  Vec3 accel_ned_mps2 = Vec3::Zero(), specific_force_body_mps2 = Vec3::Zero();
  double true_airspeed_mps = 0.0, angle_of_attack_rad = 0.0, sideslip_rad = 0.0;
  std::vector<double> rotor_speed_radps, rotor_thrust_n, tilt_rad, surface_deflection_rad;
  AircraftLoads loads;
};

}  // namespace evtol
