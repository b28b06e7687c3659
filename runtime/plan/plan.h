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
 * wheel geometry and velocity rows.
 *
 * Class (1,1) (a car: fixed wheels on one axle, one steering coordinate
 * sigma) has the same flat output and the same path. Its one velocity row
 * measures the flat point's motion, nu_0 = G[0] v + G[1] omega, and the
 * steering follows the path: with the path's geometric curvature kappa(s),
 * which stays finite at rest, the twist per unit speed is
 *   w(kappa) = (f + kappa (c_y, -c_x), kappa),
 * and sigma solves the steerable wheels' rows at w (steer.h), continued
 * along s from the straight-ahead steering nearest sigma = 0. Its rates
 * follow by the chain rule: zeta = sigma_kappa kappa_dot, zeta_dot =
 * sigma_kappa_kappa kappa_dot^2 + sigma_kappa kappa_ddot, with sigma_kappa
 * by the implicit-function theorem and sigma_kappa_kappa a central
 * difference of it (WS_PLAN_DKAPPA). The model's nu is [nu_0; zeta]. */
#ifndef WS_PLAN_H
#define WS_PLAN_H

#include "steer.h"
#include "wheel_model.h"

/* Heading samples along s used to keep theta_ref continuous (see plan.c). */
#define WS_PLAN_NHEAD 1024

/* The flat output of a (2,0) robot and its velocities, in the body frame. */
typedef struct ws_plan_axes {
    double f[2];           /* forward axis: unit, perpendicular to the axle line */
    double c[2];           /* flat point: the axle line's point nearest the origin */
    double G[4];           /* (2,0): 2 x 2, nu = G (v, omega), v the speed of c along f;
                            * (1,1): G[0], G[1] only, nu_0 = G[0] v + G[1] omega */
    int steered;           /* 1 for class (1,1): the steering follows the curvature */
    double ell;            /* (1,1): the farthest steerable wheel from c (m), the length
                            * that weighs omega against v in the singularity test */
} ws_plan_axes;

/* (1,1): a plan is refused where the velocity row, weighed in the metric
 * (v_x, v_y, ell omega), makes an angle with w(kappa) whose cosine is below
 * this: nu_0 then measures hardly any of the motion, and the model's H, which
 * grows as 1/cos^2 (tan^2 of the bicycle's steering angle), is singular in
 * the limit. For a bicycle the cosine is that of its steering angle: 0.05 is
 * 87 degrees. */
#define WS_PLAN_MIN_ROW_COS 0.05
/* (1,1): the curvature step of sigma's second derivative, times ell: its
 * truncation error ~(1e-3)^2 relative is smooth along the path (a small
 * feedforward error that the pose feedback removes), and its rounding,
 * ~1e-13 / 1e-3 of sigma_kappa's (steer.h), too small to make the
 * reference jitter for the integrator. */
#define WS_PLAN_DKAPPA 1e-3

typedef struct ws_plan {
    ws_plan_axes ax;
    double p_i[2], p_f[2]; /* start and goal positions */
    double a[2], b[2];     /* cubic coefficients alpha, beta */
    int straight_ends;     /* the path is the quintic with p'' = 0 at both ends (plan_path.h) */
    double quintic[2][6];  /* its coefficients of s^0 .. s^5, per world axis */
    double tf;             /* plan duration */
    double head[WS_PLAN_NHEAD + 1]; /* continuous heading at s = j / NHEAD */
    ws_steer steer;        /* (1,1): the steerable wheels */
    double sigma[WS_PLAN_NHEAD + 1]; /* (1,1): the steering at s = j / NHEAD */
    char why[200];         /* why ws_plan_init refused, when it did */
} ws_plan;

/* Reference at one instant: the origin's posture, the flat point, and the
 * unicycle velocities (v_r, omega_r) of the flat point with their rates. */
typedef struct ws_ref {
    double x, y, theta;    /* the body origin's posture */
    double cx, cy;         /* the flat point in the world */
    double nu[2];          /* (v, omega); G nu is the model's nu */
    double nudot[2];
    /* (1,1) only (0 otherwise): the path's curvature, the steering and its
     * rates, and the steering solver's status (non-zero: sigma is the
     * nearest grid value's, and the reference is not to be followed). */
    double kappa;          /* 1/m */
    double sigma, zeta, zetadot;
    int steer_status;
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
/* The same with straight ends when straight_ends is non-zero: the path's
 * curvature, and a car's steering, is 0 at the start and at the goal. */
int ws_plan_init_ends(ws_plan *pl, const ws_model *m, const double p[], const double from[3],
                      const double to[3], double tf, double k, int straight_ends);
/* (1,1) adds, with plan->why saying where along the path and why:
 * GSL_ERANGE when the curvature needs a steering at which the velocity row
 * is singular (WS_PLAN_MIN_ROW_COS), and GSL_EDOM when no steering makes the
 * path's twist admissible (steer.h). plan->p must outlive the plan. */

/* The model's velocities nu[nnu] at the reference: G (v, omega) for (2,0),
 * [nu_0; zeta] for (1,1); and its steering coordinates into q (nothing for
 * (2,0)). */
void ws_plan_model_nu(const ws_plan *plan, const ws_ref *ref, double nu[], double nudot[]);
void ws_plan_model_steer(const ws_plan *plan, const ws_model *m, const ws_ref *ref, double q[]);

/* (1,1): the twist per unit speed w(kappa) of the flat point, and
 * dw/dkappa. */
void ws_plan_unit_twist(const ws_plan_axes *ax, double kappa, double w[3], double dw[3]);

/* The reference at time t (any t >= 0; t > tf holds the goal at rest). */
void ws_plan_eval(const ws_plan *plan, double t, ws_ref *ref);

/* The origin's reference posture at t, as the simulator's reference
 * callback; ctx is a ws_plan. */
void ws_plan_reference(void *ctx, double t, double pose[3]);

/* Wrap an angle into (-pi, pi]. */
double ws_wrap_angle(double a);

#endif
