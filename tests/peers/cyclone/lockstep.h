#ifndef EVTOL_CYCLONE_LOCKSTEP_H
#define EVTOL_CYCLONE_LOCKSTEP_H
/* The controller's side of lockstep as idl/README.md ("Lockstep") states it, for the
 * Cyclone peer: a lockstep sim republishes the sample it waits on until a command answers
 * it, and a sim reset starts its frames again from 0. So, for each sample taken:
 *   the frame last answered        -> the same answer again, no new control cycle
 *   a lower frame                  -> the sim was reset: start over, then one control cycle
 *   a higher frame (or the first)  -> one control cycle, whose answer is kept
 * Single-threaded use: the peer takes and answers samples on one thread. */

#include <stdbool.h>
#include <stdint.h>

typedef enum lockstep_action {
  LOCKSTEP_REPEAT,   /* send the kept answer again */
  LOCKSTEP_RESTART,  /* the sim was reset: restart the controller, then run a cycle */
  LOCKSTEP_CYCLE     /* run a cycle */
} lockstep_action;

typedef struct lockstep_responder {
  bool have;          /* an answer is kept */
  uint64_t frame;     /* the frame it answers */
} lockstep_responder;

static inline lockstep_action lockstep_classify(const lockstep_responder* r, uint64_t frame) {
  if (r->have && frame == r->frame) return LOCKSTEP_REPEAT;
  if (r->have && frame < r->frame) return LOCKSTEP_RESTART;
  return LOCKSTEP_CYCLE;
}

/* After a cycle's answer is kept for `frame`. */
static inline void lockstep_answered(lockstep_responder* r, uint64_t frame) {
  r->have = true;
  r->frame = frame;
}

#endif
