/* definite.c: see definite.h. */
#include "definite.h"

#include <math.h>

/* The pivots d_j are Schur complements, each at least A's smallest
 * eigenvalue, while the largest diagonal entry is at most its largest:
 * max A_jj / min d_j is a lower bound on the condition number. Above 1e12
 * (in the model's SI units; real robots sit near 1e2) a solve with A keeps
 * fewer than 4 of its 16 digits: numerically singular. The factorisation is
 * L D L^T without square roots; the pivots are stored as 1 / d_j, so that a
 * solve multiplies where it would divide. */
static inline int ldl(double *A, int n)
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
        if (!(d > 1e-12 * diag_max))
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
int ws_definite_fails(double *A, int n)
{
    switch (n) {
    case 2: return ldl(A, 2);
    case 3: return ldl(A, 3);
    case 4: return ldl(A, 4);
    default: return ldl(A, n);
    }
}

void ws_definite_solve(const double *L, int n, double b[])
{
    switch (n) {
    case 2: ldl_solve(L, 2, b); break;
    case 3: ldl_solve(L, 3, b); break;
    case 4: ldl_solve(L, 4, b); break;
    default: ldl_solve(L, n, b); break;
    }
}
