/* sim_bench.c: one wheelsim integration at constant torques, timed in-process.
 *
 *   sim_bench MODEL DURATION TOL TAU,TAU.. X0,X0.. [DT_OUT FILE [csv|npy]]
 *
 * Runs ws_sim_run, the loop wheelsim runs, with rk8pd at rtol = atol = TOL,
 * controller none, and one output row at the end, where the run lands: no
 * row is interpolated, so the accuracy compared is the integration's at
 * the final state, as wheelsim's --dt-out DURATION run in the same row. Prints the final state
 * (%.17g, space-separated) on the first line, then "wall_s W" (the
 * ws_sim_run call alone, as simbody_hilare --stats times its integrator loop
 * alone: the median of 5 runs after a first, "cold_wall_s C", see main) and
 * "rhs_evals N". The process's start-up, option parsing and CSV
 * output are what wheelsim adds on top; the run script times those too.
 *
 * With DT_OUT and FILE, a row every DT_OUT s is written to FILE by
 * ws_csv_row (or, with npy, ws_npy_row), into a stream opened as wheelsim
 * opens --out (row_file.h), and "rows N", "row_write_s W" (the row calls
 * alone, within wall_s) and "final_flush_s F" follow: F, after the run, is
 * the writing of what the rows left in their buffer (ws_csv_finish; with
 * npy, all of ws_npy_finish), which a row's cost includes. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "control.h"
#include "csv.h"
#include "npy.h"
#include "row_file.h"
#include "sim.h"
#include "wheel_model.h"

#define MAXN 256

static double now_s(void);

static int by_value(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

typedef struct last_row {
    int n;
    double x[MAXN];
    FILE *out;                /* the rows' file, or NULL */
    const ws_npy *npy;        /* npy rows, or NULL: CSV */
    ws_csv_rows *csv;         /* CSV rows */
    const ws_model *m;
    const double *p;
    unsigned long rows;
    double write_s;
} last_row;

static int keep_row(void *ctx, const ws_sim_row *row)
{
    last_row *l = ctx;
    memcpy(l->x, row->x, (size_t)l->n * sizeof(double));
    if (l->out) {
        const double t0 = now_s();
        if (l->npy ? ws_npy_row(l->out, l->npy, l->m, l->p, row, NULL, NULL) : ws_csv_row(l->csv, l->m, l->p, row, NULL, NULL, 0))
            return -1;
        l->write_s += now_s() - t0;
        l->rows++;
    }
    return 0;
}

/* A comma-separated list of exactly n finite numbers. */
static int parse_list(const char *s, double *v, int n, const char *what)
{
    int i;
    for (i = 0; i < n; i++) {
        char *end;
        v[i] = strtod(s, &end);
        if (end == s || (*end != (i + 1 < n ? ',' : '\0')) || v[i] != v[i]) {
            fprintf(stderr, "sim_bench: %s: expected %d comma-separated numbers\n", what, n);
            return -1;
        }
        s = end + 1;
    }
    return 0;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    const ws_model *m = NULL;
    double p[MAXN], tau[MAXN], x0[MAXN], duration, tol, t0, wall, cold;
    ws_gains gains;
    ws_control ctl;
    ws_torque_law law;
    ws_sim_config cfg;
    ws_sim_stats st;
    last_row last;
    ws_row_file file = { NULL, NULL };
    ws_npy npy;
    static ws_csv_rows csv;
    double flush_s = 0.0;
    int i, status;

    if (argc < 6 || argc == 7 || argc > 9) {
        fprintf(stderr, "usage: sim_bench MODEL DURATION TOL TAU,TAU.. X0,X0.. [DT_OUT FILE [csv|npy]]\n");
        return 2;
    }
    for (i = 0; ws_models[i]; i++)
        if (strcmp(ws_models[i]->name, argv[1]) == 0)
            m = ws_models[i];
    if (!m) {
        fprintf(stderr, "sim_bench: %s: unknown model\n", argv[1]);
        return 2;
    }
    if (m->nparam > MAXN || m->nq + m->nnu > MAXN || m->ntau > MAXN) {
        fprintf(stderr, "sim_bench: %s: more than %d states, inputs or parameters\n", m->name, MAXN);
        return 2;
    }
    duration = strtod(argv[2], NULL);
    tol = strtod(argv[3], NULL);
    if (!(duration > 0) || !(tol > 0)) {
        fprintf(stderr, "sim_bench: DURATION and TOL must be positive numbers\n");
        return 2;
    }
    if (parse_list(argv[4], tau, m->ntau, "TAU") || parse_list(argv[5], x0, m->nq + m->nnu, "X0"))
        return 2;

    m->params_default(p);
    ws_gains_default(&gains);
    if (ws_control_init(&ctl, WS_CONTROL_NONE, m, p, NULL, &gains, tau) ||
        ws_control_law(&law, &ctl, NULL, p, &gains)) {
        fprintf(stderr, "sim_bench: cannot set up constant torques for %s\n", m->name);
        return 1;
    }
    memset(&last, 0, sizeof last);
    last.n = m->nq + m->nnu;
    last.m = m;
    last.p = p;
    if (argc >= 8) {
        const int want_npy = argc == 9 && strcmp(argv[8], "npy") == 0;
        if (!(strtod(argv[6], NULL) > 0)) {
            fprintf(stderr, "sim_bench: DT_OUT must be a positive number\n");
            return 2;
        }
        if (argc == 9 && !want_npy && strcmp(argv[8], "csv") != 0) {
            fprintf(stderr, "sim_bench: %s: expected csv or npy\n", argv[8]);
            return 2;
        }
        if (!(last.out = ws_row_file_open(&file, argv[7])) ||
            (want_npy ? ws_npy_header(last.out, &npy, m, 0) : ws_csv_header(last.out, m, 0))) {
            fprintf(stderr, "sim_bench: %s: cannot write\n", argv[7]);
            return 2;
        }
        if (want_npy)
            last.npy = &npy;
        ws_csv_rows_start(&csv, last.out);
        last.csv = &csv;
    }
    memset(&cfg, 0, sizeof cfg);
    cfg.model = m;
    cfg.p_plant = p;
    cfg.torque = law.torque;
    cfg.torque_ctx = law.ctx;
    cfg.stepper = ws_sim_stepper("rk8pd");
    cfg.rtol = tol;
    cfg.atol = tol;
    cfg.duration = duration;
    cfg.dt_out = argc >= 8 ? strtod(argv[6], NULL) : duration;
    cfg.control_rate = 0.0;
    cfg.max_steps = 0;
    cfg.x0 = x0;
    cfg.row = keep_row;
    cfg.row_ctx = &last;

    /* The first run pays once for what a process's first pass through the
     * code costs (page faults on the code and data it touches, cold
     * caches): cold_wall_s. wall_s is the median of the WARM runs after it,
     * the loop's own cost, as Simbody's loop of 0.1 s and more amortises
     * its first steps. With FILE the one run writes it. */
    {
        enum { WARM = 5 };
        double w[WARM + 1];
        const int runs = last.out ? 1 : WARM + 1;
        for (i = 0; i < runs; i++) {
            t0 = now_s();
            status = ws_sim_run(&cfg, &st);
            w[i] = now_s() - t0;
            if (status) {
                fprintf(stderr, "sim_bench: integration failed at t = %g s: %s\n", st.t, st.what ? st.what : "?");
                return 1;
            }
        }
        if (last.out) {
            t0 = now_s();
            if (last.npy ? ws_npy_finish(last.out, last.npy) : ws_csv_finish(last.csv)) {
                fprintf(stderr, "sim_bench: %s: cannot write\n", argv[7]);
                return 1;
            }
            flush_s = now_s() - t0;
        }
        cold = w[0];
        qsort(w + 1, (size_t)(runs - 1), sizeof w[0], by_value);
        wall = runs > 1 ? w[1 + (runs - 1) / 2] : w[0];
    }
    for (i = 0; i < last.n; i++)
        printf("%s%.17g", i ? " " : "", last.x[i]);
    printf("\nwall_s %.9f\ncold_wall_s %.9f\nrhs_evals %lu\n", wall, cold, st.rhs_evals);
    if (last.out) {
        printf("rows %lu\nrow_write_s %.9f\nfinal_flush_s %.9f\n", last.rows, last.write_s, flush_s);
        if (ws_row_file_close(&file)) {
            fprintf(stderr, "sim_bench: %s: cannot write\n", argv[7]);
            return 1;
        }
    }
    ws_torque_law_free(&law);
    return 0;
}
