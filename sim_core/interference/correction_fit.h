#pragma once
// The VPM correction procedure of paper 4.4 (Fig. 18): a higher-fidelity run (the
// vortex-particle tool, or any other) gives the time-averaged velocities a rotor
// induces at a row of control points that stand for a straight wing. We compute the
// wing lift those velocities produce, then scale the slipstream model's distributions
// until the model's velocities produce the same wing lift. Two ways (FitTargets):
//   lift (the paper's: "using the lift force of the wing as the target value, the
//     velocity distribution obtained from slipstream theory is holistically adjusted"):
//     one factor scales the axial and the tangential distribution together;
//   lift_and_roll: two factors (k_axial, k_tangential) match the lift and the rolling
//     moment about the rotor axis (the axial part loads the span symmetrically, the
//     swirl antisymmetrically). Our vortex-particle runs of the paper's rotor in oblique
//     flow have rolling moments 15-50 times what any swirl of the model gives (the skewed
//     wake's lateral asymmetry, which the time-averaged model has no term for), so this
//     mode finds no factor in (0, 10) for them; it is for references whose asymmetry is
//     swirl (tested on a synthetic one).
// Over a grid of tilt-transition states this gives the table of interference.h.
//
// Reference file (YAML), every key required:
//   slipstream_reference:
//     rotor: paper_rotor                 # what it was computed for
//     source: "evtol_vpm ... (command, date)"
//     radius_m: 1.5
//     wing:                              # the straight wing the points stand for, hub axes
//       chord_m: 1.0
//       chord_hub: [1, 0, 0]             # unit: leading edge -> trailing edge
//       lift_hub: [0, 0, -1]             # unit: the lifting side's normal
//     cases:                             # a full grid over tilt_deg x mu x alpha_s_deg
//       - tilt_deg: 30
//         mu: 0.19
//         alpha_s_deg: -15
//         vel_air_hub_mps: [u, v, w]     # free air relative to the hub, hub axes
//         induced_mps: 9.5               # mean induced velocity at the disc (v_i)
//         torque_nm: 1800                # shaft torque (sets the swirl)
//         density_kgpm3: 1.225
//         points_hub_m: [[x, y, z], ...]        # the control points, ordered along the span
//         velocity_hub_mps: [[u, v, w], ...]    # the reference's induced velocity at each
//
// Strip lift per point: l = rho/2 |U|^2 c dy 2 pi sin(alpha), U = free air + induced
// velocity in the chord-lift plane, alpha = atan2(U . lift, U . chord), dy the point's
// share of the span (half the distance to each neighbour).

#include <string>
#include <vector>

#include "sim_core/interference/interference.h"

namespace evtol {

struct SlipstreamReferenceCase {
  double tilt_rad = 0.0, mu = 0.0, alpha_s_rad = 0.0;
  Vec3 vel_air_hub_mps = Vec3::Zero();
  double induced_mps = 0.0, torque_nm = 0.0, density_kgpm3 = 1.225;
  std::vector<Vec3> points_hub_m, velocity_hub_mps;
};

struct SlipstreamReference {
  std::string rotor, source;
  double radius_m = 0.0;
  double chord_m = 0.0;
  Vec3 chord_hub = Vec3::UnitX(), lift_hub = -Vec3::UnitZ();
  std::vector<SlipstreamReferenceCase> cases;
};

SlipstreamReference load_slipstream_reference(const std::string& path);

struct StripLoads {
  double lift_n = 0.0;
  double roll_nm = 0.0;  // sum of l (p - hub) . lateral, lateral = chord x lift (the span direction)
};

// Strip lift of the reference wing under the given induced velocities.
StripLoads strip_loads(const SlipstreamReference& ref, const SlipstreamReferenceCase& c,
                       const std::vector<Vec3>& induced_hub_mps);

enum class FitTargets { kLift, kLiftAndRoll };

struct CorrectionFit {
  bool converged = false;
  int iterations = 0;
  double k_axial = 1.0, k_tangential = 1.0;
  StripLoads reference, plain, fitted;  // the reference's, the plain model's, the fitted model's
};

// Fits one case: Newton on the lift (kLift: k_axial = k_tangential), or Gauss-Newton on
// the two strip loads (kLiftAndRoll).
CorrectionFit fit_correction_case(const SlipstreamModel& model, const SlipstreamReference& ref,
                                  const SlipstreamReferenceCase& c, FitTargets targets = FitTargets::kLift);

// Fits every case and arranges them as the table of interference.h; throws
// std::runtime_error naming the case when the cases are not a full grid or a fit fails.
SlipstreamCorrection fit_correction_table(const SlipstreamModel& model, const SlipstreamReference& ref,
                                          std::vector<CorrectionFit>* fits = nullptr,
                                          FitTargets targets = FitTargets::kLift);

// Writes a table in the format load_slipstream_correction() reads.
void write_slipstream_correction(const SlipstreamCorrection& table, const std::string& rotor,
                                 const std::string& source, const std::string& path);

}  // namespace evtol
