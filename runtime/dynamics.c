/* dynamics.c: see dynamics.h. */
#include "dynamics.h"

#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>

#include "definite.h"

int ws_dynamics_at(const ws_dynamics *d, const ws_model *m, const double p[])
{
    return d && (d->p == p || memcmp(d->p, p, sizeof(double) * (size_t)m->nparam) == 0);
}

int ws_dynamics_nudot(const ws_model *m, const ws_dynamics *d, const double tau[], double nudot[])
{
    const int n = m->nnu, nt = m->ntau;
    double L[WS_DYN_MAX_NU * WS_DYN_MAX_NU];
    int i, k;
    if (n > WS_DYN_MAX_NU)
        return -1;
    memcpy(L, d->H, sizeof(double) * (size_t)(n * n));
    if (ws_definite_fails(L, n) >= 0)
        return -1;
    for (i = 0; i < n; i++) {
        double b = -d->h[i];
        for (k = 0; k < nt; k++)
            b += d->E[i * nt + k] * tau[k];
        nudot[i] = b;
    }
    ws_definite_solve(L, n, nudot);
    return 0;
}

/* E tau = y for square E (n x n), by LU with partial pivoting on a copy
 * (whose diagonal keeps the pivots' reciprocals). A pivot below 1e-12 of
 * E's largest entry leaves fewer than 4 digits in tau: numerically
 * singular, as definite.c judges H. */
static int solve_square(int n, const double E[], const double y[], double tau[])
{
    double A[WS_DYN_MAX_NU * WS_DYN_MAX_NU], big = 0.0;
    int i, j, k;
    if (n == 2) {
        /* Cramer's rule, the common case at a fraction of the cost. Its
         * determinant is singular when lost in rounding: below 1e-12 of
         * its terms' size. */
        const double det = E[0] * E[3] - E[1] * E[2];
        const double size = fabs(E[0] * E[3]) + fabs(E[1] * E[2]);
        double inv;
        if (!(fabs(det) > 1e-12 * size))
            return GSL_ESING;
        inv = 1.0 / det;
        tau[0] = (E[3] * y[0] - E[1] * y[1]) * inv;
        tau[1] = (E[0] * y[1] - E[2] * y[0]) * inv;
        return 0;
    }
    memcpy(A, E, sizeof(double) * (size_t)(n * n));
    memcpy(tau, y, sizeof(double) * (size_t)n);
    for (i = 0; i < n * n; i++)
        if (fabs(A[i]) > big)
            big = fabs(A[i]);
    for (k = 0; k < n; k++) {
        int piv = k;
        for (i = k + 1; i < n; i++)
            if (fabs(A[i * n + k]) > fabs(A[piv * n + k]))
                piv = i;
        if (!(fabs(A[piv * n + k]) > 1e-12 * big))
            return GSL_ESING;
        if (piv != k) {
            double t;
            for (j = 0; j < n; j++) {
                t = A[k * n + j]; A[k * n + j] = A[piv * n + j]; A[piv * n + j] = t;
            }
            t = tau[k]; tau[k] = tau[piv]; tau[piv] = t;
        }
        A[k * n + k] = 1.0 / A[k * n + k];
        for (i = k + 1; i < n; i++) {
            const double f = A[i * n + k] * A[k * n + k];
            for (j = k + 1; j < n; j++)
                A[i * n + j] -= f * A[k * n + j];
            tau[i] -= f * tau[k];
        }
    }
    for (k = n - 1; k >= 0; k--) {
        double s = tau[k];
        for (j = k + 1; j < n; j++)
            s -= A[k * n + j] * tau[j];
        tau[k] = s * A[k * n + k];
    }
    return 0;
}

void ws_dynamics_gram(int n, int nt, const double E[], double G[])
{
    int i, j, k;
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++) {
            double s = 0.0;
            for (k = 0; k < nt; k++)
                s += E[i * nt + k] * E[j * nt + k];
            G[i * n + j] = s;
        }
}

static inline int computed_torque(int nnu, int ntau, const double H[], const double h[], const double E[],
                                  const double a[], double tau[])
{
    double y[WS_DYN_MAX_NU], G[WS_DYN_MAX_NU * WS_DYN_MAX_NU];
    int i, j, k;
    if (nnu > WS_DYN_MAX_NU || ntau > WS_DYN_MAX_TAU || ntau < nnu)
        return GSL_EINVAL;
    for (i = 0; i < nnu; i++) {
        double s = h[i];
        for (j = 0; j < nnu; j++)
            s += H[i * nnu + j] * a[j];
        y[i] = s;
    }
    if (ntau == nnu)
        return solve_square(nnu, E, y, tau);
    ws_dynamics_gram(nnu, ntau, E, G);
    if (ws_definite_fails(G, nnu) >= 0)
        return GSL_ESING;
    ws_definite_solve(G, nnu, y);
    for (k = 0; k < ntau; k++) {
        double s = 0.0;
        for (i = 0; i < nnu; i++)
            s += E[i * ntau + k] * y[i];
        tau[k] = s;
    }
    return 0;
}

/* As in definite.c, the common sizes as constants so that the loops unroll. */
int ws_computed_torque(int nnu, int ntau, const double H[], const double h[], const double E[],
                       const double a[], double tau[])
{
    switch (nnu) {
    case 2: return computed_torque(2, ntau, H, h, E, a, tau);
    case 3: return computed_torque(3, ntau, H, h, E, a, tau);
    default: return computed_torque(nnu, ntau, H, h, E, a, tau);
    }
}
