#pragma once
// Pitt-Peters 3-state dynamic inflow (Pitt & Peters, Vertica 5(1), 1981; Peters &
// HaQuang, JAHS 33(4), 1988), written in the hub frame so that it needs no wind-axis
// state and stays continuous through hover. ../shared/refdata/dynamic_inflow/ and
// ../shared/refdata/formulas.md hold the equations this follows.
//
// Induced velocity ratio over the disc, positive downstream (+z_hub):
//   lambda_i(x, y) = l0 + (lx x + ly y) / R          (x, y hub coordinates of a point)
// States l = [l0, lx, ly]. Loads C = [CT, C1x, C1y] with C1 the first moment of the
// thrust distribution about the hub, C1x = sum(dT x) / (rho A (Omega R)^2 R), so a
// load concentrated on one side raises the downwash on that side (this fixes the
// signs that the literature writes through CMx, CMy with varying conventions).
//
// In wind axes (w: in-plane direction the air moves to, l: z_hub x w) the model is
//   M dl/dtau + L^-1 l = C,   tau = Omega t,
//   M = diag(128/(75 pi), 16/(45 pi), 16/(45 pi))   (Pitt & Peters 1981; Chen, NASA
//       TM-102219, 1989; the signs there go with their moment conventions. BladeAD's
//       documentation pairs 64/(45 pi) with the same L, which would make the harmonic
//       inflow four times slower; we follow the original.)
//   L = [[1/(2 VT),         -(15 pi/64) X / V,    0           ],
//        [(15 pi/64) X / VT,  2 (1 - X^2) / V,    0           ],
//        [0,                 0,                   2 (1 + X^2) / V]]   (Peters & HaQuang 1988)
//   lambda = mu_z + l0 (mean total inflow ratio), VT = sqrt(mu^2 + lambda^2),
//   V = (mu^2 + lambda (lambda + l0)) / VT, X = tan(chi/2), chi = atan2(mu, |lambda|)
//   (the wake skew from the shaft, on whichever side the wake leaves the disc).
// Steady state: l0 = CT / (2 VT), i.e. momentum theory in hover, climb, axial
// propeller flow and edgewise flight (Glauert). With X = 0 (axial flow) the
// harmonic block is isotropic, so the choice of w is immaterial there.
//
// Documented limits (finite everywhere, never NaN):
//  - VT and V are floored at kMinMassFlow: in the vortex-ring state the momentum
//    mass flow vanishes; the floor keeps l0 finite. It is far below any hover
//    inflow of a loaded rotor (l0 ~ 0.05-0.1), so momentum results are unchanged.
//  - X is clipped to 1 (chi <= 90 deg) as in OpenFAST AeroDyn's skewed-wake
//    correction; with |lambda| in chi it is reached only in edgewise flow with no
//    through-flow (lambda = 0).

#include <array>

#include "sim_core/math/frames.h"
#include "sim_core/math/units.h"

namespace evtol {

// The coupling of the mean and the fore-aft inflow in skewed flow, 15 pi / 64 (the matrix L
// above, Peters & HaQuang 1988): the uniform and the annular model both use it.
inline constexpr double kPittPetersCouple = 15.0 * kPi / 64.0;

struct InflowLoads {
  double ct = 0.0;   // T / (rho A (Omega R)^2), T along -z_hub
  double c1x = 0.0;  // first moment of thrust along x_hub, / (rho A (Omega R)^2 R)
  double c1y = 0.0;
};

struct InflowState {
  double l0 = 0.0, lx = 0.0, ly = 0.0;
};

struct InflowFlow {
  double mu = 0.0;          // in-plane air speed / (Omega R)
  double mu_z = 0.0;        // axial air speed through the disc, +z_hub, / (Omega R)
  double wind_x = 1.0;      // unit in-plane direction the air moves to (hub x, y)
  double wind_y = 0.0;
};

struct InflowCoefficients {
  double vt = 0.0, v = 0.0, chi_rad = 0.0, x_skew = 0.0;
};

class PittPetersInflow {
 public:
  static constexpr double kMinMassFlow = 1e-3;
  static constexpr double kM0 = 128.0 / (75.0 * 3.14159265358979323846);
  static constexpr double kM1 = 16.0 / (45.0 * 3.14159265358979323846);

  static InflowCoefficients coefficients(const InflowState& s, const InflowFlow& f);

  // d/dtau of the states (multiply by Omega for d/dt).
  static InflowState derivative_tau(const InflowState& s, const InflowFlow& f,
                                    const InflowLoads& c);

  // The steady states for loads c at flow f (iterating only on VT's dependence on
  // l0, which the caller handles; this is L * C with the given state's VT and V).
  static InflowState steady(const InflowState& s, const InflowFlow& f, const InflowLoads& c);
};

}  // namespace evtol
