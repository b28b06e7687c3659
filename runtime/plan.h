/* plan.h: rest-to-rest point-to-point plan on the flat outputs (x, y).
 *
 * Geometric path: De Luca, Oriolo, Vendittelli (2001), the cubic
 *   p(s) = s^3 p_f - (s-1)^3 p_i + a s^2 (s-1) + b s (s-1)^2,
 *   a = k f(theta_f) - 3 p_f,  b = k f(theta_i) + 3 p_i,
 * where f(theta) = Rot(theta) f is the robot's forward axis in the world.
 * Timing law: s(t) = 10u^3 - 15u^4 + 6u^5, u = t/tf, so that the speeds and
 * accelerations start and end at zero. For t > tf the plan holds the goal.
 *
 * The plan applies to mobility-2 models with two inputs whose velocities
 * are, in either order, a forward speed along a unit body translation f
 * (a row (f_x, f_y, 0), |f| = 1) and the yaw rate (a row (0, 0, 1)), and
 * whose reference point, the body origin, does not move when the robot only
 * turns: the origin is then a flat output (it lies on the axle line of a
 * differential drive). ws_plan_find_axes finds these in the model descriptor. */
#ifndef WS_PLAN_H
#define WS_PLAN_H

#include "wheel_model.h"

/* Heading samples along s used to keep theta_ref continuous (see plan.c). */
#define WS_PLAN_NHEAD 1024

/* Where the planner's (v, omega) sit in a model's nu. */
typedef struct ws_plan_axes {
    double f[2];           /* forward axis in the body frame */
    int iv, iw;            /* indices in nu of the forward speed and the yaw rate */
} ws_plan_axes;

typedef struct ws_plan {
    ws_plan_axes ax;
    double p_i[2], p_f[2]; /* start and goal positions */
    double a[2], b[2];     /* cubic coefficients alpha, beta */
    double tf;             /* plan duration */
    double head[WS_PLAN_NHEAD + 1]; /* continuous heading at s = j / NHEAD */
} ws_plan;

/* Reference at one instant: pose and the planner's (v_r, omega_r) with its
 * rate (see ws_plan_find_axes for where they sit in the model's nu). */
typedef struct ws_ref {
    double x, y, theta;
    double nu[2];
    double nudot[2];
} ws_ref;

/* The axes of a model the planner supports. With p (the model's
 * parameters) it also checks, through the model's null space at q = 0, that
 * turning in place leaves the origin at rest. Returns 0, or GSL_EINVAL with
 * *why (when why is not NULL) set to a static sentence saying what the
 * model lacks. */
int ws_plan_find_axes(const ws_model *m, const double p[], ws_plan_axes *ax, const char **why);

/* Build the plan from pose `from` to pose `to` (x, y, theta) in time tf > 0
 * with path gain k > 0. Returns 0; GSL_EINVAL for an unsupported model or a
 * non-positive/non-finite tf or k; GSL_ESING when the path's tangent
 * vanishes somewhere (a cusp: the heading is undefined; change k).
 * On failure *plan is unspecified. */
int ws_plan_init(ws_plan *plan, const ws_model *m, const double from[3],
                 const double to[3], double tf, double k);

/* The reference at time t (any t >= 0; t > tf holds the goal at rest). */
void ws_plan_eval(const ws_plan *plan, double t, ws_ref *ref);

/* Wrap an angle into (-pi, pi]. */
double ws_wrap_angle(double a);

#endif
