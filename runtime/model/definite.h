/* definite.h: whether a symmetric matrix is positive definite to working
 * precision, and if not, which row first lacks a pivot; solves with its
 * factors. */
#ifndef WS_DEFINITE_H
#define WS_DEFINITE_H

/* An in-place L D L^T factorisation (Cholesky's without square roots) of
 * the n x n row-major A. Returns -1 when A is finite and positive definite to working precision, else the
 * first row j whose pivot is too small (0 for a non-finite A): for the
 * reduced mass matrix H, the velocity nu_j that adds no inertia to the
 * ones before it. Destroys A. */
int ws_definite_fails(double *A, int n);

/* Solve A z = b in place (b becomes z) with the factors that a successful
 * ws_definite_fails left in A (A = L D L^T: L's strict lower triangle, and
 * 1 / D on the diagonal). */
void ws_definite_solve(const double *L, int n, double b[]);

#endif
