#pragma once
// Which rotor wakes act on what (paper 4): the upstream rotors' slipstreams
// (slipstream.h) are superposed at the control points of downstream lifting-surface
// panels and at the blade elements of downstream rotors; downstream bodies do not act
// back (paper 4, ref. 24). Which wake reaches which point is decided by geometry each
// evaluation (a point upstream of a disc or outside a wake's reach gets nothing), so any
// layout works. Each interference class can be switched off (paper Fig. 22 compares
// them one by one).
//
// Config (`interference:` in the aircraft file, every key required):
//   interference:
//     propeller_wing: true          # rotors on the lifting surfaces not listed as tails
//     propeller_tail: true          # rotors on the surfaces listed in tail_surfaces
//     propeller_propeller: true     # rotors on other rotors' blade elements
//     field_update: frame           # wakes refreshed per 20 ms frame, or step (per RK4 step)
//     tail_surfaces: [vtail]        # lifting-surface names
//     slipstream: {contraction_length_over_r: 2.0, peak_offset_over_r0: 0.5,
//                  initial_spread_over_r0: 0.5, tangential_spread_ratio: 1.0,
//                  spread_rate: 0.2241, swirl_width_over_rs: 0.6, profile_drag_coefficient: 0.01,
//                  coflow_spread: velocity_ratio}   # or none (slipstream.h)
//     correction: none              # or a VPM correction table (paper 4.4) and what holds
//                                   # outside its grid:
//       {file: TABLE.yaml, outside: hold}      # the factors at the grid's ends, or
//       {file: TABLE.yaml, outside: {fade_mu: 0.05, fade_alpha_s_deg: 15}}
//                                   # blended linearly back to 1 (the plain model) over
//                                   # these distances beyond the grid in mu and alpha_s
//                                   # (tilt is held: a table may have one tilt entry)

#include <string>
#include <vector>

#include "sim_core/interference/slipstream.h"

namespace evtol {

// VPM-fitted correction factors of the slipstream (paper 4.4) over the tilt-transition
// state: tilt angle, advance ratio mu (edgewise speed / tip speed) and shaft angle of
// attack alpha_s (negative when the disc is tilted forward into the flow, as in the
// paper's alpha_s = -15 deg case). Trilinear, held at the ends of the grid.
//   File format (YAML):
//     slipstream_correction:
//       rotor: paper_rotor          # what it was computed for
//       source: "..."               # how (tool, command, date)
//       tilt_deg: [...]             # strictly increasing, >= 1 entry each
//       mu: [...]
//       alpha_s_deg: [...]
//       axial: [...]                # tilt-major, then mu, then alpha_s
//       tangential: [...]
struct SlipstreamCorrection {
  std::vector<double> tilt_rad, mu, alpha_s_rad;
  std::vector<double> axial, tangential;
  // Outside the grid: held (fade false) or blended to 1 over these margins (> 0).
  bool fade = false;
  double fade_mu = 0.0, fade_alpha_s_rad = 0.0;
  void lookup(double tilt_rad_v, double mu_v, double alpha_s_rad_v, double& k_axial, double& k_tangential) const;
};

SlipstreamCorrection load_slipstream_correction(const std::string& path);

struct InterferenceParams {
  bool propeller_wing = false, propeller_tail = false, propeller_propeller = false;
  // How often the simulation refreshes the wake field it holds (config key
  // field_update): every RK4 step, or once per frame at its first step (the field of
  // the frame's start held over its steps; a 20 ms hold is shorter than the time the
  // slipstream takes from the disc to the wing, which the quasi-steady model leaves
  // out altogether; tests/validation/interference_aircraft_test.cpp bounds its
  // effect on the paper 5.3 pulse). Analysis (trim, modes) is unaffected: it
  // evaluates the wakes of each state.
  enum class FieldUpdate { kStep, kFrame } field_update = FieldUpdate::kStep;
  std::vector<std::string> tail_surfaces;
  SlipstreamParams slipstream;
  bool has_correction = false;
  SlipstreamCorrection correction;
  bool any() const { return propeller_wing || propeller_tail || propeller_propeller; }
};

// Shaft angle of attack and edgewise advance ratio of a rotor (the correction table's
// coordinates): air velocity relative to the hub, disc normal (+z_hub, the direction
// the rotor pushes air), tip speed.
void rotor_flow_angles(const Vec3& vel_air_hub, const Vec3& normal, double tip_speed_mps, double& mu,
                       double& alpha_s_rad);

}  // namespace evtol
