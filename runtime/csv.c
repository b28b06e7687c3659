/* csv.c: header and rows of the simulation's CSV output (see csv.h). */
#include "csv.h"

#include <gsl/gsl_errno.h>

#include "line_buf.h"
#include "residual.h"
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

int ws_csv_header(FILE *out, const ws_model *m, int with_mu)
{
    int i;
    fputs("t", out);
    for (i = 0; i < m->nq; i++)
        fprintf(out, ",%s", m->q_names[i]);
    for (i = 0; i < m->nnu; i++)
        fprintf(out, ",%s", m->nu_names[i]);
    for (i = 0; i < m->nq; i++)
        if (!rate_is_state(m, i))
            fprintf(out, ",d%s", m->q_names[i]);
    for (i = 0; i < m->ntau; i++)
        fprintf(out, ",%s", m->tau_names[i]);
    fputs(",x_ref,y_ref,theta_ref,energy,constraint_residual", out);
    if (with_mu)
        for (i = 0; i < m->nwheel; i++)
            fprintf(out, ",mu_%s", ws_wheel_name(m, i));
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
                      const double A[], const double B[])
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
    return ws_line_end(&l, 1) ? GSL_EFAILED : 0;
}

int ws_csv_row(FILE *out, const ws_model *m, const double p[], const ws_sim_row *row, const double *mu)
{
    ws_line l;
    int i;
    ws_line_start(&l, out);
    ws_line_num(&l, row->t);
    for (i = 0; i < m->nq + m->nnu; i++)
        ws_line_num(&l, row->x[i]);
    for (i = 0; i < m->nq; i++)
        if (!rate_is_state(m, i))
            ws_line_num(&l, row->qdot[i]);
    for (i = 0; i < m->ntau; i++)
        ws_line_num(&l, row->tau[i]);
    for (i = 0; i < 3; i++)
        ws_line_num(&l, row->ref[i]);
    ws_line_num(&l, row->energy);
    ws_line_num(&l, ws_constraint_residual(m, p, row->x, row->qdot));
    if (mu)
        for (i = 0; i < m->nwheel; i++)
            ws_line_num(&l, mu[i]);
    return ws_line_end(&l, 1) ? GSL_EFAILED : 0;
}
