/* dense.c: Hermite interpolation over accepted steps (see dense.h). */
#include "dense.h"

#include <math.h>
#include <string.h>

#define NZ_MAX (2 * WS_DENSE_NODES)

size_t ws_dense_size(int n)
{
    return (size_t)(2 * WS_DENSE_NODES + NZ_MAX) * (size_t)n + NZ_MAX;
}

void ws_dense_init(ws_dense *d, int n, double *mem)
{
    memset(d, 0, sizeof *d);
    d->n = n;
    d->y = mem;
    d->f = d->y + WS_DENSE_NODES * n;
    d->c = d->f + WS_DENSE_NODES * n;
    d->q = d->c + NZ_MAX * n;
}

void ws_dense_clear(ws_dense *d)
{
    d->count = 0;
    d->first = 0;
    d->pushed = 0;
    d->fitted = 0;
    d->nz = 0;
}

double *ws_dense_push(ws_dense *d, double t, const double y[], const double f[])
{
    const size_t n = (size_t)d->n;
    int slot;
    if (d->count == WS_DENSE_NODES) {
        d->first = (d->first + 1) % WS_DENSE_NODES;
        d->count--;
    }
    slot = (d->first + d->count) % WS_DENSE_NODES;
    d->count++;
    d->pushed++;
    d->t[slot] = t;
    memcpy(d->y + slot * n, y, n * sizeof(double));
    if (f)
        memcpy(d->f + slot * n, f, n * sizeof(double));
    return d->f + slot * n;
}

/* The ring slot of node g (counted from the last clear), or -1 if not held. */
static int slot_of(const ws_dense *d, long g)
{
    const long oldest = d->pushed - d->count;
    if (g < oldest || g >= d->pushed)
        return -1;
    return (int)((d->first + (g - oldest)) % WS_DENSE_NODES);
}

/* Newton's divided differences on z with every node doubled: at a doubled
 * node the first difference is its derivative. */
static void fit(ws_dense *d, const int slots[], int nodes)
{
    const int n = d->n, nz = 2 * nodes;
    int i, j, k;
    d->nz = nz;
    for (k = 0; k < nz; k++)
        d->z[k] = d->t[slots[k / 2]];
    for (i = 0; i < n; i++) {
        double *q = d->q;
        for (k = 0; k < nz; k++)
            q[k] = d->y[slots[k / 2] * n + i];
        for (j = 1; j < nz; j++)
            for (k = nz - 1; k >= j; k--)
                q[k] = (j == 1 && (k & 1))
                    ? d->f[slots[k / 2] * n + i]
                    : (q[k] - q[k - 1]) / (d->z[k] - d->z[k - j]);
        for (k = 0; k < nz; k++)
            d->c[k * n + i] = q[k];
    }
}

int ws_dense_fit_next(ws_dense *d, int final, double t_row)
{
    /* The nodes in order of preference: the interval's ends, then outward,
     * the later side first; at a stretch's start, where there is nothing
     * before, the stencil reaches further ahead. */
    static const int offset[] = { 0, 1, 2, -1, 3, -2, 4, -3, 5, -4, 6, -5 };
    const long newest = d->pushed - 1;
    long k;
    int slots[WS_DENSE_NODES], nodes = 0, i;

    /* Intervals whose start was dropped before they were fitted (the
     * caller pushed past them) cannot be any more. */
    if (d->fitted < d->pushed - d->count)
        d->fitted = d->pushed - d->count;
    k = d->fitted;
    if (k + 1 > newest)
        return 0;
    for (i = 0; i < (int)(sizeof offset / sizeof offset[0]) && nodes < WS_DENSE_NODES; i++) {
        const long g = k + offset[i];
        if (g < 0)
            continue;
        if (g > newest) {
            if (!final)
                return 0;   /* wait for it */
            continue;
        }
        if (slot_of(d, g) >= 0)
            slots[nodes++] = slot_of(d, g);
    }
    d->ta = d->t[slots[0]];
    d->ya = d->y + slots[0] * d->n;
    d->tb = d->t[slots[1]];
    d->nz = 0;
    if (t_row <= d->tb)
        fit(d, slots, nodes);
    d->fitted++;
    return nodes;
}

/* The Newton form truncated to its first m coefficients, component i. */
static double newton(const ws_dense *d, int m, int i, double t)
{
    double p = d->c[(m - 1) * d->n + i];
    int k;
    for (k = m - 2; k >= 0; k--)
        p = d->c[k * d->n + i] + (t - d->z[k]) * p;
    return p;
}

void ws_dense_eval(const ws_dense *d, double t, double y[])
{
    int i;
    for (i = 0; i < d->n; i++)
        y[i] = newton(d, d->nz, i, t);
}

/* Conditions p_low lacks: the last node's two, or with two nodes the last
 * derivative only (p_low of one node would be its tangent line, whose
 * error says little about a cubic's). */
static int dropped(const ws_dense *d)
{
    return d->nz > 4 ? 2 : 1;
}

int ws_dense_error_order(const ws_dense *d)
{
    return d->nz - dropped(d);
}

double ws_dense_error(const ws_dense *d, double t, double atol, double rtol)
{
    const int low = d->nz - dropped(d);
    double worst = 0.0;
    int i;
    for (i = 0; i < d->n; i++) {
        const double p = newton(d, d->nz, i, t);
        const double e = fabs(p - newton(d, low, i, t)) / (atol + rtol * fabs(p));
        if (isnan(e))
            return e;
        if (e > worst)
            worst = e;
    }
    return worst;
}
