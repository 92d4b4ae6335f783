#pragma once
// 6-DOF rigid body: flat-earth NED world, FRD body axes at the centre of gravity,
// quaternion attitude q_ned_body. Constant mass and inertia (battery aircraft).
//
// State (13 values, in this order in its StateSlice):
//   pos_ned_m[3], vel_body_mps[3], q_ned_body[w,x,y,z], omega_body_radps[3]
// Input: resultant external force and moment about the CG in body axes, excluding
// gravity, which the body adds from its own mass.
// Equations (e.g. Stevens, Lewis & Johnson, Aircraft Control and Simulation, 3rd ed.,
// eqs. 1.7-18 to 1.7-21):
//   d/dt pos_ned  = R_ned_body v_b
//   d/dt v_b      = F_b / m + R_ned_body^T g_ned - omega x v_b
//   d/dt q        = 1/2 q (x) [0, omega]
//   d/dt omega    = I^-1 (M_b - omega x I omega)

#include "idl/contract/loads.h"
#include "sim_core/dynamics/state_layout.h"
#include "sim_core/math/frames.h"

namespace evtol {

struct RigidBodyParams {
  double mass_kg = 0.0;
  Mat3 inertia_body_kgm2 = Mat3::Zero();  // about the CG, body axes
};

struct RigidBodyState {
  Vec3 pos_ned_m = Vec3::Zero();
  Vec3 vel_body_mps = Vec3::Zero();
  Quat q_ned_body = Quat::Identity();
  Vec3 omega_body_radps = Vec3::Zero();
};

class RigidBody {
 public:
  static constexpr int kStateSize = 13;

  // Throws std::invalid_argument for a non-positive mass or an inertia that is not
  // symmetric positive definite.
  explicit RigidBody(const RigidBodyParams& params);

  static RigidBodyState read(const double* x);
  static void write(const RigidBodyState& s, double* x);

  void derivative(const double* x, const RigidBodyLoads& loads, const Vec3& gravity_ned_mps2,
                  double* xdot) const;

  // Re-normalises the attitude quaternion after an integration step.
  static void normalize(double* x);

  // Invariants used by tests and monitors.
  double kinetic_energy_j(const RigidBodyState& s) const;
  Vec3 angular_momentum_ned(const RigidBodyState& s) const;

  const RigidBodyParams& params() const { return params_; }

 private:
  RigidBodyParams params_;
  Mat3 inertia_inv_;
};

}  // namespace evtol
