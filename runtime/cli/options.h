/* options.h: wheelsim's command line, parsed and validated.
 *
 * Parsing happens in two steps: ws_options_parse reads everything that does
 * not depend on the model; ws_options_resolve then reads what does (the
 * parameter names, the lengths of --init and --torque) once the model is
 * known. Both report an error as one line of text in err, naming the
 * option and the offending value, and print nothing. */
#ifndef WS_OPTIONS_H
#define WS_OPTIONS_H

#include <stddef.h>
#include <gsl/gsl_odeiv2.h>

#include "control.h"
#include "wheel_model.h"

#define WS_MAX_SETTINGS 256   /* --param and --plant-param options per run */

typedef struct ws_options {
    int help, list_models;
    const char *model;                   /* --model, default "hilare" */
    const char *describe;                /* --describe: the model to describe */
    const char *torque_limit;            /* --torque-limit L or L1,L2,... (unparsed) */
    ws_control_kind controller;          /* --controller, default track */
    const char *controller_name;
    const char *torque;                  /* --torque T1,T2,... (unparsed) */
    const char *inputs;                  /* --inputs FILE: replay (controller none) */
    int hold;                            /* --hold: zero-order hold of the replay */
    int controller_given, duration_given;
    const char *init;                    /* --init x0,... (unparsed) */
    double from[3], to[3];               /* --from, --to */
    double tf;                           /* --tf */
    double goal_tol[2];                  /* --goal-tol: position (m), heading (rad) */
    double duration;                     /* --duration, default tf */
    double path_gain;                    /* --path-gain; 0: the distance */
    const char *stepper_name;            /* --stepper, default rk8pd */
    const gsl_odeiv2_step_type *stepper;
    double rtol, atol;                   /* --rtol, --atol */
    double dt_out;                       /* --dt-out */
    int exact_output;                    /* --exact-output: land on every output time */
    double control_rate;                 /* --control-rate; 0: continuous */
    double mu;                           /* --mu; 0: no slip check against a limit */
    const char *dt_out_arg, *rate_arg;   /* as typed, for messages */
    unsigned long max_steps;             /* --max-steps */
    const char *out;                     /* --out; NULL: stdout */
    int npy;                             /* --format npy (else csv) */
    const char *footprint;               /* --footprint FILE; NULL: none */
    int linearize;                       /* --linearize T given */
    double linearize_t;                  /* its T (s), checked against the run by the caller */
    const char *linearize_arg;           /* as typed, for messages */
    const char *linearize_out;           /* --linearize-out FILE; NULL: none */
    ws_gains gains;                      /* --kx --ky --ktheta --kv --ksigma */
    int ksigma_set;                      /* --ksigma given: it replaces the posture
                                            controller's default too */
    int nsettings;
    const char *setting[WS_MAX_SETTINGS];  /* "NAME=VALUE", in command-line order */
    int plant_only[WS_MAX_SETTINGS];       /* 1 for --plant-param */
} ws_options;

/* Parse argv[1..argc-1] into *o, starting from the defaults. The strings
 * kept in *o point into argv. Returns 0, or -1 with a message in err. */
int ws_options_parse(int argc, char *const argv[], ws_options *o, char *err, size_t errlen);

/* The model-dependent part, for model m:
 *   p_ctrl, p_plant[nparam]  the defaults, then every --param on both and
 *                            every --plant-param on p_plant, in order;
 *   torque[ntau]             --torque (only with --controller none, where
 *                            it is required);
 *   limit[ntau]              --torque-limit (one value for all inputs, or
 *                            one each), HUGE_VAL without it;
 *   x0[nq + nnu]             --init, or at rest at --from with every castor
 *                            trailing (castor_trail at p_plant) for the
 *                            first motion and every wheel angle 0.
 * Every setting is checked against the bounds wheelgen checked at the
 * defaults (the model's check table), and with any setting the reduced
 * mass matrix at x0 must be positive definite.
 * Returns 0, or -1 with a message in err. */
int ws_options_resolve(const ws_options *o, const ws_model *m, double p_ctrl[],
                       double p_plant[], double torque[], double limit[], double x0[],
                       char *err, size_t errlen);

/* The usage text for --help. */
const char *ws_options_usage(void);

#endif
