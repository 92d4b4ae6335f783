#pragma once
// Forces and moments, body axes (FRD), about the centre of gravity.

#include "sim_core/math/frames.h"

namespace evtol {

struct RigidBodyLoads {
  Vec3 force_body_n = Vec3::Zero();
  Vec3 moment_body_nm = Vec3::Zero();  // about the CG
};

// Loads by part, body axes, about the CG (the paper's Table 5 categories follow
// this split).
struct AircraftLoads {
  RigidBodyLoads rotors, surfaces, fuselage, gear;
  bool weight_on_wheels = false;
  RigidBodyLoads total() const {
    RigidBodyLoads t;
    t.force_body_n = rotors.force_body_n + surfaces.force_body_n + fuselage.force_body_n + gear.force_body_n;
    t.moment_body_nm = rotors.moment_body_nm + surfaces.moment_body_nm + fuselage.moment_body_nm +
                       gear.moment_body_nm;
    return t;
  }
};

}  // namespace evtol
