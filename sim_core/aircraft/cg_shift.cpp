#include "sim_core/aircraft/cg_shift.h"

namespace evtol {

void shift_centre_of_gravity(AircraftParams& p, const Vec3& shift_body_m) {
  for (RotorMount& r : p.rotors) {
    r.rotor.hub_pos_body_m -= shift_body_m;
    r.joint.pivot_body_m -= shift_body_m;
    r.joint.hub_pos_body_m_at_zero -= shift_body_m;
  }
  for (LiftingSurfaceParams& s : p.surfaces) s.root_quarter_chord_body_m -= shift_body_m;
  for (FuselageParams& f : p.fuselages) f.reference_point_body_m -= shift_body_m;
  for (GroundContactParams& c : p.gear.contacts) c.pos_body_m -= shift_body_m;
}

}  // namespace evtol
