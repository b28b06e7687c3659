/* simulate.c: one wheelsim run in-process (see simulate.h). The steps are
 * those of wheelsim's main (runtime/cli/wheelsim.c), with the run's arrays
 * and the simulator's configuration set up as it sets them up. */
#include "simulate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "capture.h"
#include "carve.h"
#include "describe.h"
#include "options.h"
#include "plan.h"
#include "report.h"
#include "select.h"
#include "sim.h"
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

static void configure(ws_sim_config *cfg, const ws_options *o, const ws_model *m, const arrays *a,
                      const ws_selection *sel, ws_report *r)
{
    memset(cfg, 0, sizeof *cfg);
    cfg->model = m;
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
    cfg->torque_limit = o->torque_limit ? a->limit : NULL;
    cfg->saturated_time = r->saturated;
    cfg->row = ws_report_row;
    cfg->step = ws_report_step;
    cfg->probe = o->linearize ? ws_report_probe : NULL;
    cfg->probe_time = o->linearize_t;
    cfg->row_ctx = r;
}

static size_t arrays_needed(const ws_model *m)
{
    const size_t nx = (size_t)(m->nq + m->nnu), nt = (size_t)m->ntau;
    return 3 * nt + nx + nt + nx * nx + nx * nt;
}

/* The summary's figures, from the report before it is closed. */
static void keep_figures(wdpy_summary *s, double v[], const ws_report *r, const ws_options *o,
                         const ws_sim_stats *st)
{
    const ws_model *m = r->m;
    const size_t nx = (size_t)(m->nq + m->nnu), nt = (size_t)m->ntau;
    s->rows = r->rows;
    s->t = r->t;
    memcpy(s->pose, r->pose, sizeof s->pose);
    s->error_position = hypot(r->pose[0] - o->run.to[0], r->pose[1] - o->run.to[1]);
    s->error_heading = fabs(ws_wrap_angle(r->pose[2] - o->run.to[2]));
    s->energy0 = r->energy0;
    s->energy = r->energy;
    s->work = r->work;
    s->peak_energy = r->peak_energy;
    s->slip = r->slip;
    s->mu_wheel = r->slip ? r->mu_wheel : -1;
    s->mu_req = r->mu_req;
    s->mu_t = r->mu_t;
    s->rhs_evals = st->rhs_evals;
    s->steps = st->steps;
    s->jacobian_evals = st->jacobian_evals;
    memcpy(v, r->peak_speed, sizeof(double) * nt);
    memcpy(v + nt, r->peak_tau, sizeof(double) * nt);
    memcpy(v + 2 * nt, r->saturated, sizeof(double) * nt);
    s->probed = r->probed;
    if (r->probed) {
        const ws_linear *l = &r->probe_lin;
        double *p = v + 3 * nt;
        s->lin_t = l->t;
        memcpy(p, l->x, sizeof(double) * nx);
        memcpy(p + nx, l->tau, sizeof(double) * nt);
        memcpy(p + nx + nt, l->A, sizeof(double) * nx * nx);
        memcpy(p + nx + nt + nx * nx, l->B, sizeof(double) * nx * nt);
    }
}

static int model_index(const ws_model *m)
{
    int i;
    for (i = 0; ws_models[i]; i++)
        if (ws_models[i] == m)
            return i;
    return -1;
}

/* wheelsim's main from the parsed options on; the messages printed. */
static int run(ws_options *o, ws_report *r, wdpy_summary *s, double v[], size_t nmax)
{
    char err[1024];
    arrays a = { NULL, NULL, NULL, NULL, NULL, NULL, NULL };
    const ws_model *m = ws_model_named("--model", o->model);
    ws_selection sel;
    ws_sim_config cfg;
    ws_sim_stats st;
    double t0;
    int status, code;
    if (!m)
        return EXIT_INPUT;
    s->model = model_index(m);
    if (arrays_needed(m) > nmax) {
        fprintf(stderr, "wheelsim: --model %s: the caller's arrays hold %zu values, the model's "
                "summary needs %zu\n", m->name, nmax, arrays_needed(m));
        return EXIT_INPUT;
    }
    if (arrays_alloc(&a, m)) {
        fprintf(stderr, "wheelsim: out of memory\n");
        return EXIT_INTEGRATION;
    }
    memset(&sel, 0, sizeof sel);
    if (ws_options_resolve(o, m, a.torque, a.limit, a.init, err, sizeof err) ||
        ws_select(m, &o->run, a.p_ctrl, a.p_plant, a.x0, &sel, err, sizeof err)) {
        fprintf(stderr, "wheelsim: %s\n", err);
        code = EXIT_INPUT;
        goto done;
    }
    code = ws_report_open(r, o, m, a.p_plant, &sel.law, sel.duration);
    if (code != EXIT_OK)
        goto done;
    configure(&cfg, o, m, &a, &sel, r);
    t0 = ws_wall_time();
    status = ws_sim_run(&cfg, &st);
    s->wall = ws_wall_time() - t0;
    code = ws_summary(r, o, &sel, status, &st, s->wall);
    keep_figures(s, v, r, o, &st);
done:
    code = ws_report_close(r, o, code);
    ws_torque_law_free(&sel.law);
    free(a.mem);
    return code;
}

/* The summary's first line, which is no failure: "wheelsim: NAME, controller ". */
static void summary_head(const wdpy_summary *s, char *buf, size_t n)
{
    snprintf(buf, n, "wheelsim: %s, controller ", s->model >= 0 ? ws_models[s->model]->name : "");
}

int wdpy_simulate(int argc, char **argv, wdpy_summary *s, double arrays[], size_t nmax,
                  wdpy_output *printed)
{
    ws_options *o = malloc(sizeof *o);
    ws_report *r = calloc(1, sizeof *r);
    wdpy_capture c;
    char err[1024], head[256];
    memset(s, 0, sizeof *s);
    memset(printed, 0, sizeof *printed);
    s->model = -1;
    s->mu_wheel = -1;
    if (!o || !r || wdpy_capture_begin(&c)) {
        free(o);
        free(r);
        snprintf(printed->message, sizeof printed->message, "wheelsim: out of memory");
        return s->status = EXIT_INTEGRATION;
    }
    if (ws_options_parse(argc, argv, o, err, sizeof err)) {
        fprintf(stderr, "wheelsim: %s\n", err);
        s->status = EXIT_INPUT;
    } else if (o->help || o->list_models || o->describe) {
        fprintf(stderr, "wheelsim: --help, --list-models and --describe run no simulation\n");
        s->status = EXIT_INPUT;
    } else {
        s->status = run(o, r, s, arrays, nmax);
    }
    wdpy_capture_end(&c);
    printed->err = c.err;
    printed->out = c.out;
    summary_head(s, head, sizeof head);
    if (s->status != EXIT_OK)
        wdpy_last_message(c.err, head, printed->message, sizeof printed->message);
    free(o);
    free(r);
    return s->status;
}

const ws_model *wdpy_model_named(const char *name, char *msg, size_t n)
{
    wdpy_capture c;
    const ws_model *m;
    if (wdpy_capture_begin(&c)) {
        snprintf(msg, n, "wheelsim: out of memory");
        return NULL;
    }
    m = ws_model_named("--model", name);
    wdpy_capture_end(&c);
    wdpy_last_message(c.err, NULL, msg, n);
    free(c.err);
    free(c.out);
    return m;
}

void wdpy_free(wdpy_output *printed)
{
    free(printed->err);
    free(printed->out);
    printed->err = printed->out = NULL;
}
