/* csv.c: header and rows of the simulation's CSV output (see csv.h). */
#define _POSIX_C_SOURCE 200809L   /* fileno, write */
#include "csv.h"

#include <errno.h>
#include <math.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "line_buf.h"
#include "residual.h"
#include "shortest_double.h"
#include "slip.h"

/* fflush reports the errors that buffered writes deferred (a full disk). */
static int finish_line(FILE *out)
{
    if (fputc('\n', out) == EOF || fflush(out) == EOF || ferror(out))
        return GSL_EFAILED;
    return 0;
}

/* A steering coordinate's rate is its zeta, already a state column under the
 * same name d<name>, and equal to it exactly (q dot = S nu has a unit row
 * there), so its q dot column is left out. */
static int rate_is_state(const ws_model *m, int i)
{
    for (int k = 0; k < m->nsteer; k++)
        if (m->steer_q[k] == i)
            return 1;
    return 0;
}

void ws_csv_columns(const ws_model *m, int with_mu, ws_column_fn *column, void *ctx)
{
    static const char *const tail[] = { "x_ref", "y_ref", "theta_ref", "energy", "constraint_residual" };
    int i;
    column(ctx, "", "t");
    for (i = 0; i < m->nq; i++)
        column(ctx, "", m->q_names[i]);
    for (i = 0; i < m->nnu; i++)
        column(ctx, "", m->nu_names[i]);
    for (i = 0; i < m->nq; i++)
        if (!rate_is_state(m, i))
            column(ctx, "d", m->q_names[i]);
    for (i = 0; i < m->ntau; i++)
        column(ctx, "", m->tau_names[i]);
    for (i = 0; i < 5; i++)
        column(ctx, "", tail[i]);
    if (with_mu)
        for (i = 0; i < m->nwheel; i++)
            column(ctx, "mu_", ws_wheel_name(m, i));
}

int ws_csv_ncolumns(const ws_model *m, int with_mu)
{
    int n = 1 + m->nq + m->nnu + m->ntau + 5 + (with_mu ? m->nwheel : 0);
    for (int i = 0; i < m->nq; i++)
        n += !rate_is_state(m, i);
    return n;
}

int ws_csv_values(const ws_model *m, const double p[], const ws_sim_row *row, const double *ref,
                  const double *mu, double v[])
{
    int i, n = 0;
    v[n++] = row->t;
    for (i = 0; i < m->nq + m->nnu; i++)
        v[n++] = row->x[i];
    for (i = 0; i < m->nq; i++)
        if (!rate_is_state(m, i))
            v[n++] = row->qdot[i];
    for (i = 0; i < m->ntau; i++)
        v[n++] = row->tau[i];
    for (i = 0; i < 3; i++)
        v[n++] = ref ? ref[i] : NAN;
    v[n++] = row->energy;
    v[n++] = ws_constraint_residual(m, p, row->x, row->qdot);
    if (mu)
        for (i = 0; i < m->nwheel; i++)
            v[n++] = mu[i];
    return n;
}

typedef struct header_line {
    FILE *out;
    int n;
} header_line;

static void header_column(void *ctx, const char *prefix, const char *name)
{
    header_line *h = ctx;
    fprintf(h->out, "%s%s%s", h->n++ ? "," : "", prefix, name);
}

int ws_csv_header(FILE *out, const ws_model *m, int with_mu)
{
    header_line h = { out, 0 };
    ws_csv_columns(m, with_mu, header_column, &h);
    return finish_line(out);
}

/* Name of state i of [q; nu]. */
static const char *state_name(const ws_model *m, int i)
{
    return i < m->nq ? m->q_names[i] : m->nu_names[i - m->nq];
}

int ws_csv_linear_header(FILE *out, const ws_model *m)
{
    const int nx = m->nq + m->nnu;
    int i, j;
    fputs("t", out);
    for (i = 0; i < nx; i++)
        fprintf(out, ",%s", state_name(m, i));
    for (i = 0; i < m->ntau; i++)
        fprintf(out, ",%s", m->tau_names[i]);
    for (i = 0; i < nx; i++)
        for (j = 0; j < nx; j++)
            fprintf(out, ",A(%s;%s)", state_name(m, i), state_name(m, j));
    for (i = 0; i < nx; i++)
        for (j = 0; j < m->ntau; j++)
            fprintf(out, ",B(%s;%s)", state_name(m, i), m->tau_names[j]);
    return finish_line(out);
}

int ws_csv_linear_row(FILE *out, const ws_model *m, double t, const double x[], const double tau[],
                      const double A[], const double B[], int flush)
{
    const int nx = m->nq + m->nnu;
    ws_line l;
    int i;
    ws_line_start(&l, out);
    ws_line_num(&l, t);
    for (i = 0; i < nx; i++)
        ws_line_num(&l, x[i]);
    for (i = 0; i < m->ntau; i++)
        ws_line_num(&l, tau[i]);
    for (i = 0; i < nx * nx; i++)
        ws_line_num(&l, A[i]);
    for (i = 0; i < nx * m->ntau; i++)
        ws_line_num(&l, B[i]);
    return ws_line_end(&l, flush) ? GSL_EFAILED : 0;
}

void ws_csv_rows_start(ws_csv_rows *w, FILE *out)
{
    w->out = out;
    w->n = 0;
    w->err = 0;
}

/* What the rows hold, to the descriptor, after whatever the stream holds
 * (the header, or other output on stdout): the order stays that of the
 * calls. */
static void spill(ws_csv_rows *w)
{
    const char *s = w->b;
    size_t left = w->n;
    w->n = 0;
    if (left == 0 || w->err)
        return;
    if (fflush(w->out) == EOF) {
        w->err = 1;
        return;
    }
    while (left > 0) {
        const ssize_t k = write(fileno(w->out), s, left);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0) {
            if (k == 0)
                errno = EIO;
            w->err = 1;
            return;
        }
        s += k;
        left -= (size_t)k;
    }
}

int ws_csv_row(ws_csv_rows *w, const ws_model *m, const double p[], const ws_sim_row *row,
               const double *ref, const double *mu, int flush)
{
    double v[ws_csv_ncolumns(m, mu != NULL)];
    const int n = ws_csv_values(m, p, row, ref, mu, v);
    for (int i = 0; i < n; i++) {
        /* A number, its comma or newline, and the printer's stores past it. */
        if (WS_CSV_ROWS_BUF - w->n < WS_DOUBLE_BUF + 1)
            spill(w);
        w->n += (size_t)ws_format_double(v[i], w->b + w->n);
        w->b[w->n++] = i + 1 < n ? ',' : '\n';
    }
    if (flush)
        return ws_csv_finish(w);
    return w->err ? GSL_EFAILED : 0;
}

int ws_csv_finish(ws_csv_rows *w)
{
    spill(w);
    /* fflush reports the errors that buffered writes deferred (a full disk). */
    if (!w->err && (fflush(w->out) == EOF || ferror(w->out)))
        w->err = 1;
    return w->err ? GSL_EFAILED : 0;
}
