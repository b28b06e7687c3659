/* definite.h: whether a symmetric matrix is positive definite to working
 * precision, and if not, which row first lacks a pivot. */
#ifndef WS_DEFINITE_H
#define WS_DEFINITE_H

/* The L D L^T factorisation of the n x n row-major A in place, its pivots
 * held to WS_MODEL_PIVOT_TOL (model_limits.h). Returns -1 when A is finite
 * and positive definite to working precision, else the first row j whose
 * pivot is too small (0 for a non-finite A): for the reduced mass matrix H,
 * the velocity nu_j that adds no inertia to the ones before it. On success
 * A holds the factors that ws_la_ldl_solve (small_la.h) solves with. */
int ws_definite_fails(double *A, int n);

#endif
