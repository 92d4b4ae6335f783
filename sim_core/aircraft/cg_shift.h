#pragma once
// Moving the centre of gravity of an assembled aircraft's parameters (a campaign's
// mass-and-balance dispersion). The body frame's origin is the CG (DESIGN.md), so a CG
// shift d (body axes, m; + forward, right, down) moves every component's position by -d:
// rotor hubs, tilt pivots, lifting-surface roots, the fuselage's reference point and the
// gear's contacts. Loads about the new CG are then M' = M - d x F for the same state.
//
// The inertia is left as the file gives it: the parallel-axis change m |d|^2 is about
// 5 kg m^2 for 5 cm on the paper's 2000 kg aircraft, 0.1 % of Ixx (4100 kg m^2); a campaign
// that wants it disperses aircraft.inertia_kgm2 by its own key.

#include "sim_core/aircraft/aircraft.h"

namespace evtol {

void shift_centre_of_gravity(AircraftParams& p, const Vec3& shift_body_m);

}  // namespace evtol
