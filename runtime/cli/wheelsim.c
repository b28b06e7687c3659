/* wheelsim.c: the command-line simulator: parse, select, run, report.
 *
 * Exit status: 0 success; 1 the integration failed (the rows written so far
 * are kept); 2 bad input, including an output file that cannot be written;
 * 3 a planned run (track, feedforward) ended farther from its goal than
 * --goal-tol, with the reason on one line.
 * Every message goes to stderr on one line, prefixed "wheelsim: ". */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "describe.h"
#include "options.h"
#include "report.h"
#include "carve.h"
#include "select.h"
#include "sim.h"
#include "summary.h"
#include "wheel_model.h"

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

static int usage(void)
{
    char text[8192];
    ws_options_usage(text, sizeof text);
    fputs(text, stdout);
    return EXIT_OK;
}

int main(int argc, char **argv)
{
    static ws_options o;   /* its settings table is large */
    static ws_report r;    /* so is the CSV's row buffer */
    char err[1024];
    const ws_model *m;
    arrays a = { NULL, NULL, NULL, NULL, NULL, NULL, NULL };
    ws_selection sel;
    ws_sim_config cfg;
    ws_sim_stats st;
    double t0;
    int status, code;

    /* A line a write: unbuffered, the summary went out in pieces, a
       system call each, which a short run notices. */
    setvbuf(stderr, NULL, _IOLBF, BUFSIZ);
    if (ws_options_parse(argc, argv, &o, err, sizeof err)) {
        fprintf(stderr, "wheelsim: %s\n", err);
        return EXIT_INPUT;
    }
    if (o.help)
        return usage();
    if (o.list_models) {
        ws_list_models(stdout);
        return EXIT_OK;
    }
    m = ws_model_named(o.describe ? "--describe" : "--model", o.describe ? o.describe : o.model);
    if (!m)
        return EXIT_INPUT;
    if (o.describe) {
        ws_describe(stdout, m);
        return EXIT_OK;
    }
    if (arrays_alloc(&a, m)) {
        fprintf(stderr, "wheelsim: out of memory\n");
        return EXIT_INTEGRATION;
    }
    memset(&sel, 0, sizeof sel);
    if (ws_options_resolve(&o, m, a.torque, a.limit, a.init, err, sizeof err) ||
        ws_select(m, &o.run, a.p_ctrl, a.p_plant, a.x0, &sel, err, sizeof err)) {
        fprintf(stderr, "wheelsim: %s\n", err);
        code = EXIT_INPUT;
        goto done;
    }
    code = ws_report_open(&r, &o, m, a.p_plant, &sel.law, sel.duration);
    if (code != EXIT_OK)
        goto done;
    configure(&cfg, &o, m, &a, &sel, &r);
    t0 = ws_wall_time();
    status = ws_sim_run(&cfg, &st);
    code = ws_summary(&r, &o, &sel, status, &st, ws_wall_time() - t0);
done:
    code = ws_report_close(&r, &o, code);
    ws_torque_law_free(&sel.law);
    free(a.mem);
    return code;
}
