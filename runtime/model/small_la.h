/* small_la.h: solves with small dense matrices (row-major, a handful of
 * rows: the runtime's H, E and normal matrices), in place, without
 * allocation. Statuses are GSL's. The solves are static inline, so that
 * each caller's loops unroll at the sizes it fixes, as they did when every
 * caller had a solve of its own: out of line, the rhs of a 2 x 2 model took
 * 1.6% more instructions. The names ending in _ are their parts. */
#ifndef WS_SMALL_LA_H
#define WS_SMALL_LA_H

#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>

/* L D L^T: the pivots d_j are Schur complements, each at least A's
 * smallest eigenvalue, while the largest diagonal entry is at most its
 * largest: max A_jj / min d_j is a lower bound on the condition number,
 * which tol bounds. The pivots are stored as 1 / d_j, so that a solve
 * multiplies where it would divide. Returns -1, or the row whose pivot
 * fails. */
static inline int ws_la_ldl_(double *A, int n, double tol)
{
    double diag_max = 0.0;
    int j, k, m;
    for (j = 0; j < n * n; j++)
        if (!isfinite(A[j]))
            return 0;
    for (j = 0; j < n; j++)
        if (A[j * n + j] > diag_max)
            diag_max = A[j * n + j];
    /* Row by row: w_k = l_jk d_k goes to the upper triangle A[k][j], l_jk
     * to A[j][k], 1 / d_j to A[j][j]. */
    for (j = 0; j < n; j++) {
        double d = A[j * n + j];
        for (k = 0; k < j; k++) {
            double w = A[j * n + k];
            for (m = 0; m < k; m++)
                w -= A[m * n + j] * A[k * n + m];
            A[k * n + j] = w;
            A[j * n + k] = w * A[k * n + k];
            d -= w * A[j * n + k];
        }
        if (!(d > tol * diag_max))
            return j;
        A[j * n + j] = 1.0 / d;
    }
    return -1;
}

static inline void ws_la_ldl_solve_(const double *L, int n, double b[])
{
    int i, k;
    for (i = 0; i < n; i++)
        for (k = 0; k < i; k++)
            b[i] -= L[i * n + k] * b[k];
    for (i = 0; i < n; i++)
        b[i] *= L[i * n + i];
    for (i = n - 1; i >= 0; i--)
        for (k = i + 1; k < n; k++)
            b[i] -= L[k * n + i] * b[k];
}

/* An in-place L D L^T factorisation (Cholesky's without square roots) of
 * the symmetric n x n A. Every pivot d_j must exceed tol times A's largest
 * diagonal entry. Returns 0; GSL_EDOM when A is not finite or a pivot is
 * too small, with *row (when row is not NULL) the first row whose pivot
 * is, 0 for a non-finite A. Leaves L's strict lower triangle in A and
 * 1 / d_j on its diagonal. The sizes of real robots' H (two to four
 * velocities) are constants here, so that the compiler unrolls the loops:
 * several times faster than the general loop at these sizes. */
static inline int ws_la_ldl_decomp(double *A, int n, double tol, int *row)
{
    int j;
    switch (n) {
    case 2: j = ws_la_ldl_(A, 2, tol); break;
    case 3: j = ws_la_ldl_(A, 3, tol); break;
    case 4: j = ws_la_ldl_(A, 4, tol); break;
    default: j = ws_la_ldl_(A, n, tol); break;
    }
    if (row)
        *row = j;
    return j < 0 ? 0 : GSL_EDOM;
}

/* Solve A z = b in place (b becomes z) with the factors that a successful
 * ws_la_ldl_decomp left in LD. */
static inline void ws_la_ldl_solve(const double *LD, int n, double b[])
{
    switch (n) {
    case 2: ws_la_ldl_solve_(LD, 2, b); break;
    case 3: ws_la_ldl_solve_(LD, 3, b); break;
    case 4: ws_la_ldl_solve_(LD, 4, b); break;
    default: ws_la_ldl_solve_(LD, n, b); break;
    }
}

/* Cramer's rule: the common 2 x 2 case at a fraction of LU's cost. */
static inline int ws_la_cramer_(const double A[], const double b[], double x[], double tol)
{
    const double det = A[0] * A[3] - A[1] * A[2];
    const double size = fabs(A[0] * A[3]) + fabs(A[1] * A[2]);
    double inv;
    if (!(fabs(det) > tol * size))
        return GSL_ESING;
    inv = 1.0 / det;
    x[0] = (A[3] * b[0] - A[1] * b[1]) * inv;
    x[1] = (A[0] * b[1] - A[2] * b[0]) * inv;
    return 0;
}

/* LU with partial pivoting, the pivots' reciprocals kept on the diagonal. */
static inline int ws_la_lu_(double *A, int n, double b[], double tol)
{
    double big = 0.0;
    int i, j, k;
    for (i = 0; i < n * n; i++)
        if (fabs(A[i]) > big)
            big = fabs(A[i]);
    for (k = 0; k < n; k++) {
        int piv = k;
        for (i = k + 1; i < n; i++)
            if (fabs(A[i * n + k]) > fabs(A[piv * n + k]))
                piv = i;
        if (!(fabs(A[piv * n + k]) > tol * big))
            return GSL_ESING;
        if (piv != k) {
            double t;
            for (j = 0; j < n; j++) {
                t = A[k * n + j]; A[k * n + j] = A[piv * n + j]; A[piv * n + j] = t;
            }
            t = b[k]; b[k] = b[piv]; b[piv] = t;
        }
        A[k * n + k] = 1.0 / A[k * n + k];
        for (i = k + 1; i < n; i++) {
            const double f = A[i * n + k] * A[k * n + k];
            for (j = k + 1; j < n; j++)
                A[i * n + j] -= f * A[k * n + j];
            b[i] -= f * b[k];
        }
    }
    for (k = n - 1; k >= 0; k--) {
        double s = b[k];
        for (j = k + 1; j < n; j++)
            s -= A[k * n + j] * b[j];
        b[k] = s * A[k * n + k];
    }
    return 0;
}

/* Solve A x = b for a square n x n A, neither A nor b changed: n = 2 by
 * Cramer's rule, singular when the determinant is below tol of its terms'
 * size; else LU with partial pivoting on a copy in work[n * n], singular
 * when a pivot is below tol of A's largest entry. Returns 0 or GSL_ESING.
 * As for L D L^T, the common sizes are constants so that the loops unroll. */
static inline int ws_la_square_solve(int n, const double A[], const double b[], double x[], double tol,
                                     double work[])
{
    if (n == 2)
        return ws_la_cramer_(A, b, x, tol);
    memcpy(work, A, sizeof(double) * (size_t)(n * n));
    memcpy(x, b, sizeof(double) * (size_t)n);
    switch (n) {
    case 3: return ws_la_lu_(work, 3, x, tol);
    case 4: return ws_la_lu_(work, 4, x, tol);
    default: return ws_la_lu_(work, n, x, tol);
    }
}

/* The least-squares x[n] of J x = b (J m x n, b[m]) with mu |x|^2 added to
 * |J x - b|^2: the normal equations (J^T J + mu I) x = J^T b by L D L^T,
 * whose pivots must pass tol (ws_la_ldl_decomp). work[n * n] is scratch.
 * Returns 0 or GSL_EDOM (J not finite or of too low a rank). */
static inline int ws_la_normal_solve(const double *J, int m, int n, const double b[], double mu,
                                     double tol, double work[], double x[])
{
    int i, j, k;
    for (i = 0; i < n; i++) {
        x[i] = 0.0;
        for (k = 0; k < m; k++)
            x[i] += J[k * n + i] * b[k];
        for (j = 0; j < n; j++) {
            double v = 0.0;
            for (k = 0; k < m; k++)
                v += J[k * n + i] * J[k * n + j];
            work[i * n + j] = v + (i == j ? mu : 0.0);
        }
    }
    if (ws_la_ldl_decomp(work, n, tol, NULL))
        return GSL_EDOM;
    ws_la_ldl_solve(work, n, x);
    return 0;
}

#endif
