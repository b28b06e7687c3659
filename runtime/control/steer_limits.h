/* steer_limits.h: a run against the model's steering limits (wheel_model.h:
 * steer_limit, the largest |sigma| of each steering coordinate, and
 * castor_range, each castor's [lo, hi] of beta), checked before anything
 * is written. A plan is sampled over its duration; the start state is
 * checked as it stands. Each returns 0 (always, for a model without
 * limits), or -1 with one line in err naming the coordinate, the angle it
 * would need and the time. */
#ifndef WS_STEER_LIMITS_H
#define WS_STEER_LIMITS_H

#include <stddef.h>

#include "plan.h"
#include "plan_posture.h"
#include "wheel_model.h"

/* Samples of a plan's duration: the steering changes smoothly along the
 * path, and 2048 samples of a few seconds' plan find its peak to well
 * under a milliradian. */
#define WS_LIMIT_SAMPLES 2048

/* The flat plan of class (1,1): its one steering coordinate. */
int ws_limits_flat(const ws_model *m, const ws_plan *pl, char *err, size_t errlen);
/* The posture plan: every steering coordinate. */
int ws_limits_posture(const ws_model *m, const ws_posture_plan *pl, char *err, size_t errlen);
/* x0[nq + nnu]: the steering coordinates and the castors at t = 0. */
int ws_limits_start(const ws_model *m, const double x0[], char *err, size_t errlen);

#endif
