/* select.h: which torque law drives a run, and where the run starts.
 *
 * ws_select alone decides it, from the model and what the command line
 * asked for: the --inputs replay (replay.h); the flat plan and its
 * controller (plan.h, control.h) for a model the flat planner supports,
 * also under --controller none, whose reference columns are then the
 * plan's; constant torques for any other model under --controller none; the
 * posture plan and its controller (plan_posture.h, control_posture.h) for
 * the classes it serves. Any other model is refused. It sets the
 * parameters and the initial state (start.h), and starts the steering (and
 * the castors of a posture plan) on the plan's unless --init gave the
 * state. Errors are one line of text in err, and nothing is printed. */
#ifndef WS_SELECT_H
#define WS_SELECT_H

#include <stddef.h>

#include "control.h"
#include "start.h"
#include "torque_law.h"
#include "wheel_model.h"

#define WS_MAX_SETTINGS 256   /* --param and --plant-param options per run */

/* More output rows or control samples than this is a typing error, not a
 * simulation anyone can use: a CSV of 10^9 rows is over 100 GB. */
#define WS_MAX_EVENTS 1e9

/* What the command line asks of the law; the option each field comes from
 * names it in messages. */
typedef struct ws_select_request {
    ws_control_kind controller;          /* --controller */
    const char *controller_name;         /* as typed ("replay" with --inputs) */
    double from[3], to[3];               /* --from, --to */
    double tf;                           /* --tf */
    double path_gain;                    /* --path-gain; 0: from and to coincide */
    int straight_ends;                   /* --straight-ends: the flat plan's quintic path */
    ws_gains gains;                      /* --kx --ky --ktheta --kv --ksigma */
    int ksigma_set;                      /* --ksigma given: it replaces the posture
                                            controller's default too */
    double control_rate;                 /* --control-rate; 0: continuous */
    const char *rate_arg;                /* as typed */
    double duration;                     /* --duration, or tf */
    int duration_given;
    double dt_out;                       /* --dt-out */
    const char *inputs;                  /* --inputs FILE, or NULL */
    int hold;                            /* --hold */
    int nsettings;                       /* --param, --plant-param in order */
    ws_param_setting setting[WS_MAX_SETTINGS];
    const double *init;                  /* nq + nnu: --init, or NULL */
    const double *torque;                /* ntau: --torque (controller none) */
} ws_select_request;

typedef struct ws_selection {
    ws_torque_law law;
    double duration;   /* of the run: --duration, or the replay's last time */
    int planned;       /* a plan and a controller drive the run to --to */
    const char *start; /* where the start state came from, for the summary */
} ws_selection;

/* The law for model m and request rq into *sel; p_ctrl, p_plant[nparam] and
 * x0[nq + nnu] are filled, and the law points into p_ctrl and rq's arrays,
 * which must outlive it. Returns 0, or -1 with the message in err (*sel
 * then holds nothing to free); free the law with ws_torque_law_free. */
int ws_select(const ws_model *m, const ws_select_request *rq, double p_ctrl[], double p_plant[],
              double x0[], ws_selection *sel, char *err, size_t errlen);

#endif
