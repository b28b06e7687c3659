/* residual.c: see residual.h. */
#include "residual.h"

#include <math.h>

double ws_constraint_residual(const ws_model *m, const double p[], const double q[],
                              const double qdot[])
{
    double A[m->nc * m->nq], sum = 0.0;
    int i, j;
    m->constraint_matrix(q, p, A);
    for (i = 0; i < m->nc; i++) {
        double row = 0.0;
        for (j = 0; j < m->nq; j++)
            row += A[i * m->nq + j] * qdot[j];
        sum += row * row;
    }
    return sqrt(sum);
}
