/* run_result.h: what one simulation gives back, as data: for --table's
 * result rows and for any library caller that runs one simulation at a time.
 * It holds figures only; the messages are in reason, one line. */
#ifndef WS_RUN_RESULT_H
#define WS_RUN_RESULT_H

#include "wheel_model.h"

typedef enum ws_run_status {
    WS_RUN_REACHED,   /* a planned run ended within --goal-tol of its goal */
    WS_RUN_MISSED,    /* a planned run ended outside it */
    WS_RUN_DONE,      /* an unplanned run (constant torques, a replay) ran to its end */
    WS_RUN_REFUSED,   /* it needed more friction than --mu */
    WS_RUN_BAD,       /* bad input: a value, a bound, a start the model cannot take */
    WS_RUN_FAILED     /* the integration or an output file failed */
} ws_run_status;

#define WS_REASON_LEN 512

struct ws_report;
struct ws_sim_stats;

typedef struct ws_run_result {
    int code;                 /* wheelsim's exit status for this run */
    ws_run_status status;
    char reason[WS_REASON_LEN]; /* why it missed, was refused, bad or failed; "" else */
    unsigned long rows;       /* output rows */
    double t, pose[3];        /* time and pose of the last row */
    double pos_err, head_err; /* to the goal (m, rad) */
    double *peak_tau;         /* ntau: max |tau| over the steps */
    double *peak_speed;       /* ntau: max |phi dot| of each driven wheel */
    int mu_wheel;             /* the wheel of mu_req; -1: no slip check */
    double mu_req, mu_t;      /* max |F|/N over the steps and wheels, and when */
    double energy_residual;   /* |T - T(0) - W| at the end (J) */
    unsigned long rhs_evals, steps;
    double wall;              /* wall time of the integration (s) */
    double *mem;              /* the arrays above */
    /* Called, when set, once the run has been summed up and before its files
     * are closed: for a caller that wants more of the report than the
     * figures above (the Python interface's summary). Kept by clear. */
    void (*observe)(void *ctx, const struct ws_report *r, const struct ws_sim_stats *st);
    void *observe_ctx;
} ws_run_result;

/* Zero *res and give it arrays for model m. Returns 0, or -1 when out of
 * memory. */
int ws_run_result_alloc(ws_run_result *res, const ws_model *m);

/* Zero the figures of *res, keeping its arrays, before a run. */
void ws_run_result_clear(ws_run_result *res, const ws_model *m);

void ws_run_result_free(ws_run_result *res);

/* The status as the results' status column spells it. */
const char *ws_run_status_name(ws_run_status s);

#endif
