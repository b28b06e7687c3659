/* options.h: wheelsim's command line, parsed and validated.
 *
 * One table in options.c names every option, parses and checks its value
 * and holds its --help text. Parsing happens in two steps: ws_options_parse
 * reads everything that does not depend on the model; ws_options_resolve
 * then reads what does (the parameter names, the lengths of --init and
 * --torque) once the model is known. Both report an error as one line of
 * text in err, naming the option and the offending value, and print
 * nothing. The model's own checks (parameter bounds, the inertia at the
 * start) are ws_select's (select.h). */
#ifndef WS_OPTIONS_H
#define WS_OPTIONS_H

#include <stddef.h>
#include <gsl/gsl_odeiv2.h>

#include "select.h"
#include "wheel_model.h"

typedef struct ws_options {
    int help, list_models;
    const char *model;                   /* --model, default "hilare" */
    const char *describe;                /* --describe: the model to describe */
    const char *torque_limit;            /* --torque-limit L or L1,L2,... (unparsed) */
    const char *voltage_limit;           /* --voltage-limit V (unparsed): each motor's voltage */
    const char *torque;                  /* --torque T1,T2,... (unparsed) */
    const char *init;                    /* --init x0,... (unparsed) */
    int controller_given;
    double goal_tol[2];                  /* --goal-tol: position (m), heading (rad) */
    const char *stepper_name;            /* --stepper, default rk8pd */
    const gsl_odeiv2_step_type *stepper;
    double rtol, atol;                   /* --rtol, --atol */
    int exact_output;                    /* --exact-output: land on every output time */
    double mu;                           /* --mu; 0: no slip check against a limit */
    const char *dt_out_arg;              /* as typed, for messages */
    unsigned long max_steps;             /* --max-steps */
    unsigned long max_rows;              /* --max-rows */
    const char *out;                     /* --out; NULL: stdout */
    int npy;                             /* --format npy (else csv) */
    const char *footprint;               /* --footprint FILE; NULL: none */
    int linearize;                       /* --linearize T given */
    double linearize_t;                  /* its T (s), checked against the run by the caller */
    const char *linearize_arg;           /* as typed, for messages */
    const char *linearize_out;           /* --linearize-out FILE; NULL: none */
    int path_gain_given;                 /* --path-gain given: a table row keeps it */
    /* A run table (--table), its results and slice. */
    const char *table;                   /* --table FILE; NULL: one run */
    const char *results;                 /* --results FILE; NULL: stdout */
    const char *rows_arg;                /* --rows A:B or A:, as typed */
    unsigned long row_first, row_last;   /* its rows, from 1; row_last 0: to the end */
    const char *trajectories;            /* --trajectories DIR; NULL: none */
    unsigned long seed;                  /* --seed: the table's */
    int no_timing;                       /* --no-timing: no wall_s column */
    /* Set by the table's driver for each row, not by an option: rows go
     * only to --out (the row's trajectory), and nothing is printed. */
    int table_row;
    ws_select_request run;               /* what chooses and sets up the torque law */
} ws_options;

/* Parse argv[1..argc-1] into *o, starting from the defaults. The strings
 * kept in *o point into argv. Returns 0, or -1 with a message in err. */
int ws_options_parse(int argc, char *const argv[], ws_options *o, char *err, size_t errlen);

/* After a change of --from or --to (a table's row): the path gain follows
 * the start-goal distance unless --path-gain gave it. Left 0 for a turn in
 * place: the flat planner refuses it then (its cubic needs a size), the
 * posture planner needs none. */
void ws_options_retarget(ws_options *o);

/* The model-dependent part, for model m, into o->run and the arrays:
 *   the parameter and value of every --param and --plant-param;
 *   torque[ntau]   --torque (only with --controller none, where it is
 *                  required); o->run.torque points at it;
 *   limit[ntau]    --torque-limit (one value for all inputs, or one each),
 *                  HUGE_VAL without it;
 *   init[nq + nnu] --init; o->run.init points at it, or is NULL without.
 * It also refuses what the model cannot serve (--linearize and the
 * implicit steppers need its rhs_jacobian). Returns 0, or -1 with a message
 * in err. */
int ws_options_resolve(ws_options *o, const ws_model *m, double torque[], double limit[],
                       double init[], char *err, size_t errlen);

/* The --help text into buf[n] (truncated to fit); returns its length, as
 * snprintf does. */
size_t ws_options_usage(char *buf, size_t n);

#endif
