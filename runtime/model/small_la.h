/* small_la.h: solves with small dense matrices (row-major, a handful of
 * rows: the runtime's H, E and normal matrices), in place, without
 * allocation. Statuses are GSL's. */
#ifndef WS_SMALL_LA_H
#define WS_SMALL_LA_H

/* An in-place L D L^T factorisation (Cholesky's without square roots) of
 * the symmetric n x n A. Every pivot d_j
 * must exceed tol times A's largest diagonal entry. Returns 0; GSL_EDOM
 * when A is not finite or a pivot is too small, with *row (when row is
 * not NULL) the first row whose pivot is, 0 for a non-finite A. Leaves
 * L's strict lower triangle in A and 1 / d_j on its diagonal. */
int ws_la_ldl_decomp(double *A, int n, double tol, int *row);

/* Solve A z = b in place (b becomes z) with the factors that a successful
 * ws_la_ldl_decomp left in LD. */
void ws_la_ldl_solve(const double *LD, int n, double b[]);

/* Solve A x = b in place (b becomes x) for a square A: n = 2 by Cramer's
 * rule, singular when the determinant is below tol of its terms' size;
 * else LU with partial pivoting, singular when a pivot is below tol of A's
 * largest entry, destroying A. Returns 0 or GSL_ESING. */
int ws_la_lu_solve(double *A, int n, double b[], double tol);

/* The least-squares x[n] of J x = b (J m x n, b[m]) with mu |x|^2 added to
 * |J x - b|^2: the normal equations (J^T J + mu I) x = J^T b by L D L^T,
 * whose pivots must pass tol (ws_la_ldl_decomp). work[n * n] is scratch.
 * Returns 0 or GSL_EDOM (J not finite or of too low a rank). */
int ws_la_normal_solve(const double *J, int m, int n, const double b[], double mu, double tol,
                       double work[], double x[]);

#endif
