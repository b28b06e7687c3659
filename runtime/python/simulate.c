/* simulate.c: one wheelsim run in-process (see simulate.h): wheelsim's own
 * run (ws_run_one), observed for the summary's figures. */
#include "simulate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "capture.h"
#include "describe.h"
#include "options.h"
#include "plan.h"
#include "report.h"
#include "sim.h"
#include "run_one.h"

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

/* What keep_figures fills, through the run's observer. */
typedef struct keep {
    wdpy_summary *s;
    double *v;
    const ws_options *o;
} keep;

static void observe(void *ctx, const ws_report *r, const ws_sim_stats *st)
{
    const keep *k = ctx;
    keep_figures(k->s, k->v, r, k->o, st);
}

/* wheelsim's run from the parsed options on (ws_run_one); the messages printed. */
static int run(ws_options *o, wdpy_summary *s, double v[], size_t nmax)
{
    const ws_model *m = ws_model_named("--model", o->model);
    ws_run_result res;
    keep k;
    int code;
    if (!m)
        return EXIT_INPUT;
    s->model = model_index(m);
    if (arrays_needed(m) > nmax) {
        fprintf(stderr, "wheelsim: --model %s: the caller's arrays hold %zu values, the model's "
                "summary needs %zu\n", m->name, nmax, arrays_needed(m));
        return EXIT_INPUT;
    }
    if (ws_run_result_alloc(&res, m)) {
        fprintf(stderr, "wheelsim: out of memory\n");
        return EXIT_INTEGRATION;
    }
    k.s = s;
    k.v = v;
    k.o = o;
    res.observe = observe;
    res.observe_ctx = &k;
    code = ws_run_one(o, m, &res);
    s->wall = res.wall;
    ws_run_result_free(&res);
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
    wdpy_capture c;
    char err[1024], head[256];
    memset(s, 0, sizeof *s);
    memset(printed, 0, sizeof *printed);
    s->model = -1;
    s->mu_wheel = -1;
    if (!o || wdpy_capture_begin(&c)) {
        free(o);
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
        s->status = run(o, s, arrays, nmax);
    }
    wdpy_capture_end(&c);
    printed->err = c.err;
    printed->out = c.out;
    summary_head(s, head, sizeof head);
    if (s->status != EXIT_OK)
        wdpy_last_message(c.err, head, printed->message, sizeof printed->message);
    free(o);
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
