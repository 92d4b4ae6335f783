#ifndef EVTOL_CYCLONE_CLIMB_LAW_H
#define EVTOL_CYCLONE_CLIMB_LAW_H
/* The control law of tests/tools/evtol_echo_controller.cpp, written again in C for the
 * Cyclone DDS peer (it shares no code with ours): every rotor at one speed and one
 * collective,
 *   collective = base + clamp(kp (target - h) - kd climb_rate, -0.05, 0.05)  [rad]
 *   kp = 0.02 rad/m, kd = 0.03 rad/(m/s)
 * with h the pressure altitude above the reference (the first sample that carries a
 * barometer reading, SENSOR_BARO in new_mask) and the climb rate the GNSS velocity's down
 * component negated. Without a target (NAN), or before the reference, collective = base.
 *
 * The operations and their order are the echo controller's, so that the same samples give
 * the same bits (the test compares the two controllers' flights byte for byte). Neither may
 * fuse a multiply and an add (one rounding instead of two): here -ffp-contract=off forbids
 * it; ours is built for baseline x86-64, which has no FMA instruction. A build of ours for a
 * CPU with FMA (-march=native) may contract and differ in the last bits.
 *
 * Reads: a SensorSample's new_mask, pressure_altitude_m, gnss_vel_ned_mps.z.
 * State: the altitude reference (climb_law_state), cleared by climb_law_restart when the
 * sim restarts its frames. */

#include <stdbool.h>
#include <stdint.h>

typedef struct climb_law_params {
  double rotor_speed_radps;   /* every rotor, --rotor-speed (default 100) */
  double collective_deg;      /* the base collective, --collective-deg (default 0) */
  double climb_to_m;          /* the height to hold above the reference; NAN: none */
} climb_law_params;

typedef struct climb_law_state {
  bool have_ref;
  double h_ref_m;             /* pressure altitude of the reference sample */
} climb_law_state;

/* The collective [rad] for one sample; the first barometer sample sets the reference. */
double climb_law_collective(const climb_law_params* p, climb_law_state* s, uint32_t new_mask,
                            double pressure_altitude_m, double gnss_vel_down_mps);

/* The sim restarted its frames: the next barometer sample is the new reference. */
void climb_law_restart(climb_law_state* s);

#endif
