/* run_one.c: one simulation on parsed options (see run_one.h). */
#include "run_one.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "carve.h"
#include "report.h"
#include "select.h"
#include "sim.h"
#include "start.h"
#include "summary.h"

/* The model-sized arrays of a run, in one block. */
typedef struct arrays {
    double *mem, *p_ctrl, *p_plant, *torque, *limit, *init, *x0;
} arrays;

static int arrays_alloc(arrays *a, const ws_model *m)
{
    const size_t nx = (size_t)(m->nq + m->nnu), np = (size_t)m->nparam, nt = (size_t)m->ntau;
    const ws_part parts[] = { { &a->p_ctrl, np }, { &a->p_plant, np }, { &a->torque, nt },
                              { &a->limit, nt },  { &a->init, nx },    { &a->x0, nx } };
    a->mem = ws_carve(parts, sizeof parts / sizeof parts[0]);
    return a->mem ? 0 : -1;
}

/* The simulator's configuration for the selected law and the options. */
static void configure(ws_sim_config *cfg, const ws_options *o, const ws_model *m, const arrays *a,
                      const ws_selection *sel, ws_report *r)
{
    memset(cfg, 0, sizeof *cfg);
    cfg->model = m;
    /* Without a mismatch, the controller's very array: the torque law then
     * sees by the pointer alone, at every evaluation, that it may use the
     * plant's dynamics (ws_dynamics_at). */
    cfg->p_plant = memcmp(a->p_plant, a->p_ctrl, sizeof(double) * (size_t)m->nparam) ? a->p_plant
                                                                                      : a->p_ctrl;
    cfg->torque = sel->law.torque;
    cfg->torque_ctx = sel->law.ctx;
    cfg->next_break = sel->law.next_break;
    cfg->hold_between_breaks = sel->law.hold_between_breaks;
    cfg->stepper = o->stepper;
    cfg->rtol = o->rtol;
    cfg->atol = o->atol;
    cfg->duration = sel->duration;
    cfg->dt_out = o->run.dt_out;
    cfg->exact_output = o->exact_output;
    cfg->control_rate = o->run.control_rate;
    cfg->max_steps = o->max_steps;
    cfg->x0 = a->x0;
    cfg->torque_limit = o->torque_limit || o->voltage_limit ? a->limit : NULL;
    cfg->saturated_time = r->saturated;
    cfg->row = ws_report_row;
    cfg->step = ws_report_step;
    cfg->probe = o->linearize ? ws_report_probe : NULL;
    cfg->probe_time = o->linearize_t;
    cfg->row_ctx = r;
}

/* A run that did not start: its status, message and code. */
static int not_started(const ws_options *o, ws_run_result *res, ws_run_status status, int code,
                       const char *why)
{
    res->status = status;
    res->code = code;
    snprintf(res->reason, sizeof res->reason, "%s", why);
    if (!o->table_row && *why)
        fprintf(stderr, "wheelsim: %s\n", why);
    return code;
}

int ws_run_one(ws_options *o, const ws_model *m, ws_run_result *res)
{
    /* The report holds the CSV's row buffer: large for the stack. */
    ws_report *r = calloc(1, sizeof *r);
    char err[WS_REASON_LEN];
    arrays a = { NULL, NULL, NULL, NULL, NULL, NULL, NULL };
    ws_selection sel;
    ws_sim_config cfg;
    ws_sim_stats st;
    double t0;
    int status, code;

    ws_run_result_clear(res, m);
    memset(&sel, 0, sizeof sel);
    if (!r || arrays_alloc(&a, m)) {
        free(r);
        return not_started(o, res, WS_RUN_FAILED, EXIT_INTEGRATION, "out of memory");
    }
    if (ws_options_resolve(o, m, a.torque, a.limit, a.init, err, sizeof err) ||
        ws_select(m, &o->run, a.p_ctrl, a.p_plant, a.x0, &sel, err, sizeof err) ||
        ws_start_regular(m, a.p_plant, a.x0, err, sizeof err)) {
        code = not_started(o, res, WS_RUN_BAD, EXIT_INPUT, err);
        goto done;
    }
    code = ws_report_open(r, o, m, a.p_plant, &sel.law, sel.duration);
    if (code != EXIT_OK) {
        /* ws_report_open has printed why. */
        code = not_started(o, res, code == EXIT_INPUT ? WS_RUN_BAD : WS_RUN_FAILED, code, "");
        snprintf(res->reason, sizeof res->reason, "the output files could not be set up (the "
                 "message is on stderr)");
        goto done;
    }
    configure(&cfg, o, m, &a, &sel, r);
    t0 = ws_wall_time();
    status = ws_sim_run(&cfg, &st);
    code = ws_summary(r, o, &sel, status, &st, ws_wall_time() - t0, res);
    if (res->observe)
        res->observe(res->observe_ctx, r, &st);
done:
    status = ws_report_close(r, o, code);
    if (status != code) {
        res->status = WS_RUN_FAILED;
        snprintf(res->reason, sizeof res->reason, "an output file could not be completed "
                 "(the message is on stderr)");
    }
    res->code = code = status;
    ws_torque_law_free(&sel.law);
    free(a.mem);
    free(r);
    return code;
}
