/* linearize.h: the plant linearized about the reference trajectory.
 *
 * About a state x* and an input tau*, the plant's rhs is
 *   delta xdot = A delta x + B delta tau,  A = d rhs/dx, B = d rhs/dtau
 * (the generated rhs_jacobian). With a plan, x* is the reference: the
 * planned posture (x, y, theta), steering and velocities nu at t; a plan has
 * no castor or wheel angles (they follow from the history of the motion),
 * so those are the run's at t, which tracks the plan. tau* is the
 * feedforward torque that makes the plant follow the plan there: the
 * computed torque on the planned velocities, whose velocity-loop term
 * vanishes at nu = nu_r. Without a plan (open loop, a replay) x* and tau*
 * are the run's own state and applied torque.
 *
 * The plan enters through a reference-state callback, so that every planner
 * (control.h's and control_posture.h's feedforward) serves. */
#ifndef WS_LINEARIZE_H
#define WS_LINEARIZE_H

#include "wheel_model.h"

/* The reference at t: x_star[nq + nnu] holds the run's state on entry; the
 * callback overwrites what the plan gives (posture, steering, nu) and fills
 * tau_star[ntau] with the feedforward torque. Returns 0 or the torque law's
 * status. */
typedef int (*ws_reference_state_fn)(const void *ctx, double t, double x_star[], double tau_star[]);

/* x_star[nq + nnu], tau_star[ntau], A[nx x nx] and B[nx x ntau] (row-major)
 * at time t for model m at parameters p, from the run's state x_run and
 * applied torque tau_run at t; reference may be NULL (no plan: see above).
 * Returns 0; GSL_EINVAL when the model has no rhs_jacobian; the
 * reference's status when it fails; GSL_EBADFUNC when a result is not
 * finite. */
int ws_linearize(const ws_model *m, const double p[], ws_reference_state_fn reference,
                 const void *reference_ctx, double t, const double x_run[], const double tau_run[],
                 double x_star[], double tau_star[], double A[], double B[]);

/* "about the reference ..." or "about the run ...": what x* and tau* are. */
const char *ws_linearize_about(int has_reference);

#endif
