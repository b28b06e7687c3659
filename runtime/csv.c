/* csv.c: header and rows of the simulation's CSV output (see csv.h). */
#include "csv.h"

#include <gsl/gsl_errno.h>

#include "residual.h"

/* fflush reports the errors that buffered writes deferred (a full disk). */
static int finish_line(FILE *out)
{
    if (fputc('\n', out) == EOF || fflush(out) == EOF || ferror(out))
        return GSL_EFAILED;
    return 0;
}

int ws_csv_header(FILE *out, const ws_model *m)
{
    int i;
    fputs("t", out);
    for (i = 0; i < m->nq; i++)
        fprintf(out, ",%s", m->q_names[i]);
    for (i = 0; i < m->nnu; i++)
        fprintf(out, ",%s", m->nu_names[i]);
    for (i = 0; i < m->nq; i++)
        fprintf(out, ",d%s", m->q_names[i]);
    for (i = 0; i < m->ntau; i++)
        fprintf(out, ",%s", m->tau_names[i]);
    fputs(",x_ref,y_ref,theta_ref,energy,constraint_residual", out);
    return finish_line(out);
}

int ws_csv_row(FILE *out, const ws_model *m, const double p[], const ws_sim_row *row)
{
    int i;
    fprintf(out, "%.17g", row->t);
    for (i = 0; i < m->nq + m->nnu; i++)
        fprintf(out, ",%.17g", row->x[i]);
    for (i = 0; i < m->nq; i++)
        fprintf(out, ",%.17g", row->qdot[i]);
    for (i = 0; i < m->ntau; i++)
        fprintf(out, ",%.17g", row->tau[i]);
    for (i = 0; i < 3; i++)
        fprintf(out, ",%.17g", row->ref[i]);
    fprintf(out, ",%.17g", row->energy);
    fprintf(out, ",%.17g", ws_constraint_residual(m, p, row->x, row->qdot));
    return finish_line(out);
}
