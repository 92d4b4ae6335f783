/* The Cyclone peer's own pieces without DDS: the lockstep rule (lockstep.h) on the cases
 * idl/README.md's "Lockstep" names, and the law's reference (climb_law.h): set by the first
 * barometer sample, cleared by a restart. Exit 0 when every check holds; each failure is
 * printed with its line. */

#include <math.h>
#include <stdio.h>

#include "climb_law.h"
#include "lockstep.h"

static int failures = 0;

#define CHECK(cond)                                                  \
  do {                                                               \
    if (!(cond)) {                                                   \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                    \
    }                                                                \
  } while (0)

static void lockstep_rule(void) {
  lockstep_responder r = {0};
  CHECK(lockstep_classify(&r, 0) == LOCKSTEP_CYCLE);   /* the first sample */
  lockstep_answered(&r, 0);
  CHECK(lockstep_classify(&r, 0) == LOCKSTEP_REPEAT);  /* republished while the sim waits */
  CHECK(lockstep_classify(&r, 1) == LOCKSTEP_CYCLE);   /* the next frame */
  lockstep_answered(&r, 1);
  CHECK(lockstep_classify(&r, 5) == LOCKSTEP_CYCLE);   /* frames skipped (a timeout policy) */
  lockstep_answered(&r, 5);
  CHECK(lockstep_classify(&r, 0) == LOCKSTEP_RESTART); /* a sim reset */
}

static void law_reference(void) {
  const climb_law_params p = {.rotor_speed_radps = 100.0, .collective_deg = 9.7, .climb_to_m = 10.0};
  const double base = 9.7 * (3.14159265358979323846 / 180.0);
  climb_law_state s = {0};
  /* No barometer reading yet: the base collective. */
  CHECK(climb_law_collective(&p, &s, 1u, 500.0, 0.0) == base);
  /* The first barometer sample is the reference: h = 0, 10 m to go, clamped to +0.05 rad. */
  CHECK(climb_law_collective(&p, &s, 4u, 521.0, 0.0) == base + 0.05);
  CHECK(s.have_ref && s.h_ref_m == 521.0);
  /* 9 m up, climbing at 1 m/s: 0.02 * 1 - 0.03 * 1 = -0.01 rad (down is positive in NED). */
  CHECK(fabs(climb_law_collective(&p, &s, 4u, 530.0, -1.0) - (base - 0.01)) < 1e-15);
  /* A restart: the next barometer sample is the new reference. */
  climb_law_restart(&s);
  CHECK(!s.have_ref);
  (void)climb_law_collective(&p, &s, 4u, 600.0, 0.0);
  CHECK(s.h_ref_m == 600.0);
  /* No target: the base collective whatever the altitude. */
  const climb_law_params free_p = {.rotor_speed_radps = 100.0, .collective_deg = 9.7, .climb_to_m = NAN};
  CHECK(climb_law_collective(&free_p, &s, 4u, 0.0, 5.0) == base);
}

int main(void) {
  lockstep_rule();
  law_reference();
  if (failures) fprintf(stderr, "%d check(s) failed\n", failures);
  return failures ? 1 : 0;
}
