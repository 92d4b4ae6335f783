#pragma once
// The true quantities the sensor models measure, taken from the aircraft state at a
// frame start (sim/simulation.h fills it).

#include <cstdint>

#include "sim_core/environment/atmosphere.h"
#include "sim_core/math/frames.h"

namespace evtol {

struct SensorTruth {
  std::int64_t time_ns = 0;
  Vec3 pos_ned_m = Vec3::Zero();       // from the scenario origin
  Vec3 vel_ned_mps = Vec3::Zero();
  Quat q_ned_body = Quat::Identity();
  Vec3 omega_body_radps = Vec3::Zero();
  Vec3 specific_force_body_mps2 = Vec3::Zero();  // (total non-gravitational force) / mass
  Vec3 vel_air_body_mps = Vec3::Zero();          // the aircraft relative to the air, body axes
  AtmosphereSample air{};                        // at the aircraft's altitude
};

}  // namespace evtol
