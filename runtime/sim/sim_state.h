/* sim_state.h: the simulator's state and the functions the files of
 * runtime/sim/ share to run it; not part of sim.h's API. */
#ifndef WS_SIM_STATE_H
#define WS_SIM_STATE_H

#include "dense.h"
#include "dynamics.h"
#include "sim.h"

/* Dense output: the interpolant over the current stretch of steps and the
 * rows it owes (dense_output.c). */
typedef struct dense_out {
    ws_dense d;
    double *yi;          /* nx + 1: the interpolated state of a row */
    double limit;        /* rows from here on wait for the landing at the stretch's end */
    double h_cap;        /* the largest step the interpolant's accuracy allows */
    double *f_start;     /* a stretch's first node, whose f the first step fills */
    double t_row;        /* the time of the latest row */
    int failed;          /* a row failed: no more are written */
    /* Integrates the rows of an interval the interpolant cannot serve from
     * its start; allocated when first needed. */
    gsl_odeiv2_driver *redo;
} dense_out;

typedef struct sim {
    const ws_sim_config *cfg;
    const ws_model *m;
    int nx;              /* nq + nnu; the ODE has nx + 1 components (work last) */
    int held;            /* zero-order hold: tau_held applies between samples */
    int sampled;         /* samples at k / control_rate (else at the breaks) */
    int dyn;             /* the model's dynamics function gives the rhs */
    gsl_odeiv2_system sys; /* the closed loop, as odeiv2 sees it */
    double h;            /* the step size the stepper proposes next */
    double *tau_held;    /* ntau */
    double *tau;         /* ntau, scratch of the right-hand side */
    double *H;           /* nnu x nnu, scratch */
    /* The plant's dynamics at the state being evaluated (models that have
     * a dynamics function): H, h and E; qdot goes to dydt itself. */
    double *dH, *dh, *dE;
    /* The factors of its state-independent parts, made once per run (the
     * plant's parameters stay). */
    ws_dynamics_cache cache;
    int cacheable;       /* whether it keeps anything for the model */
    int *saturated;      /* ntau: whether the last evaluation clipped each input */
    /* Scratch of the Jacobian: the model's Jx (nx x nx) and Jtau (nx x ntau),
     * the torque law's dtau/dx (ntau x nx) and dtau/dt (ntau), the torques
     * and the state (nx + 1) of its difference stencil, and rhs (nx). */
    double *Jx, *Jtau, *dtau_dx, *dtau_dt, *tau_p, *tau_m, *y_h, *f0;
    /* Scratch of sim_joint_power (nq) and of its difference stencil (nq, ntau). */
    double *Q, *qd_d, *tau_d;
    /* The run's state y (nx + 1), and a row's dydt (nx + 1) and tau (ntau). */
    double *y, *dydt, *row_tau;
    double *mem;         /* the block all the arrays above live in (sim_init) */
    unsigned long nevals, njac;
    const char *what;    /* why the last evaluation failed */
    double k_out;        /* the next output row is at k_out dt_out */
    dense_out *dense;    /* &dense_store, or NULL with exact_output */
    dense_out dense_store;
} sim;

/* sim_state.c */

/* Whether cfg is a configuration ws_sim_run takes. */
int sim_config_ok(const ws_sim_config *cfg);

/* The simulator's state for a valid cfg, with the run's arrays and dense
 * output when run is non-zero (the Jacobian alone needs neither). Returns
 * 0 or GSL_ENOMEM; sim_free is due either way. */
int sim_init(sim *s, const ws_sim_config *cfg, int run);
void sim_free(sim *s);

/* closed_loop.c */

extern const char sim_h_singular[];

/* The power of the inputs and the joints' friction and back-EMF,
 * qdot . (B tau - D): tau . qdot at the driven coordinates in a model
 * without joint_forces. Its integral is the work W. */
double sim_joint_power(sim *s, const double qdot[], const double tau[]);

/* The text of a torque law's failure status. */
const char *sim_control_failure(int status);

/* The torque that reaches the plant at (t, y): the held sample or the torque
 * law, clipped at the limits; saturated[ntau], when not NULL, records which
 * inputs were clipped. plant: as for ws_sim_config's torque. */
int sim_applied_torque(sim *s, double t, const double y[], const ws_dynamics *plant, double tau[],
                       int *saturated);

/* Whether H(y) is positive definite to working precision. */
int sim_h_definite(sim *s, const double y[]);

/* dy/dt at (t, y) and the torque applied there, uncounted. */
int sim_eval(sim *s, double t, const double y[], double dydt[], double tau[]);

/* The closed loop's right-hand side for odeiv2 (params: the sim), counted. */
int sim_rhs(double t, const double y[], double dydt[], void *params);

/* law_jacobian.c: its Jacobian for odeiv2, counted. */
int sim_jacobian(double t, const double y[], double *dfdy, double dfdt[], void *params);

/* output_rows.c: the rows, the probe and the step callback, with dydt and
 * tau as scratch. */

extern const char sim_row_failed[];
int sim_emit_row(sim *s, double t, const double y[], double *dydt, double *tau);
int sim_emit_probe(sim *s, double t, const double y[], double *dydt, double *tau);

/* After an accepted step from t0 to t: the step callback and the
 * saturation clock, both from the state the step reached. */
int sim_after_step(sim *s, double t0, double t, const double y[], double *dydt, double *tau);

/* dense_output.c */

/* A stretch starts at (t, y): its first node. */
void sim_dense_start(sim *s, double t, const double y[]);

/* The node of an accepted step that reached (t, y), with f = y' at the
 * step's start and end as the stepper left them (see sim_evolve_step), and
 * the rows it allows. */
int sim_dense_step(sim *s, double t, const double y[], const double *f_start, const double *f_end,
                   double *dydt, double *tau);

/* The stretch ends at the last accepted step (a landing, or a failure):
 * its remaining rows, and no node carries over. */
int sim_dense_end(sim *s, double *dydt, double *tau);

/* evolve_step.c: the only code that reads odeiv2's structs. */

/* Whether a stepper of this type leaves y' at both ends of its steps, as
 * every stepper of GSL's does: dense output needs it. */
int sim_stepper_gives_f(const gsl_odeiv2_step_type *type);

/* One step of d's evolve from *t towards t1 with the step size *h, both
 * updated as gsl_odeiv2_evolve_apply does them; *f_start and *f_end are
 * then y' at the step's start and end as the stepper computed them (valid
 * until the next step). Returns the evolve's status. */
int sim_evolve_step(gsl_odeiv2_driver *d, double *t, double t1, double *h, double y[],
                    const double **f_start, const double **f_end);

#endif
