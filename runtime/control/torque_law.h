/* torque_law.h: what the simulator and the output need of a torque law, as
 * one object of function pointers over a context, in the style of GSL's
 * gsl_odeiv2_system.
 *
 * The flat controller (control.h), the posture controller
 * (control_posture.h) and the --inputs replay (replay.h) each fill one; the
 * law owns its context (a copy of its plan and controllers), which `free`
 * releases. */
#ifndef WS_TORQUE_LAW_H
#define WS_TORQUE_LAW_H

#include "dynamics.h"
#include "linearize.h"

typedef struct ws_torque_law {
    void *ctx;
    /* tau[ntau] at time t in state x = [q; nu]: sim.h's torque callback. */
    int (*torque)(void *ctx, double t, const double x[], const ws_dynamics *plant, double tau[]);
    /* The first time after t at which the law or a derivative jumps,
     * HUGE_VAL for none: sim.h's next_break. */
    double (*next_break)(void *ctx, double t);
    /* Non-zero: the law is constant between its breaks (sim.h's
     * hold_between_breaks). */
    int hold_between_breaks;
    /* The reference state and its feedforward torque at the plant's
     * parameters, about which --linearize linearizes; NULL: no reference
     * (linearize about the run). Called with ctx. */
    ws_reference_state_fn reference_state;
    /* The reference posture (x, y, theta) at t for the output's reference
     * columns; NULL: no reference (the columns are NaN). */
    void (*reference_pose)(void *ctx, double t, double pose[3]);
    /* Releases ctx; NULL when there is nothing to release. */
    void (*free)(void *ctx);
} ws_torque_law;

/* The reference posture at t into pose[3], and pose; NULL when the law has
 * none. */
const double *ws_torque_law_pose(const ws_torque_law *law, double t, double pose[3]);

/* Release the law's context; the law then holds nothing, and freeing it
 * again does nothing. */
void ws_torque_law_free(ws_torque_law *law);

#endif
