/* definite.h: whether a symmetric matrix is positive definite to working
 * precision, and if not, which row first lacks a pivot. */
#ifndef WS_DEFINITE_H
#define WS_DEFINITE_H

/* An in-place Cholesky factorisation of the n x n row-major A. Returns -1
 * when A is finite and positive definite to working precision, else the
 * first row j whose pivot is too small (0 for a non-finite A): for the
 * reduced mass matrix H, the velocity nu_j that adds no inertia to the
 * ones before it. Destroys A. */
int ws_definite_fails(double *A, int n);

#endif
