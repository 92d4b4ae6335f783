#pragma once
// Lifting-surface YAML -> LiftingSurfaceParams (components/vortex_lattice.h). A file
// holds `surfaces:`, a list of (all keys required; angles in degrees where the key
// says _deg):
//
//   - name: wing
//     airfoil: naca64a223             # section table for the strip correction
//     airfoil_dir: ../airfoils        # relative to this file
//     span_m: 8.0                     # tip to tip if symmetric, root to tip otherwise
//     root_chord_m: 1.36
//     planform: trapezoidal           # or elliptic (chord c_r sqrt(1 - eta^2), taper unused)
//     taper: 0.57                     # tip chord / root chord
//     sweep_quarter_chord_deg: -4.0   # positive swept back
//     dihedral_deg: 0.0               # positive tips up
//     incidence_deg: 8.0              # root, leading edge up
//     tip_twist_deg: 0.0              # added linearly toward the tip
//     root_quarter_chord_body_m: [0.35, 0.0, -0.9]
//     symmetric: true                 # mirrored left half
//     panels: {spanwise_per_side: 20, chordwise: 2}
//     controls:                       # [] for none; the last chordwise row
//       - {name: aileron_right, span_fraction: [0.6, 0.9], chord_fraction: 0.3, side: right}
//
// All controls of one surface share one chord fraction (they are the last row).
// Errors name file, key path and expectation; unknown keys are errors.

#include <string>
#include <vector>

#include "sim_core/components/vortex_lattice.h"
#include "common/config_node.h"

namespace evtol {

LiftingSurfaceParams read_lifting_surface(const ConfigNode& node, const std::string& base_dir);
// A wing file may also list wind-tunnel propellers under `propellers:`
// (interference/propeller_wing.h); only stand-alone wing analysis reads them
// (allow_propellers), an aircraft refuses such a file.
std::vector<LiftingSurfaceParams> load_lifting_surfaces_file(const std::string& path, bool allow_propellers = false);

}  // namespace evtol
