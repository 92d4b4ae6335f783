#pragma once
// Propellers in front of a stand-alone lifting surface (a wind-tunnel model such as
// PROWIM): a wing file may list them under `propellers:`, and `evtol_analyze wing
// --propeller on` (and the PROWIM validation) put their slipstreams (slipstream.h) at
// the lattice's control points. An aircraft file's rotors are components instead; an
// aircraft refuses a wing file with propellers (lifting_surface_config.h).
//
//   propellers:
//     advance_ratio: 0.85                  # J = V / (n D), the same for every unit
//     slipstream: {...}                    # the keys of interference.slipstream
//     units:
//       - {rotor: ../rotors/prowim_propeller.yaml, hub_position_body_m: [0.2618, 0.3, 0], direction: ccw}
//
// Each unit's orientation is its rotor file's hub orientation; `direction` overrides the
// rotor file's. The rotor's steady state comes from components/rotor_steady.h in the free
// stream (the wing does not act back upstream, paper 4).

#include <optional>
#include <string>
#include <vector>

#include "sim_core/components/rotor.h"
#include "sim_core/components/vortex_lattice.h"
#include "common/config_node.h"
#include "sim_core/interference/slipstream.h"

namespace evtol {

struct WingPropellers {
  double advance_ratio = 0.0;
  SlipstreamParams slipstream;
  std::vector<RotorParams> units;  // hub_pos_body_m / q_body_hub place each one
};

WingPropellers read_wing_propellers(const ConfigNode& node, const std::string& base_dir);
// The `propellers:` of a wing file; std::nullopt when it has none.
std::optional<WingPropellers> load_wing_propellers(const std::string& wing_file);
SlipstreamParams read_slipstream_params(const ConfigNode& node);

struct PropellerWingField {
  std::vector<Vec3> velocity_body_mps;  // at each lattice panel's control point
  double thrust_coefficient = 0.0;      // of the first unit, T / (rho n^2 D^4)
};

// The units' slipstream velocities at the lattice's control points for the air velocity
// relative to the wing `vel_air_body_mps` (rotor speed from the advance ratio). Throws
// std::runtime_error if a unit's steady state does not converge.
PropellerWingField propeller_wing_field(const VortexLattice& lattice, const WingPropellers& props,
                                        const Vec3& vel_air_body_mps, double density_kgpm3,
                                        double speed_of_sound_mps);

}  // namespace evtol
