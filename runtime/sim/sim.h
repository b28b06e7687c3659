/* sim.h: integrate a model under a torque law with GSL's odeiv2 driver.
 *
 * The integrator knows nothing of planners or controllers: the torque comes
 * from a callback (each torque law of torque_law.h provides one).
 *
 * The ODE state is [q; nu; W]: the model's state x = [q; nu] and the input
 * work W(t) = integral of tau . phi_dot_driven, integrated alongside so that
 * the energy balance T(t) - T(0) = W(t) holds to integration accuracy.
 *
 * Output rows are at every multiple of dt_out and at the final time. The
 * step size is the tolerances' choice: the stepper steps past output times
 * and a row's state comes from a Hermite interpolant over the accepted
 * steps (dense.h), whose estimated error is held to the same tolerances
 * (see dense_output.c); with exact_output the run lands on every output time
 * instead. The run lands exactly on the final time and on the probe time.
 * With a control rate, the torque is computed at every multiple of 1/rate
 * and held (zero-order hold), and the driver restarts at each of those
 * instants; it lands and restarts too at the torque law's own breaks
 * (next_break), where its derivatives jump. */
#ifndef WS_SIM_H
#define WS_SIM_H

#include <gsl/gsl_odeiv2.h>

#include "dynamics.h"
#include "wheel_model.h"

/* One output sample. The arrays belong to the simulator and are valid only
 * during the row callback. */
typedef struct ws_sim_row {
    double t;
    const double *x;     /* nq + nnu: [q; nu] */
    const double *qdot;  /* nq: S nu */
    const double *tau;   /* ntau: the torque applied from t on */
    double energy;       /* kinetic energy T(t) */
    double work;         /* W(t) */
} ws_sim_row;

typedef struct ws_sim_config {
    const ws_model *model;
    const double *p_plant;      /* nparam: the plant's parameters */
    /* The torque law: tau[ntau] at time t in state x = [q; nu]. plant, when
     * not NULL, is the plant's dynamics at x, evaluated once for the torque
     * law and the state derivative (a law at other parameters ignores it,
     * see ws_dynamics_at). Returns 0, or a GSL status that stops the run
     * with GSL_EBADFUNC: GSL_ESING for a singular matrix, any other for a
     * value that is not finite. */
    int (*torque)(void *ctx, double t, const double x[], const ws_dynamics *plant, double tau[]);
    void *torque_ctx;
        /* When not NULL, the first time after t at which the torque law or one
     * of its derivatives jumps (a plan's end, where the reference's third
     * derivative does; a logged input's next row), HUGE_VAL for none;
     * called with torque_ctx. The run lands and restarts there. */
    double (*next_break)(void *ctx, double t);
    /* Non-zero: the torque law is constant between its breaks (a held log),
     * so it is evaluated at t = 0 and at each break and held, as a sample
     * is. A step that ends on a break then meets the value before it, not
     * the one after, which its error estimate would take for a jump inside
     * the step. Needs next_break. */
    int hold_between_breaks;
    const gsl_odeiv2_step_type *stepper;
    double rtol, atol;          /* > 0 */
    double duration;            /* > 0 */
    double dt_out;              /* > 0 */
    /* Non-zero: land on every output time (each output interval ends a
     * step); 0: interpolate the rows between the steps. */
    int exact_output;
    double control_rate;        /* Hz; 0 for continuous control */
    unsigned long max_steps;    /* accepted steps over the run; 0: no limit */
    const double *x0;           /* nq + nnu */
    /* ntau: each input is clipped to [-limit, limit] before it reaches the
     * plant, as a saturated motor would; NULL: no limit. */
    const double *torque_limit;
    /* ntau, written when not NULL: the time each input spent at its limit,
     * to within one integration step. */
    double *saturated_time;
    /* Called for every output row in time order. A non-zero return stops
     * the run, and ws_sim_run returns that value. */
    int (*row)(void *ctx, const ws_sim_row *row);
    /* Called, when not NULL, after every accepted integration step with the
     * state it reached (energy and work included): for figures that
     * must not miss what happens between output rows, such as peaks. */
    void (*step)(void *ctx, const ws_sim_row *row);
    /* When not NULL, called once with the row at probe_time, in
     * [0, duration], where the run lands exactly (without restarting the
     * stepper) unless an output row lies within 1e-6 of the output spacing,
     * whose time it then takes. */
    void (*probe)(void *ctx, const ws_sim_row *row);
    double probe_time;
    void *row_ctx;
} ws_sim_config;

typedef struct ws_sim_stats {
    unsigned long rhs_evals;    /* right-hand side evaluations, failed steps included */
    unsigned long jacobian_evals; /* Jacobian evaluations (implicit steppers only) */
    unsigned long steps;        /* accepted steps */
    double t;                   /* time reached: the end, or where it failed */
    double energy0;             /* T(0) */
    double energy, work;        /* T and W at the end; 0 after a failure */
    const char *what;           /* on failure, what failed (static text) */
} ws_sim_stats;

/* The stepper named name (rk8pd, rkf45, rkck, rk4, msadams, and the
 * implicit msbdf, rk4imp and bsimp), or NULL. */
const gsl_odeiv2_step_type *ws_sim_stepper(const char *name);

/* Whether the stepper is implicit: it needs the model's rhs_jacobian, and
 * ws_sim_run refuses (GSL_EINVAL) a model without one. */
int ws_sim_stepper_implicit(const gsl_odeiv2_step_type *type);

/* The i-th stepper ws_sim_stepper knows (0: the default), with whether it
 * is implicit when implicit is not NULL; NULL past the last. */
const char *ws_sim_stepper_name(size_t i, int *implicit);

/* Their names as a phrase for messages ("a, b or c") into buf[n], cut to
 * fit as snprintf does; returns the phrase's whole length. */
size_t ws_sim_stepper_list(char *buf, size_t n);

/* Run the simulation from t = 0 to cfg->duration. Returns 0, or:
 *   GSL_EINVAL    a bad configuration (non-positive time, tolerance, ...)
 *   GSL_ENOMEM    out of memory
 *   GSL_EBADFUNC  the model or the controller gave a non-finite or singular
 *                 value (reduced mass matrix, input map, state derivative)
 *   GSL_EMAXITER  the step limit was hit
 *   GSL_FAILURE, GSL_ENOPROG  the step size underflowed: the tolerance
 *                 cannot be met
 *   the row callback's non-zero value.
 * On failure st->t is the time of the last accepted step and st->what says
 * what failed; every row before st->t has been delivered. GSL's error
 * handler is switched off during the run and restored afterwards. */
int ws_sim_run(const ws_sim_config *cfg, ws_sim_stats *st);

/* The Jacobian the implicit steppers get, at (t, y) with y = [q; nu; W]
 * (nq + nnu + 1 = ny entries): dfdy[ny x ny] row-major and dfdt[ny] of the
 * closed loop y' = f(t, y) that ws_sim_run integrates. The model part is
 * its rhs_jacobian; the torque law's derivatives are central differences
 * (see law_jacobian.c). With a control rate or hold_between_breaks the torque is
 * the held sample tau_held[ntau] (ignored otherwise). Returns 0; GSL_EINVAL for a bad
 * configuration or a model without rhs_jacobian; GSL_ENOMEM; GSL_EBADFUNC
 * when the torque law fails or the result is not finite. */
int ws_sim_jacobian(const ws_sim_config *cfg, double t, const double y[], const double tau_held[],
                    double dfdy[], double dfdt[]);

#endif
