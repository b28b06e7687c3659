/* small_la.c: see small_la.h. */
#include "small_la.h"

#include <math.h>
#include <gsl/gsl_errno.h>

/* The pivots d_j are Schur complements, each at least A's smallest
 * eigenvalue, while the largest diagonal entry is at most its largest:
 * max A_jj / min d_j is a lower bound on the condition number, which tol
 * bounds. The pivots are stored as 1 / d_j, so that a solve multiplies
 * where it would divide. Returns -1, or the row whose pivot fails. */
static inline int ldl(double *A, int n, double tol)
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

static inline void ldl_solve(const double *L, int n, double b[])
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

/* The sizes of real robots' H (two to four velocities) as constants, so
 * that the compiler unrolls the loops: several times faster than the
 * general loop at these sizes. */
int ws_la_ldl_decomp(double *A, int n, double tol, int *row)
{
    int j;
    switch (n) {
    case 2: j = ldl(A, 2, tol); break;
    case 3: j = ldl(A, 3, tol); break;
    case 4: j = ldl(A, 4, tol); break;
    default: j = ldl(A, n, tol); break;
    }
    if (row)
        *row = j;
    return j < 0 ? 0 : GSL_EDOM;
}

void ws_la_ldl_solve(const double *LD, int n, double b[])
{
    switch (n) {
    case 2: ldl_solve(LD, 2, b); break;
    case 3: ldl_solve(LD, 3, b); break;
    case 4: ldl_solve(LD, 4, b); break;
    default: ldl_solve(LD, n, b); break;
    }
}

/* Cramer's rule: the common 2 x 2 case at a fraction of LU's cost. */
static int cramer(const double A[], double b[], double tol)
{
    const double det = A[0] * A[3] - A[1] * A[2];
    const double size = fabs(A[0] * A[3]) + fabs(A[1] * A[2]);
    const double b0 = b[0];
    double inv;
    if (!(fabs(det) > tol * size))
        return GSL_ESING;
    inv = 1.0 / det;
    b[0] = (A[3] * b0 - A[1] * b[1]) * inv;
    b[1] = (A[0] * b[1] - A[2] * b0) * inv;
    return 0;
}

/* The pivots' reciprocals are kept on the diagonal. */
static inline int lu_solve(double *A, int n, double b[], double tol)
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

/* As for L D L^T, the common sizes as constants so that the loops unroll. */
int ws_la_lu_solve(double *A, int n, double b[], double tol)
{
    switch (n) {
    case 2: return cramer(A, b, tol);
    case 3: return lu_solve(A, 3, b, tol);
    case 4: return lu_solve(A, 4, b, tol);
    default: return lu_solve(A, n, b, tol);
    }
}

int ws_la_normal_solve(const double *J, int m, int n, const double b[], double mu, double tol,
                       double work[], double x[])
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
