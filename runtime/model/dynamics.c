/* dynamics.c: see dynamics.h. */
#include "dynamics.h"

#include <math.h>
#include <stdint.h>
#include <string.h>
#include <gsl/gsl_errno.h>

#include "definite.h"
#include "model_limits.h"
#include "small_la.h"

/* Whether a[n] and b[n] are the same bits: a NaN parameter matches itself
 * and -0 does not match 0. */
static int same_bits(int n, const double a[], const double b[])
{
    return memcmp(a, b, sizeof(double) * (size_t)n) == 0;
}

int ws_dynamics_at(const ws_dynamics *d, const ws_model *m, const double p[])
{
    return d && (d->p == p || same_bits(m->nparam, d->p, p));
}

/* E tau = y for square E (n x n): a pivot below the model's pivot
 * tolerance leaves fewer than 4 digits in tau, numerically singular, as H
 * is judged. */
static inline int solve_square(int n, const double E[], const double y[], double tau[])
{
    double work[WS_DYN_MAX_NU * WS_DYN_MAX_NU];
    return ws_la_square_solve(n, E, y, tau, WS_MODEL_PIVOT_TOL, work);
}

/* y = H a + h. */
static inline void torque_rhs(int n, const double H[], const double h[], const double a[], double y[])
{
    int i, j;
    for (i = 0; i < n; i++) {
        double s = h[i];
        for (j = 0; j < n; j++)
            s += H[i * n + j] * a[j];
        y[i] = s;
    }
}

/* tau = E^T z, the least-norm solution from E E^T z = y. */
static inline void wide_torque(int n, int nt, const double E[], const double z[], double tau[])
{
    int i, k;
    for (k = 0; k < nt; k++) {
        double s = 0.0;
        for (i = 0; i < n; i++)
            s += E[i * nt + k] * z[i];
        tau[k] = s;
    }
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
    if (nnu > WS_DYN_MAX_NU || ntau > WS_DYN_MAX_TAU || ntau < nnu)
        return GSL_EINVAL;
    torque_rhs(nnu, H, h, a, y);
    if (ntau == nnu)
        return solve_square(nnu, E, y, tau);
    ws_dynamics_gram(nnu, ntau, E, G);
    if (ws_definite_fails(G, nnu) >= 0)
        return GSL_ESING;
    ws_la_ldl_solve(G, nnu, y);
    wide_torque(nnu, ntau, E, y, tau);
    return 0;
}

/* As in small_la.c, the common sizes as constants so that the loops unroll. */
int ws_computed_torque(int nnu, int ntau, const double H[], const double h[], const double E[],
                       const double a[], double tau[])
{
    switch (nnu) {
    case 2: return computed_torque(2, ntau, H, h, E, a, tau);
    case 3: return computed_torque(3, ntau, H, h, E, a, tau);
    default: return computed_torque(nnu, ntau, H, h, E, a, tau);
    }
}

/* P = E^+ (nt x n, row-major) for E of n x nt, column by column: column i
 * is the computed torque for H = I, h = 0 and a = e_i, by the very solve
 * of every evaluation (made once per parameter vector). Returns 0, or its
 * status. */
static int pseudo_inverse(int n, int nt, const double E[], double P[])
{
    double I[WS_DYN_MAX_NU * WS_DYN_MAX_NU], zero[WS_DYN_MAX_NU], col[WS_DYN_MAX_TAU];
    int i, k, status;
    for (i = 0; i < n * n; i++)
        I[i] = i % (n + 1) == 0;
    for (i = 0; i < n; i++)
        zero[i] = 0.0;
    for (i = 0; i < n; i++) {
        status = ws_computed_torque(n, nt, I, zero, E, I + i * n, col);
        if (status)
            return status;
        for (k = 0; k < nt; k++)
            P[k * n + i] = col[k];
    }
    return 0;
}

void ws_dynamics_cache_init(ws_dynamics_cache *c, double p_store[])
{
    c->p = p_store;
    c->made = 0;
}

/* H^-1 (n x n) of a positive definite H, column by column from its
 * L D L^T. Returns 0, or -1 where definite.h finds H not to be. */
static int spd_inverse(int n, const double H[], double H_inv[])
{
    double F[WS_DYN_MAX_NU * WS_DYN_MAX_NU], e[WS_DYN_MAX_NU];
    int i, j;
    memcpy(F, H, sizeof(double) * (size_t)(n * n));
    if (ws_definite_fails(F, n) >= 0)
        return -1;
    for (i = 0; i < n; i++) {
        for (j = 0; j < n; j++)
            e[j] = j == i;
        ws_la_ldl_solve(F, n, e);
        for (j = 0; j < n; j++)
            H_inv[j * n + i] = e[j];
    }
    return 0;
}

/* Which parts a cache keeps for m. A 2 x 2 E is solved by Cramer's rule
 * for less than the check of the parameters costs: it is kept only beside
 * a constant H. */
static int keeps_h(const ws_model *m)
{
    return m->reduced_mass_constant;
}

static int keeps_e(const ws_model *m)
{
    return m->input_map_constant && (m->reduced_mass_constant || m->nnu > 2 || m->ntau > 2);
}

int ws_dynamics_cacheable(const ws_model *m)
{
    return (keeps_h(m) || keeps_e(m)) && m->nnu <= WS_DYN_MAX_NU && m->ntau <= WS_DYN_MAX_TAU;
}

ws_dynamics_cache *ws_dynamics_cache_at(ws_dynamics_cache *c, const ws_model *m, const double p[], const double H[],
                                        const double E[])
{
    const int n = m->nnu, nt = m->ntau, h_const = keeps_h(m), e_const = keeps_e(m);
    int i, j, k;
    if (!c || !ws_dynamics_cacheable(m))
        return NULL;
    if (c->made && same_bits(m->nparam, c->p, p))
        return c;
    memcpy(c->p, p, sizeof(double) * (size_t)m->nparam);
    c->h_const = h_const;
    c->e_const = e_const;
    if (h_const)
        c->h_ok = spd_inverse(n, H, c->H_inv) == 0;
    if (e_const)
        c->e_ok = pseudo_inverse(n, nt, E, c->E_plus) == 0;
    if (h_const && e_const && c->h_ok)
        for (i = 0; i < n; i++)
            for (k = 0; k < nt; k++) {
                double s = 0.0;
                for (j = 0; j < n; j++)
                    s += c->H_inv[i * n + j] * E[j * nt + k];
                c->H_inv_E[i * nt + k] = s;
            }
    c->made = 1;
    return c;
}

/* The shapes (nnu, ntau) of real robots as constants, and whether E is
 * constant, so that the compiler unrolls the products below: at these sizes
 * the general loops' bookkeeping outweighs their arithmetic. */
#define SHAPE(n, nt) ((n) * (WS_DYN_MAX_TAU + 1) + (nt))
#define DISPATCH(CALL, n, nt, e_const)                                              \
    switch (SHAPE(n, nt)) {                                                         \
    case SHAPE(2, 2): if (e_const) CALL(2, 2, 1); else CALL(2, 2, 0); break;         \
    case SHAPE(2, 3): if (e_const) CALL(2, 3, 1); else CALL(2, 3, 0); break;         \
    case SHAPE(3, 3): if (e_const) CALL(3, 3, 1); else CALL(3, 3, 0); break;         \
    case SHAPE(3, 4): if (e_const) CALL(3, 4, 1); else CALL(3, 4, 0); break;         \
    default: CALL(n, nt, e_const); break;                                           \
    }

/* nudot = H^-1 (E tau - h) with the cached H^-1, and H^-1 E where E is
 * constant too (e_const). */
static inline void cached_nudot(int n, int nt, int e_const, const ws_dynamics_cache *c, const ws_dynamics *d,
                                const double tau[], double nudot[])
{
    double b[WS_DYN_MAX_NU];
    int i, j, k;
    for (i = 0; i < n; i++) {
        b[i] = -d->h[i];
        if (!e_const)
            for (k = 0; k < nt; k++)
                b[i] += d->E[i * nt + k] * tau[k];
    }
    for (i = 0; i < n; i++) {
        double s = 0.0;
        if (e_const)
            for (k = 0; k < nt; k++)
                s += c->H_inv_E[i * nt + k] * tau[k];
        for (j = 0; j < n; j++)
            s += c->H_inv[i * n + j] * b[j];
        nudot[i] = s;
    }
}

int ws_dynamics_nudot(const ws_model *m, const ws_dynamics *d, const double tau[], double nudot[])
{
    const int n = m->nnu, nt = m->ntau;
    const ws_dynamics_cache *c = d->cache;
    double L[WS_DYN_MAX_NU * WS_DYN_MAX_NU];
    int i, k;
    if (n > WS_DYN_MAX_NU)
        return -1;
    if (c && c->h_const) {
        if (!c->h_ok)
            return -1;
#define NUDOT(n_, nt_, e_) cached_nudot(n_, nt_, e_, c, d, tau, nudot)
        DISPATCH(NUDOT, n, nt, c->e_const)
#undef NUDOT
        return 0;
    }
    memcpy(L, d->H, sizeof(double) * (size_t)(n * n));
    if (ws_definite_fails(L, n) >= 0)
        return -1;
    for (i = 0; i < n; i++) {
        double b = -d->h[i];
        for (k = 0; k < nt; k++)
            b += d->E[i * nt + k] * tau[k];
        nudot[i] = b;
    }
    ws_la_ldl_solve(L, n, nudot);
    return 0;
}


/* The torque with the cached E^+: one product, no solve. */
static inline void cached_torque(int n, int nt, const ws_dynamics_cache *c, const ws_dynamics *d, const double a[],
                                 double tau[])
{
    double y[WS_DYN_MAX_NU];
    int i, k;
    torque_rhs(n, d->H, d->h, a, y);
    for (k = 0; k < nt; k++) {
        double s = 0.0;
        for (i = 0; i < n; i++)
            s += c->E_plus[k * n + i] * y[i];
        tau[k] = s;
    }
}

int ws_dynamics_torque(const ws_model *m, const ws_dynamics *d, const double a[], double tau[])
{
    const ws_dynamics_cache *c = d->cache;
    if (!c || !c->e_const || m->ntau < m->nnu)
        return ws_computed_torque(m->nnu, m->ntau, d->H, d->h, d->E, a, tau);
    if (!c->e_ok)
        return GSL_ESING;
#define TORQUE(n_, nt_, e_) cached_torque(n_, nt_, c, d, a, tau)
    DISPATCH(TORQUE, m->nnu, m->ntau, 1)
#undef TORQUE
    return 0;
}
