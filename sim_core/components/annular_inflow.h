#pragma once
// Radially resolved dynamic inflow: per blade-element annulus one axial momentum
// balance for the mean (azimuth-averaged) induced velocity and one angular momentum
// balance for the swirl, with Pitt-Peters' first-harmonic states for the skewed wake in
// edgewise flight. The choice against Peters-He and the limits are in
// docs/model/inflow.md.
//
// Induced velocity ratio at a blade element of annulus j, positive downstream (+z_hub):
//   lambda_i(x, y) = lambda_j + (lx x + ly y) / R
// and the swirl (tangential induced velocity, in the blades' direction of motion, at the
// disc) sigma_j Omega R. States: lambda_j and sigma_j per annulus (j = 0..n-1, the
// rotor's elements), lx, ly, and l0, the area-weighted mean of the lambda_j (it is what the slipstream model and the analysis
// read as "the" disc inflow; its derivative is the weighted sum of theirs, so it stays
// the mean exactly).
//
// Annulus j (radius x_j = r_j/R, width dx_j, area fraction a_j = 2 x_j dx_j) carries the
// thrust dT_j of all blades' elements there; its local load coefficient is
//   c_j = dT_j / (rho A (Omega R)^2 a_j)        (c_j = CT for a uniformly loaded disc)
// and its momentum balance, with Prandtl's tip-loss factor F_j (blade average at that
// radius) taking the annulus-averaged induced velocity F_j lambda_j (Leishman,
// Principles of Helicopter Aerodynamics, 2nd ed., eq. 3.127: dCT = 4 F lambda lambda_i x dx
// in axial flow; Glauert's mass flow in edgewise flight, as Pitt-Peters' mean row),
//   M0 dlambda_j/dtau = c_j - 2 F_j VT_j (lambda_j - d_j),
//   VT_j = sqrt(mu^2 + (mu_z + lambda_j)^2),
//   d_j = -(15 pi/64) X C1w / V   (Pitt-Peters' coupling of the mean to the moment),
// tau = Omega t, M0 = 128/(75 pi) (Pitt-Peters' mean apparent mass). With uniform
// loading and F = 1 every annulus moves as Pitt-Peters' l0 does. Steady state:
//   hover c_j = 2 F_j lambda_j^2, climb and propeller c_j = 2 F_j (mu_z + lambda_j) lambda_j:
// blade-element momentum theory with tip loss, exactly.
// Swirl: the annulus's torque coefficient q_j = dQ_j / (rho A (Omega R)^2 R a_j) is the
// angular momentum the air takes, twice the disc's swirl in the far wake (Glauert's
// propeller theory; McCormick, Aerodynamics of V/STOL Flight, 1967, ch. 4; Adkins &
// Liebeck, J. Propulsion 10(5), 1994: dQ = 4 pi r^3 rho (V + v) Omega a' F dr):
//   M0 dsigma_j/dtau = q_j / x_j - 2 F_j VT_j sigma_j,
// steady q_j = 2 F_j VT_j x_j sigma_j. The apparent mass is the axial one (an
// assumption: no published value for the swirl of a finite-state wake).
// Harmonics (wind axes w, l as pitt_peters_inflow.h): Pitt-Peters' rows 2-3 with the
// mean in equilibrium,
//   targets  tw = (15 pi/64) X CT/VT + 2 (1 - X^2) C1w / V,  tl = 2 (1 + X^2) C1l / V,
//   M1 dlw/dtau = (tw - lw) / (2 VT det),  M1 dll/dtau = (tl - ll) V / (2 (1 + X^2)),
//   det = ((1 - X^2) + (15 pi/64)^2 X^2) / (VT V)   (the (l0, lw) block of L, inverted
//   with the mean's error zero), with VT, V and X of the mean state l0.
// Loads CT, C1 as Pitt-Peters' (over the F-weighted disc area B^2, rotor.h).

#include <span>

#include "sim_core/components/pitt_peters_inflow.h"

namespace evtol {

// An aggregate without defaults, set whole ({c_j, q_j, F_j}): the rotor keeps an array of
// kMaxElements on the stack per evaluation and writes only its annuli's entries (default
// values cost 3 kB of stores a call).
struct AnnulusLoads {
  double load;        // c_j, above
  double torque;      // q_j, above
  double tip_factor;  // F_j, blade average, > 0
};

class AnnularInflow {
 public:
  // Tip-loss factor floor in the momentum balance: F vanishes at the tip itself; the
  // outermost element midpoint has F of order 0.1-0.3, so the floor only keeps the
  // balance finite for an element placed at the tip.
  static constexpr double kMinTipFactor = 1e-3;

  // d/dtau of the annulus states (written to dlambda and dswirl), of l0 (the weighted
  // mean, with weights w_j = a_j / sum a_j) and of lx, ly (into d_harmonic.lx, .ly; .l0
  // is the mean's rate). `s` holds l0 = the current mean, lx, ly; x the annuli's r/R.
  static void derivative_tau(const InflowState& s, std::span<const double> lambda,
                             std::span<const double> swirl, std::span<const double> weight,
                             std::span<const double> x, const InflowFlow& f, const InflowLoads& c,
                             std::span<const AnnulusLoads> annuli, std::span<double> dlambda,
                             std::span<double> dswirl, InflowState& d_harmonic);
};

}  // namespace evtol
