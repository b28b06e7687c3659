/* definite.c: see definite.h. */
#include "definite.h"

#include <math.h>

/* The pivots d_j are Schur complements, each at least A's smallest
 * eigenvalue, while the largest diagonal entry is at most its largest:
 * max A_jj / min d_j is a lower bound on the condition number. Above 1e12
 * (in the model's SI units; real robots sit near 1e2) a solve with A keeps
 * fewer than 4 of its 16 digits: numerically singular. */
int ws_definite_fails(double *A, int n)
{
    double diag_max = 0.0;
    int i, j, k;
    for (i = 0; i < n * n; i++)
        if (!isfinite(A[i]))
            return 0;
    for (j = 0; j < n; j++)
        if (A[j * n + j] > diag_max)
            diag_max = A[j * n + j];
    for (j = 0; j < n; j++) {
        double d = A[j * n + j];
        for (k = 0; k < j; k++)
            d -= A[j * n + k] * A[j * n + k];
        if (!(d > 1e-12 * diag_max))
            return j;
        d = sqrt(d);
        A[j * n + j] = d;
        for (i = j + 1; i < n; i++) {
            double s = A[i * n + j];
            for (k = 0; k < j; k++)
                s -= A[i * n + k] * A[j * n + k];
            A[i * n + j] = s / d;
        }
    }
    return -1;
}
