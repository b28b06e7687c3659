/* slip.c: see slip.h. */
#include "slip.h"

#include <math.h>

int ws_slip_friction(const ws_model *m, const double p[], const double x[], const double tau[],
                     double mu[])
{
    const int nx = m->nq + m->nnu, nw = m->nwheel;
    double xdot[nx], F[2 * nw], N[nw];
    int w;
    if (!m->contact_forces || !m->normal_loads)
        return -1;
    m->rhs(x, tau, p, xdot);
    m->contact_forces(x, tau, p, F);
    m->normal_loads(x, xdot + m->nq, p, N);
    for (w = 0; w < nw; w++)
        mu[w] = N[w] > 0 ? hypot(F[2 * w], F[2 * w + 1]) / N[w] : INFINITY;
    return 0;
}

const char *ws_wheel_name(const ws_model *m, int w)
{
    return m->wheel_names[w];
}
