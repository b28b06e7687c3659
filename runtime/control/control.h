/* control.h: torque laws for the planned motion.
 *
 *   track        Kanayama et al. (1990) tracking law on the pose error of
 *                the flat point (see plan.h), backstepped into computed
 *                torque (Fierro & Lewis 1997):
 *                  E tau = H (nudot_r + K_v (nu_c - nu)) + h
 *                with nu_c = G (v_c, omega_c). E is square for as many
 *                inputs as velocities; with more (over-actuated) tau is the
 *                least-norm solution E^T (E E^T)^-1 (...); with fewer the
 *                controller refuses the model.
 *                For class (1,1) (see plan.h) the same errors command the
 *                curvature, kappa_c = kappa_r + k_y e_y + k_th sin e_th
 *                (Kanayama's omega_c / v_r: finite at rest), the steering
 *                solver turns it into sigma_c, and the steering rate is
 *                commanded as zeta_c = zeta_r + k_sigma (sigma_c - sigma);
 *                nu_c = [G (v_c, v_c kappa_c); zeta_c]. A passive steering
 *                coordinate (no input drives it) is refused.
 *   feedforward  the same computed torque on the planned velocities
 *                (nu_c = nu_r): velocity feedback, no pose feedback
 *   none         constant torques
 *
 * H, h and E come from the model's generated functions, evaluated with the
 * controller's own parameter vector (which may differ from the plant's). */
#ifndef WS_CONTROL_H
#define WS_CONTROL_H

#include "dynamics.h"
#include "plan.h"
#include "torque_law.h"
#include "wheel_model.h"

typedef enum ws_control_kind {
    WS_CONTROL_TRACK,
    WS_CONTROL_FEEDFORWARD,
    WS_CONTROL_NONE
} ws_control_kind;

typedef struct ws_gains {
    double kx;     /* 1/s:   longitudinal error to forward speed */
    double ky;     /* 1/m^2: lateral error to yaw rate, per unit speed */
    double kth;    /* 1/m:   heading error to yaw rate, per unit speed */
    double kv[2];  /* 1/s:   velocity loop of the computed torque, per nu in model order */
    double ksigma; /* 1/s:   steering error to steering rate, class (1,1) */
} ws_gains;

typedef struct ws_control {
    ws_control_kind kind;
    const ws_model *model;
    const double *p;       /* nparam: the controller's model parameters */
    const ws_plan *plan;   /* track, feedforward */
    ws_gains gains;
    const double *torque;  /* ntau: none */
} ws_control;

/* The default gains, chosen in control.c (see the comment there). */
void ws_gains_default(ws_gains *g);

/* Fill *c. track and feedforward need a plan and a model the planner
 * supports; none needs torque[ntau]. The pointers are kept, not copied.
 * Returns 0, or GSL_EINVAL (a missing pointer, an unsupported model, or a
 * gain that is negative or not finite). */
int ws_control_init(ws_control *c, ws_control_kind kind, const ws_model *m,
                    const double p[], const ws_plan *plan, const ws_gains *g,
                    const double torque[]);

/* The index into steer_q of the first steering coordinate that no input
 * drives, or -1 when every one is driven. */
int ws_control_passive_steering(const ws_model *m);

/* Kanayama's kinematic law: the commanded unicycle (v_c, omega_c) of the
 * flat point from the state x = [q; nu] and the reference. For feedforward
 * it is the reference's (v_r, omega_r). Errors are taken in the
 * robot frame: e_x along the forward axis, e_y along its left normal. */
void ws_control_kinematic(const ws_control *c, const double x[],
                          const ws_ref *ref, double nu_c[2]);

/* The torque tau[ntau] at time t in state x = [q; nu]. Returns 0;
 * GSL_ESING when E is numerically singular, or (class (1,1)) when no
 * steering realises the planned or commanded curvature; GSL_EBADFUNC when the model's
 * H, h or E, or the torque, is not finite. tau is unspecified on failure. */
int ws_control_torque(const ws_control *c, double t, const double x[], double tau[]);

/* The torque law of c (torque_law.h). Its context holds copies of *c and
 * of *plan (NULL: none), c's plan then the copy. The law breaks at the
 * plan's end, where the reference's third derivative jumps, unless c gives
 * constant torques. With a plan, the output's reference is the plan's
 * posture, and the reference state (posture, steering, nu and the torque
 * that holds them) is the feedforward's at the plant's parameters p_plant
 * with gains g, when that can be set up. The plant's dynamics, at the law's
 * parameters, replace its own. Returns 0 or GSL_ENOMEM. */
int ws_control_law(ws_torque_law *law, const ws_control *c, const ws_plan *plan,
                   const double p_plant[], const ws_gains *g);

#endif
