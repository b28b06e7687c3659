/* plan.h: rest-to-rest point-to-point plan on the flat outputs (x, y).
 *
 * Geometric path: De Luca, Oriolo, Vendittelli (2001), the cubic
 *   p(s) = s^3 p_f - (s-1)^3 p_i + a s^2 (s-1) + b s (s-1)^2,
 *   a = k f(theta_f) - 3 p_f,  b = k f(theta_i) + 3 p_i,
 * where f(theta) = Rot(theta) f is the robot's forward axis in the world.
 * Timing law: s(t) = 10u^3 - 15u^4 + 6u^5, u = t/tf, so that the speeds and
 * accelerations start and end at zero. For t > tf the plan holds the goal.
 *
 * The plan applies to robots of Campion's class (2,0), whose fixed wheels
 * share one axle line. Their flat output is the point c of that line nearest
 * the body origin (a unicycle point: it moves only along the forward axis f,
 * perpendicular to the axle); the cubic plans c, and the origin's posture
 * follows exactly, origin = c_world - Rot(theta) c. The planner's velocities
 * are the unicycle's (v, omega) at c; nu = G (v, omega) maps them to the
 * model's velocities. ws_plan_find_axes finds f, c and G from the model's
 * wheel geometry and velocity rows. */
#ifndef WS_PLAN_H
#define WS_PLAN_H

#include "wheel_model.h"

/* Heading samples along s used to keep theta_ref continuous (see plan.c). */
#define WS_PLAN_NHEAD 1024

/* The flat output of a (2,0) robot and its velocities, in the body frame. */
typedef struct ws_plan_axes {
    double f[2];           /* forward axis: unit, perpendicular to the axle line */
    double c[2];           /* flat point: the axle line's point nearest the origin */
    double G[4];           /* 2 x 2: nu = G (v, omega), v the speed of c along f */
} ws_plan_axes;

typedef struct ws_plan {
    ws_plan_axes ax;
    double p_i[2], p_f[2]; /* start and goal positions */
    double a[2], b[2];     /* cubic coefficients alpha, beta */
    double tf;             /* plan duration */
    double head[WS_PLAN_NHEAD + 1]; /* continuous heading at s = j / NHEAD */
} ws_plan;

/* Reference at one instant: the origin's posture, the flat point, and the
 * unicycle velocities (v_r, omega_r) of the flat point with their rates. */
typedef struct ws_ref {
    double x, y, theta;    /* the body origin's posture */
    double cx, cy;         /* the flat point in the world */
    double nu[2];          /* (v, omega); G nu is the model's nu */
    double nudot[2];
} ws_ref;

/* The axes of a model the planner supports, at the model's parameters p
 * (the wheel positions depend on them). The forward axis' sign follows the
 * velocity row most aligned with it, so that v > 0 drives the way the model
 * file calls forward. Returns 0, or GSL_EINVAL with *why (when why is not
 * NULL) set to a static sentence saying what the model lacks. */
int ws_plan_find_axes(const ws_model *m, const double p[], ws_plan_axes *ax, const char **why);

/* Build the plan for model m at parameters p from the origin's posture
 * `from` to `to` (x, y, theta) in time tf > 0 with path gain k > 0. Returns 0; GSL_EINVAL for an unsupported model or a
 * non-positive/non-finite tf or k; GSL_ESING when the path's tangent
 * vanishes somewhere (a cusp: the heading is undefined; change k).
 * On failure *plan is unspecified. */
int ws_plan_init(ws_plan *plan, const ws_model *m, const double p[], const double from[3],
                 const double to[3], double tf, double k);

/* The reference at time t (any t >= 0; t > tf holds the goal at rest). */
void ws_plan_eval(const ws_plan *plan, double t, ws_ref *ref);

/* The origin's reference posture at t, as the simulator's reference
 * callback; ctx is a ws_plan. */
void ws_plan_reference(void *ctx, double t, double pose[3]);

/* Wrap an angle into (-pi, pi]. */
double ws_wrap_angle(double a);

#endif
