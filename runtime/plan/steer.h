/* steer.h: the steering coordinates that make a body twist admissible.
 *
 * Each steerable wheel k, its steering axis at (x_k, y_k) = l (cos a, sin a)
 * in the body frame and its angle b = beta_k(sigma) (steering_angles), has
 * the no-slip row
 *     n_k . u_k = 0,   n_k = (cos(a+b), sin(a+b)),
 *     u_k = (v_x - omega y_k, v_y + omega x_k),
 * the wheel centre's velocity for the body twist (v_x, v_y, omega); that is
 * Campion's [cos(a+b), sin(a+b), l sin b] . twist = 0. Given a twist, the
 * solver finds sigma[nsteer] with every row zero by Gauss-Newton from a
 * starting sigma, using only the model descriptor: beta(sigma) needs no
 * closed inverse, and rows that share a coordinate (an Ackermann pair, two
 * wheels on one sigma) are solved together, in the least-squares sense.
 * The rows are homogeneous in the twist: only its direction matters.
 *
 * Each row has two roots in b, pi apart (the wheel rolling either way).
 * Newton from the previous sigma stays on the branch nearest it, which keeps
 * sigma continuous along a motion; WS_STEER_ROLL_FORWARD instead asks for the
 * branch on which every wheel's rolling direction (-sin(a+b), cos(a+b))
 * points along its centre's velocity, where the coordinates allow it. That
 * direction is Campion's convention, which a model file may orient either
 * way (a wheel whose phi grows when the robot backs up): a planner that
 * wants the steering the model calls straight ahead continues from sigma = 0
 * instead.
 *
 * Library code: no printing; failures are status codes (ws_steer_status). */
#ifndef WS_STEER_H
#define WS_STEER_H

#include "wheel_model.h"

/* Sizes the solver keeps on the stack; larger models are refused. */
#define WS_STEER_MAX 8       /* steering coordinates, and steerable wheels */
#define WS_STEER_MAX_Q 64    /* generalised coordinates */

typedef enum ws_steer_status {
    WS_STEER_OK = 0,
    WS_STEER_BAD_INPUT,      /* no model, sizes beyond the limits, non-finite twist or sigma */
    WS_STEER_ICR_AT_WHEEL,   /* a steerable wheel's centre does not move (the instantaneous
                              * centre of rotation is at it, or the twist is zero): its
                              * row holds for any angle, so sigma is undetermined */
    WS_STEER_NO_SOLUTION,    /* no sigma makes every row vanish: the twist is not admissible */
    WS_STEER_RANK,           /* the rows do not determine sigma here (a coordinate turns no
                              * wheel, or the wheels' rows are dependent in sigma) */
    WS_STEER_NO_CONVERGENCE  /* Gauss-Newton stopped before its tolerance */
} ws_steer_status;

enum { WS_STEER_NEAREST = 0, WS_STEER_ROLL_FORWARD = 1 };

/* The steerable wheels' geometry at one parameter vector. */
typedef struct ws_steer {
    const ws_model *m;
    const double *p;            /* nparam, kept, not copied */
    int nsteer;                 /* unknowns: m->nsteer */
    int nrow;                   /* rows: m->nsteerable */
    int wheel[WS_STEER_MAX];    /* the model's wheel index of each row (steering_angles order) */
    double x[WS_STEER_MAX], y[WS_STEER_MAX]; /* steering axis = wheel centre, body frame */
    double alpha[WS_STEER_MAX]; /* Campion's alpha: the wheel's angle is alpha + beta */
    double scale;               /* a length: the farthest steerable wheel from the origin (>= 1e-3 m) */
} ws_steer;

/* Fill *s for model m at parameters p. Returns WS_STEER_OK, or
 * WS_STEER_BAD_INPUT when the model has no steering coordinates, lacks
 * steering_angles, steering_jacobian or wheel_geometry, exceeds the sizes above, or has a
 * non-finite steerable-wheel position. */
int ws_steer_init(ws_steer *s, const ws_model *m, const double p[]);

/* Solve the rows for sigma[nsteer] (in steer_q order) at the body twist
 * twist[3]; sigma holds the starting point on entry and the solution on
 * return. mode is WS_STEER_NEAREST or WS_STEER_ROLL_FORWARD. On failure
 * sigma keeps its starting value and *wheel (when not NULL) is the model's
 * index of the wheel concerned, or -1. */
int ws_steer_solve(const ws_steer *s, const double twist[3], int mode, double sigma[], int *wheel);

/* The rates zeta = dsigma/dt along a motion that keeps the rows zero, by
 * the implicit-function theorem on d/dt (n_k . u_k) = 0:
 *   J zeta = -D twist_dot,  J_kj = (r_k . u_k) dbeta_k/dsigma_j,
 *   D_k = (n_kx, n_ky, x_k n_ky - y_k n_kx),
 * r_k the rolling direction, solved in the least-squares sense (exact for an
 * admissible motion). dbeta/dsigma is the model's steering_jacobian.
 * Same statuses as ws_steer_solve; zeta is unspecified on failure. */
int ws_steer_rate(const ws_steer *s, const double sigma[], const double twist[3],
                  const double twist_dot[3], double zeta[], int *wheel);

/* The rows' residuals n_k . u_k / |u_k| (the sine of each wheel's angle off
 * its centre's velocity) at sigma and twist; res[nrow]. A wheel whose centre
 * does not move gets 0. Returns WS_STEER_OK or WS_STEER_BAD_INPUT. */
int ws_steer_residual(const ws_steer *s, const double sigma[], const double twist[3], double res[]);

/* A static sentence for a status. */
const char *ws_steer_status_text(int status);

#endif
