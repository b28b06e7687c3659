/* plan_posture.h: rest-to-rest posture plan for robots whose posture can
 * follow x, y and theta independently: Campion's classes (3,0), (2,1) and
 * (1,2), where delta_m + delta_s = 3.
 *
 * All three coordinates share one quintic timing law,
 *   pose(t) = from + s(t) (to - from),  s = 10u^3 - 15u^4 + 6u^5, u = t/tf,
 * the heading turning the short way. Speeds and accelerations start and end
 * at zero, and the body twist is s'(t) w(s), w(s) = (R(theta(s))^T dp, dtheta):
 * its direction w depends on s alone and is defined at rest too, which is
 * what gives the steering at the plan's ends.
 *
 * Steering (delta_s > 0): each steering coordinate follows from w(s) by
 * turning its steerable wheels' rolling direction along their centre's
 * velocity (perpendicular to the line to the instantaneous centre of
 * rotation): steer.h solves that for sigma. The model's velocities nu =
 * [eta; zeta] follow from the twist through body_twist (eta) and from the
 * steering rates (zeta = dsigma/dt).
 *
 * ws_posture_plan_init refuses a plan that passes through a steering
 * singularity: a steerable wheel's centre (nearly) at rest while the
 * platform moves (the ICR on the wheel, where its direction is undefined),
 * steering that has no solution or jumps, or a twist the model's velocity
 * rows cannot express (say a velocity scaled by 1/cos(sigma) at sigma = pi/2). */
#ifndef WS_PLAN_POSTURE_H
#define WS_PLAN_POSTURE_H

#include "steer.h"
#include "wheel_model.h"

/* The largest model the plan handles: fixed-size arrays, no allocation. */
#define WS_POSTURE_MAX_NU 8
#define WS_POSTURE_MAX_Q 32
#define WS_POSTURE_MAX_WHEEL 12
/* Grid along s on which the plan is checked and steering is warm-started. */
#define WS_POSTURE_NGRID 512

typedef struct ws_posture_plan {
    const ws_model *m;
    const double *p;        /* nparam: the planner's (the controller's) parameters */
    double from[3], delta[3]; /* start posture and displacement (heading: the short way) */
    double tf;
    ws_steer steer;         /* the steering solver at p (nsteer > 0) */
    int singular_wheel;     /* after a refused init: the wheel concerned, or -1 */
    double sigma_grid[(WS_POSTURE_NGRID + 1) * WS_POSTURE_MAX_NU]; /* sigma at s = j/NGRID */
} ws_posture_plan;

/* The reference at one instant. */
typedef struct ws_posture_ref {
    double pose[3];         /* x, y, theta */
    double rate[3];         /* xdot, ydot, thetadot (world) */
    double twist[3];        /* body twist (v_x, v_y, omega) at the reference heading */
    double sigma[WS_POSTURE_MAX_NU]; /* nsteer: steering coordinates */
    double nu[WS_POSTURE_MAX_NU];    /* nnu: [eta; zeta] */
    double nudot[WS_POSTURE_MAX_NU]; /* nnu */
} ws_posture_ref;

/* Whether the posture plan serves model m: 1 or 0, with *why (when not
 * NULL) set to a static sentence saying what it lacks. */
int ws_posture_plan_supports(const ws_model *m, const char **why);

/* Plan from `from` to `to` (x, y, theta) in tf > 0 for model m at
 * parameters p, the steering starting from sigma0[nsteer] (NULL: from 0)
 * and continuing continuously. Returns 0; GSL_EINVAL for an unsupported
 * model or bad numbers; GSL_ESING for a plan through a steering
 * singularity, with *why (when not NULL) a static sentence, *where the
 * time it happens and plan->singular_wheel the model's index of the wheel
 * concerned (-1: none in particular). The pointers m and p are kept. */
int ws_posture_plan_init(ws_posture_plan *plan, const ws_model *m, const double p[],
                         const double from[3], const double to[3], double tf,
                         const double sigma0[], const char **why, double *where);

/* The reference at time t (t > tf holds the goal at rest). Returns 0, or
 * GSL_ESING where the steering solve fails (never inside a plan that init
 * accepted, to within its grid). */
int ws_posture_plan_eval(const ws_posture_plan *plan, double t, ws_posture_ref *ref);

/* The reference posture at t, as the simulator's reference callback; ctx is
 * a ws_posture_plan. */
void ws_posture_plan_reference(void *ctx, double t, double pose[3]);

/* The body twist direction w(0) at the plan's start (per unit ds/dt):
 * what castors should trail and steering should point along at rest. */
void ws_posture_plan_start_direction(const ws_posture_plan *plan, double w[3]);

/* eta[delta_m] with body_twist(q, [eta; 0]) = twist, least squares, at
 * the steering coordinates of q. Returns 0; GSL_EDOM when the rows cannot
 * express the twist (eta is then the least-squares fit); GSL_ESING when the
 * model's velocity rows are singular there (eta unspecified). */
int ws_posture_eta(const ws_model *m, const double p[], const double q[], const double twist[3],
                   double eta[]);

#endif
