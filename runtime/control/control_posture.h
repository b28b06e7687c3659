/* control_posture.h: tracking of a posture plan (plan_posture.h) by
 * posture-error feedback in the body frame, steering tracking and computed
 * torque on nu = [eta; zeta].
 *
 *   e      = R(theta)^T (p_r - p),  e_theta = wrap(theta_r - theta)
 *   t_c    = R(theta)^T pdot_r + k_p e,  omega_c = thetadot_r + k_theta e_theta
 *   eta_c  = the model's velocities for t_c at the run's steering (least
 *            squares: with steering, only the twist the wheels allow now)
 *   zeta_c = zeta_r + k_sigma (sigma_r - sigma)
 *   tau    = E^+ (H (nudot_r + k_v (nu_c - nu)) + h)
 *
 * Using the run's heading in R(theta)^T pdot_r makes the kinematic error
 * obey edot = -k_p e exactly when the twist is realised. E^+ is the inverse
 * where E is square and the minimum-norm E^T (E E^T)^-1 where the robot is
 * over-actuated (the generated inverse_dynamics computes either). A robot
 * whose inputs do not reach every velocity (rank E < nnu) is refused: the
 * computed torque cannot hold nu. feedforward uses nu_c = nu_r (no posture
 * or steering feedback). */
#ifndef WS_CONTROL_POSTURE_H
#define WS_CONTROL_POSTURE_H

#include "control.h"
#include "plan_posture.h"
#include "torque_law.h"
#include "wheel_model.h"

typedef struct ws_posture_gains {
    double kp;       /* 1/s: position error to body velocity */
    double kth;      /* 1/s: heading error to yaw rate */
    double ksigma;   /* 1/s: steering error to steering rate */
    double kv;       /* 1/s: velocity loop of the computed torque, every nu */
} ws_posture_gains;

typedef struct ws_posture_control {
    ws_control_kind kind;  /* WS_CONTROL_TRACK or WS_CONTROL_FEEDFORWARD */
    const ws_model *model;
    const double *p;       /* nparam: the controller's parameters */
    const ws_posture_plan *plan;
    ws_posture_gains gains;
} ws_posture_control;

/* The default gains, chosen in control_posture.c (see the comment there),
 * with k_v the computed torque's velocity gain kv. */
void ws_posture_gains_default(ws_posture_gains *g, double kv);

/* The input rank test: -1 when E(q) at parameters p has rank nnu (every
 * velocity reached by some combination of inputs), else the index into nu
 * of the velocity the unreached direction weighs most (the left null vector
 * of E's largest entry). -2 when E is not finite or the model too large. */
int ws_posture_unreached(const ws_model *m, const double p[], const double q[]);

/* Fill *c. Returns 0, or GSL_EINVAL (missing pointers, kind not track or
 * feedforward, a negative or non-finite gain). */
int ws_posture_control_init(ws_posture_control *c, ws_control_kind kind, const ws_model *m,
                            const double p[], const ws_posture_plan *plan,
                            const ws_posture_gains *g);

/* The torque tau[ntau] at time t in state x. Returns 0; GSL_ESING when the
 * plan's steering or the model's velocity rows are singular at x;
 * GSL_EBADFUNC when a result is not finite. */
int ws_posture_control_torque(const ws_posture_control *c, double t, const double x[], double tau[]);

/* The torque law of c (torque_law.h). Its context holds copies of *c and
 * of *plan, c's plan then the copy. The law breaks at the plan's end; the
 * output's reference is the plan's posture, and the reference state
 * (posture, steering, nu and the torque that holds them) is the
 * feedforward's at the plant's parameters p_plant, when that can be set up.
 * Returns 0 or GSL_ENOMEM. */
int ws_posture_control_law(ws_torque_law *law, const ws_posture_control *c,
                           const ws_posture_plan *plan, const double p_plant[]);

#endif
