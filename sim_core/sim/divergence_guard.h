#pragma once
// The physics' divergence guard: after every step, the state is checked before anything reads
// it. A state that is not finite, or a rigid body beyond anything the aircraft can fly, stops
// the run at that step with DivergenceError naming the state (the layout's name for it, the
// index within) and its value. The bounds are far outside any flight and inside the models'
// ranges, so that a runaway is caught before a model throws an error about itself (the ISA's
// altitude range, a tip-loss factor of a NaN inflow):
//   height above the origin  -1,000 .. 30,000 m   (the ISA table: -2,000 .. 32,000 m)
//   speed |v_body|           <= 500 m/s           (Mach 1.5 at sea level)
//   body rate |omega|        <= 50 rad/s          (8 turns a second)
//   quaternion norm          0.5 .. 1.5           (renormalised to 1 every step)
// The state that diverged is not kept: Simulation restores the state before the step, so
// what was logged and published is the last good one.

#include <stdexcept>
#include <string>

#include "sim_core/dynamics/state_layout.h"

namespace evtol {

class DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DivergenceBounds {
  double min_height_m = -1000.0, max_height_m = 30000.0;
  double max_speed_mps = 500.0;
  double max_body_rate_radps = 50.0;
};

// Why `x` is not a state to go on from, or empty. `body` is the rigid body's slice
// (RigidBody's layout: position NED, velocity body, quaternion, body rates).
std::string divergence(const StateLayout& layout, const StateSlice& body, const StateVector& x,
                       const DivergenceBounds& bounds = {});

}  // namespace evtol
