#include "climb_law.h"

#include <math.h>

/* SensorSample.new_mask's barometer bit (idl/sensor_sample.idl, SENSOR_BARO). */
#define CLIMB_LAW_SENSOR_BARO 4u

/* pi / 180 as ours computes it (sim_core/math/units.h: std::numbers::pi / 180.0). */
static const double kRadPerDeg = 3.14159265358979323846 / 180.0;
static const double kKp_rad_per_m = 0.02;
static const double kKd_rad_per_mps = 0.03;
static const double kTrimLimit_rad = 0.05;

static double clamp(double v, double lo, double hi) {
  /* std::clamp's definition (C++ [alg.clamp]): a NaN passes through, as there. */
  return v < lo ? lo : (hi < v ? hi : v);
}

double climb_law_collective(const climb_law_params* p, climb_law_state* s, uint32_t new_mask,
                            double pressure_altitude_m, double gnss_vel_down_mps) {
  if (!s->have_ref && (new_mask & CLIMB_LAW_SENSOR_BARO)) {
    s->h_ref_m = pressure_altitude_m;
    s->have_ref = true;
  }
  double coll = p->collective_deg * kRadPerDeg;
  if (!isnan(p->climb_to_m) && s->have_ref) {
    const double h = pressure_altitude_m - s->h_ref_m;
    const double climb = -gnss_vel_down_mps;
    coll += clamp(kKp_rad_per_m * (p->climb_to_m - h) - kKd_rad_per_mps * climb, -kTrimLimit_rad, kTrimLimit_rad);
  }
  return coll;
}

void climb_law_restart(climb_law_state* s) {
  s->have_ref = false;
  s->h_ref_m = 0.0;
}
