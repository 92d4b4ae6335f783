#pragma once
// Classical fourth-order Runge-Kutta with a fixed step (paper 5.1: RK4, 5 ms).
//
// A System provides
//   void derivative(double t_s, const StateVector& x, StateVector& xdot) const;
// and optionally
//   void pre_step(const StateVector& x) const; // e.g. quantities held over the step
//   void post_step(StateVector& x) const;   // e.g. quaternion re-normalisation
// The derivative must be free of side effects: RK4 calls it four times per step.
// All stage buffers are sized once in the constructor; step() does not allocate.

#include <concepts>

#include "sim_core/dynamics/state_layout.h"

namespace evtol {

template <class S>
concept OdeSystem = requires(const S& s, double t, const StateVector& x, StateVector& xd) {
  { s.derivative(t, x, xd) };
};

class Rk4 {
 public:
  explicit Rk4(int state_size)
      : k1_(state_size), k2_(state_size), k3_(state_size), k4_(state_size), tmp_(state_size) {}

  template <OdeSystem S>
  void step(const S& sys, double t_s, double h_s, StateVector& x) {
    if constexpr (requires { sys.pre_step(x); }) sys.pre_step(x);
    sys.derivative(t_s, x, k1_);
    tmp_.noalias() = x + (0.5 * h_s) * k1_;
    sys.derivative(t_s + 0.5 * h_s, tmp_, k2_);
    tmp_.noalias() = x + (0.5 * h_s) * k2_;
    sys.derivative(t_s + 0.5 * h_s, tmp_, k3_);
    tmp_.noalias() = x + h_s * k3_;
    sys.derivative(t_s + h_s, tmp_, k4_);
    x += (h_s / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    if constexpr (requires { sys.post_step(x); }) sys.post_step(x);
  }

 private:
  StateVector k1_, k2_, k3_, k4_, tmp_;
};

}  // namespace evtol
