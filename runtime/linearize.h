/* linearize.h: the plant linearized about the reference trajectory.
 *
 * About a state x* and an input tau*, the plant's rhs is
 *   delta xdot = A delta x + B delta tau,  A = d rhs/dx, B = d rhs/dtau
 * (the generated rhs_jacobian). With a plan, x* is the reference: the
 * planned posture (x, y, theta) and velocities nu = G (v_r, omega_r) at t;
 * the plan has no castor or wheel angles (they follow from the history of
 * the motion), so those are the run's at t, which tracks the plan. tau* is
 * the feedforward torque that makes the plant follow the plan there: the
 * computed torque on the planned velocities, whose velocity-loop term
 * vanishes at nu = nu_r. Without a plan (open loop, a replay, a class the
 * planner does not plan for) x* and tau* are the run's own state and
 * applied torque. */
#ifndef WS_LINEARIZE_H
#define WS_LINEARIZE_H

#include "plan.h"
#include "wheel_model.h"

/* x_star[nq + nnu], tau_star[ntau], A[nx x nx] and B[nx x ntau] (row-major)
 * at time t for model m at parameters p, from the run's state x_run and
 * applied torque tau_run at t; plan may be NULL (see above). Returns 0;
 * GSL_EINVAL when the model has no rhs_jacobian or the plan does not fit the
 * model; the torque law's status when the feedforward fails; GSL_EBADFUNC
 * when a result is not finite. */
int ws_linearize(const ws_model *m, const double p[], const ws_plan *plan, double t,
                 const double x_run[], const double tau_run[],
                 double x_star[], double tau_star[], double A[], double B[]);

/* "about the reference ..." or "about the run ...": what x* and tau* are. */
const char *ws_linearize_about(const ws_plan *plan);

#endif
