#pragma once
// Steady (periodic) operating points of a Rotor: the inflow states at which the
// inflow equations (annular or Pitt-Peters) are in equilibrium with the blade loads
// averaged over one blade passage (2 pi / b of azimuth, sampled at `azimuth_samples`
// points), so the result is the time average a test stand measures. Solved by
// Newton's method on the inflow states (3, or one per annulus plus 2) with a
// finite-difference Jacobian and a backtracking line search; failure to converge is
// reported, never hidden. Rotors with blade
// hinges are marched in time to their periodic state instead (rotor_steady.cpp).

#include <functional>
#include <vector>

#include "sim_core/components/rotor.h"

namespace evtol {

struct SteadyCondition {
  double omega_radps = 0.0;
  double collective_rad = 0.0;
  Vec3 vel_hub_mps = Vec3::Zero();  // hub velocity relative to the air, hub frame
  double density_kgpm3 = 0.0;
  double speed_of_sound_mps = 0.0;
  double viscosity_pas = kSeaLevelViscosity_pas;  // rotor.h
  double ground_inflow_factor = 0.0;  // RotorInput's (ground_effect.h)
  // Optional interference: the air velocity added at a hub-frame point (an upstream
  // rotor's slipstream, interference/slipstream.h), read at every blade element of
  // every azimuth sample. Rigid hubs only.
  std::function<Vec3(const Vec3& point_hub_m)> external_velocity_hub = nullptr;
};

struct SteadyResult {
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;  // max |inflow state change| of the last Newton step
  InflowState inflow;  // l0 (with the annular inflow, the disc's mean), lx, ly
  // The rotor's state slice (Rotor::state_size()) at azimuth 0 with the steady inflow
  // (and, hinged, the marched hinge states): Rotor::copy_inflow takes it into a state.
  std::vector<double> state;
  RotorOutput mean;  // azimuth-averaged loads; coefficients from the averages
};

SteadyResult solve_steady(const Rotor& rotor, const SteadyCondition& c, int azimuth_samples = 16);

// Collective that gives `thrust_n` (secant on the steady solution); returns the
// result at that collective. Throws std::runtime_error if no collective in
// [-30, 45] deg reaches it.
SteadyResult trim_thrust(const Rotor& rotor, SteadyCondition c, double thrust_n,
                         double* collective_rad_out, int azimuth_samples = 16);

}  // namespace evtol
