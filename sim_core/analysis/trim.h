#pragma once
// Steady level-flight trim of an Aircraft (longitudinal, symmetric): at a given
// true airspeed (NED velocity V north, no wind), tilt angle (all joints, from the
// caller's tilt schedule) and rotor speed, find
//   pitch attitude theta, common collective, and a pitch control p
// such that the time-averaged body accelerations du/dt, dw/dt, dq/dt vanish.
// The pitch control acts through both pitch effectors of a vectored-thrust eVTOL:
// differential collective (+p cos(tilt) on rotors ahead of the CG, -p cos(tilt)
// behind: it fades out as the thrust turns forward, so fixed-wing flight is trimmed
// on the tail alone, as the flight-control stub flies it) and symmetric
// ruddervator/elevator deflection (-p, trailing edge up for nose up) on every
// control surface whose name contains "ruddervator" or "elevator".
// Rotor inflow states are at their steady values for the trim flow
// (components/rotor_steady.h), and the accelerations are averaged over one blade
// passage of azimuth. Newton's method with a finite-difference Jacobian, started from
// the request's collective guess and, if that does not converge, from a ladder of
// others (5-40 deg); a trim that does not converge is reported with its residual,
// never returned as found.

#include "sim_core/aircraft/aircraft.h"

namespace evtol {

struct TrimRequest {
  double airspeed_mps = 0.0;
  double altitude_m = 0.0;
  double tilt_rad = 0.0;
  double rotor_speed_radps = 0.0;
  // Initial guesses.
  double collective_guess_rad = 0.17;
  double pitch_guess_rad = 0.0;
};

struct TrimResult {
  bool converged = false;
  int iterations = 0;
  double residual_mps2 = 0.0;  // max |du/dt|, |dw/dt|, |dq/dt| * 1 m
  double pitch_rad = 0.0, collective_rad = 0.0, pitch_control_rad = 0.0;
  double elevator_rad = 0.0;   // = -pitch_control on the tail surfaces
  AircraftControls controls;
  StateVector state;           // the trimmed state
  AircraftLoads loads;         // azimuth-averaged
};

TrimResult trim_level_flight(const Aircraft& aircraft, const TrimRequest& request);

}  // namespace evtol
