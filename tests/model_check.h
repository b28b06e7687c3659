/* model_check.h: numerics shared by the tests of the generated equations.
 *
 * The tests see every model through its ws_model descriptor, so one test binary
 * covers models/ and tests/models/. This file gives them what they all need:
 * a seeded generator of parameters and states, one sample holding every
 * generated quantity at a random point, central-difference rates of
 * q-dependent matrices with error bounds, reference values of h and nudot,
 * dense products together with their rounding-error scale |A||B|, and a
 * checker that fails a cmocka test with the model, sample and entry when a
 * residual exceeds its tolerance, and records the worst one for the report.
 *
 * All matrices are flat and row-major, as in wheel_model.h. */
#ifndef MODEL_CHECK_H
#define MODEL_CHECK_H

#include <stdint.h>

#include "wheel_model.h"

/* Samples per model and test; the issue asks for 1000 random states. */
#define MC_SAMPLES 1000

/* Rounding tolerance for a generated quantity against a numeric recomputation,
 * relative to the dot-product scale sum |a_k||b_k| of that recomputation.
 * Higham's bound for an n-term dot product is n*eps*sum|a_k||b_k|; our
 * recomputations have n <= nq^2 (about 100 terms for the largest model) and
 * each generated entry is a straight-line evaluation of a few dozen
 * operations, so about 150 eps = 3.3e-14 covers both. 1e-13 (450 eps) keeps a
 * factor of three above that, while a missing, extra or wrong-signed term
 * shows up at a relative size of order 1. */
#define MC_ROUNDOFF 1e-13

/* ---- seeded random numbers (splitmix64: small, fast, reproducible) ----- */
typedef struct mc_rng {
    uint64_t state;
} mc_rng;

void mc_rng_seed(mc_rng *rng, uint64_t seed);
double mc_uniform(mc_rng *rng, double lo, double hi);

/* Parameters: each default scaled by a log-uniform factor in [1/2, 2]. That
 * keeps signs (and zero, e.g. a massless castor) and stays physical. */
void mc_random_params(const ws_model *m, mc_rng *rng, double p[]);
/* State x = [q; nu]: x, y in [-10, 10] m, every angle in [-pi, pi] (steering
 * coordinates in [-1, 1]) on a grid of 2^-30 rad (so that mc_rate's stencil points are exact), each nu in
 * [-1, 1] (m/s or rad/s). */
void mc_random_state(const ws_model *m, mc_rng *rng, double x[]);
/* Inputs tau in [-5, 5] N m. */
void mc_random_tau(const ws_model *m, mc_rng *rng, double tau[]);

/* ---- rates of q-dependent matrices by central differences ------------- *
 * d/dt F(q) along qdot for F = A, S or M (anything of the form F(q, p)), with
 * a bound on the error of each entry.
 *
 * F depends on q through theta, the castor angles and the steering coordinates only: x and y never
 * appear (the model is built in the body frame) and wheels are symmetric about
 * their axles (test_generated checks both). So
 *     dF/dt = sum over those angles i of qdot_i dF/dq_i,
 * each partial by a central difference D_i(h) = (F(q + h e_i) - F(q - h e_i)) / 2h.
 * Its error per entry has two parts:
 *   truncation  D_i(h) - dF/dq_i = F3 h^2 / 6 + O(h^4), F3 the third partial.
 *               D_i(2h) carries four times as much, so |D_i(h) - D_i(2h)| is
 *               three times D_i(h)'s truncation error (Richardson's estimate,
 *               made per entry from the data);
 *   rounding    the stencil points q_i +- h, +- 2h are exact (h is a power of
 *               two and the angles lie on a grid of 2^-30, see
 *               mc_random_state; mc_rate checks it), so only the evaluation of
 *               F rounds: each entry to within MC_FD_ULPS ulps of the size of
 *               its terms, which the largest |entry| of its row bounds even
 *               where the entry itself cancels (as d + L sin b may). So
 *               D_i(h) is off by at most MC_FD_ULPS eps rowmax / h. An entry
 *               that is bitwise constant along the stencil has no error.
 * The step balances the two: with |F3| about the size of F (the entries are
 * trigonometric, of frequency one in each angle), h^2 / 6 = MC_FD_ULPS eps / h
 * at h = (6 MC_FD_ULPS eps)^(1/3) = 2.8e-5; the nearest power of two is 2^-15,
 * where each part is about 1.5e-10 of F. A wrong derivative is off by order 1,
 * far outside this bound. */
#define MC_FD_STEP (1.0 / 32768.0)
/* About a dozen operations per entry, each rounding by at most an ulp of the
 * running size of the terms, and sin/cos within an ulp: 16 leaves room. */
#define MC_FD_ULPS 16

typedef void (*mc_qfun)(const double q[], const double p[], double out[]);

/* out[rows x cols] = d/dt F(q) along qdot; err[rows x cols] bounds the error
 * of each entry of out. Fails the running test if a stencil point is not
 * exact (an angle off the grid of mc_random_state). */
void mc_rate(const ws_model *m, mc_qfun f, int rows, int cols, const double q[],
             const double qdot[], const double p[], double out[], double err[]);

/* ---- one sample: every generated quantity at a random point ---------- */
typedef struct mc_sample {
    const ws_model *m;
    double *buf;    /* the one allocation behind every array below */
    double *p;      /* nparam, random */
    double *x;      /* nq + nnu, random: q then nu */
    double *q, *nu; /* views into x */
    double *tau;    /* ntau, random */
    double *qdot;   /* nq: S nu, computed here */
    /* generated, at (q, p) or (q, qdot, p) or (x, tau, p): */
    double *A, *S, *M, *V, *H, *h, *E, *xdot, T;
    /* by central differences along qdot (mc_rate), and their error bounds */
    double *Sdot, *Sdot_err, *Mdot, *Mdot_err;
    /* dT/dq_i = qdot^T (dM/dq_i) qdot / 2, by central differences in q_i
     * (zero for x, y and the wheel angles), its error bound, and the size of
     * its terms, |qdot|^T |dM/dq_i| |qdot| / 2 */
    double *dTdq, *dTdq_err, *dTdq_scale;
    /* |Mdot| |qdot| + dTdq_scale: the size of the terms of V */
    double *Vscale;
    /* nq: the joint forces Q = B tau - D of the sample's tau (joint_forces,
     * or tau at the driven coordinates without it) and D = -Q at tau = 0 */
    double *Q, *D;
} mc_sample;

/* NULL when out of memory. */
mc_sample *mc_sample_new(const ws_model *m);
void mc_sample_free(mc_sample *s);
/* Draw p, x and tau from rng, then evaluate everything above. */
void mc_sample_draw(mc_sample *s, mc_rng *rng);

/* ---- reference values built from a sample ---------------------------- */
/* h = S^T (M Sdot nu + V + D) and, per entry, two error budgets: fd, Sdot's
 * central-difference error carried through, |S|^T |M| Sdot_err |nu|; and
 * terms, the size of h's terms, |S|^T (|M| |Sdot| |nu| + Vscale), on which
 * rounding acts. */
void mc_reference_h(const mc_sample *s, double h[], double fd[], double terms[]);

/* nudot = H^-1 (E tau - h) by GSL's LU, from the generated H, E and h, and the
 * scale of the error of any evaluation of it: relative perturbations d in H
 * and in b = E tau - h move the solution by at most
 *     d |H^-1| (|H| |nudot| + |E| |tau| + terms_h)
 * (Skeel's componentwise bound), whether H^-1 is formed or not; multiplied by
 * MC_ROUNDOFF this is the tolerance, and no condition number is guessed.
 * Returns GSL's status (0 on success; then both outputs are set). */
int mc_reference_nudot(const mc_sample *s, double nudot[], double scale[]);

/* ---- dense products ---------------------------------------------------- */
/* C[n x m] = op(A) B with op(A) = A (ta = 0, A is n x k) or A^T (ta = 1, A is
 * k x n). When Cabs is not NULL it receives |op(A)| |B|, the scale of the
 * rounding error of C. */
void mc_mul(int n, int k, int m, const double *A, int ta, const double *B,
            double *C, double *Cabs);
/* out = |A| entrywise, n entries. */
void mc_abs(int n, const double *A, double *out);
/* 2-norm of a vector. */
double mc_norm2(int n, const double *v);

/* ---- checking ---------------------------------------------------------- */
/* One property of one model: tracks the worst |got - want| / scale, and the
 * worst |got - want| / size for a size given for the report (relative error). */
typedef struct mc_check {
    const char *model;
    const char *what;   /* e.g. "A*S" */
    double tol;         /* allowed |got - want| / scale */
    double worst;       /* worst |got - want| / scale seen */
    double worst_rel;   /* worst |got - want| / size seen */
    int sample;         /* current sample, for the failure message */
} mc_check;

void mc_check_begin(mc_check *c, const char *model, const char *what, double tol);
/* Fails the running cmocka test unless |got - want| <= tol * scale (NaN
 * fails; a zero scale demands exact agreement). size is the magnitude the
 * error is reported against. */
void mc_expect_sized(mc_check *c, int row, int col, double got, double want,
                     double scale, double size);
/* The same with size = scale: for the rounding checks, where the scale is the
 * size of the terms. */
void mc_expect(mc_check *c, int row, int col, double got, double want, double scale);
/* Prints "model  what  worst relative error (tolerance)". */
void mc_check_report(const mc_check *c);

#endif
