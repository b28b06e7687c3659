/* dense.h: dense output of an ODE solution between accepted steps.
 *
 * A Hermite interpolant through the states y and derivatives f = y' at the
 * ends of consecutive accepted steps: an interval's own two ends and the
 * nearest others up to WS_DENSE_NODES in all (outward, the later side
 * first), so degree up to 2 WS_DENSE_NODES - 1. All nodes must lie in one
 * smooth stretch of the solution: clear the nodes wherever f may jump (a
 * restart of the stepper).
 *
 * Its error estimate is the difference to the interpolant without the last
 * node added (two orders lower): it estimates the lower one's error, and so
 * bounds the returned interpolant's conservatively. */
#ifndef WS_DENSE_H
#define WS_DENSE_H

#include <stddef.h>

#define WS_DENSE_NODES 6

typedef struct ws_dense {
    int n;                       /* components */
    int count;                   /* nodes held, oldest first: 0..count-1 */
    int first;                   /* ring slot of node 0 */
    double t[WS_DENSE_NODES];    /* by ring slot */
    double *y, *f;               /* WS_DENSE_NODES x n each, by ring slot */
    /* The fitted interpolant: Newton form over nz nodes z (each node twice)
     * with coefficients c[j * n + i] of component i. */
    int nz;
    double z[2 * WS_DENSE_NODES];
    double *c;                   /* 2 WS_DENSE_NODES x n */
    double *q;                   /* scratch of the divided differences, 2 WS_DENSE_NODES */
    long pushed;                 /* nodes pushed since the last clear */
    long fitted;                 /* intervals fitted since then */
    double ta, tb;               /* the fitted interval */
    const double *ya;            /* the state at ta */
} ws_dense;

/* The doubles ws_dense_init needs for n components. */
size_t ws_dense_size(int n);

/* Set up d for n components in mem[ws_dense_size(n)], no nodes held. */
void ws_dense_init(ws_dense *d, int n, double *mem);

/* Drop every node. */
void ws_dense_clear(ws_dense *d);

/* Append the node (t, y, f), t after the last one's, dropping the oldest
 * when WS_DENSE_NODES are held. Returns where f is kept, to be filled in
 * later when f is NULL (not known yet). */
double *ws_dense_push(ws_dense *d, double t, const double y[], const double f[]);

/* Fit the interpolant for the next interval not fitted yet, from node k to
 * k + 1 (counted from the last clear), once every node its stencil wants
 * is in: k + 2, k - 1, k + 3, k - 2, ... as far as they exist, up to
 * WS_DENSE_NODES. With final (no more nodes will come), any interval left,
 * with the nodes held. Call it after every push until it returns 0: an
 * interval whose start has been dropped is skipped.
 * Returns the number of nodes used (2 to WS_DENSE_NODES), 0 when none is ready; the
 * interval is [d->ta, d->tb], the state at ta d->ya. The interpolant is
 * built only when t_row, the next time it is wanted at, is at most tb
 * (d->nz is 0 otherwise): most intervals carry no row when the output is
 * sparse. */
int ws_dense_fit_next(ws_dense *d, int final, double t_row);

/* The fitted interpolant at t into y[n]. */
void ws_dense_eval(const ws_dense *d, double t, double y[]);

/* The fitted interpolant's error estimate at t, in units of the tolerance:
 * max over components of |p(t) - p_low(t)| / (atol + rtol |p(t)|), with
 * p_low the interpolant without the last node's conditions (with two nodes,
 * without its last derivative condition). */
double ws_dense_error(const ws_dense *d, double t, double atol, double rtol);

/* The order in h of the error ws_dense_error estimates: that of p_low. */
int ws_dense_error_order(const ws_dense *d);

#endif
