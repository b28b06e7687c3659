/* test_baked.c: every model's baked variant (generated/<name>_baked.c, the
 * defaults folded in as constants) against its regular functions called with
 * the defaults, at MC_SAMPLES random states, inputs and accelerations.
 *
 * The bound comes from rounding. Both variants evaluate the same real
 * function of the same double inputs, but not in the same order: folding
 * evaluates each parameter-only subexpression once, exactly, and rounds it to
 * one literal, where the regular code evaluates it at run time; merging the
 * folded numbers regroups the sums and products around them, and the CSE
 * then names other temporaries. Each variant is straight-line code of n
 * operations (its count in the X list of the baked header), each rounding by
 * at most half an ulp, eps/2 with eps = DBL_EPSILON, of the running size of
 * the terms, which the largest |entry| of
 * the output bounds for these well-scaled functions (the same normwise
 * measure as the Cortex-M4 test). So the two differ by at most
 * (n_baked + n_regular) eps/2 max|entry|; the bound is twice that, to hold
 * the ulp or so of each sin and cos as well. A wrongly folded constant is off by far more: a parameter
 * missing or misplaced changes an entry at a relative size of order 1. */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_linalg.h>

#include <cmocka.h>

#include "model_check.h"

/* Written by the build: the baked header of every model in models/, and
 * BAKED_MODELS(M), M(name, NAME) for each. */
#include "baked_models.h"

#define SEED 0x42414b4544ULL /* "BAKED" */

/* The baked functions of one model, by their names in <name>.h, each as the
 * regular one without its parameters. A name that the X list holds and this
 * struct lacks fails to compile. */
typedef struct baked_api {
    void (*constraint_matrix)(const double q[], double A[]);
    void (*null_space)(const double q[], double S[]);
    void (*velocity_map)(const double q[], double N[]);
    void (*mass_matrix)(const double q[], double M[]);
    void (*bias_forces)(const double q[], const double qdot[], double V[]);
    void (*joint_forces)(const double qdot[], const double tau[], double Q[]);
    void (*reduced_mass)(const double q[], double H[]);
    void (*reduced_bias)(const double q[], const double nu[], double h[]);
    void (*input_map)(const double q[], double E[]);
    void (*rhs)(const double x[], const double tau[], double xdot[]);
    void (*dynamics)(const double x[], double H[], double h[], double E[], double qdot[]);
    double (*kinetic_energy)(const double x[]);
    void (*body_twist)(const double q[], const double nu[], double twist[]);
    void (*steering_angles)(const double q[], double beta[]);
    void (*steering_jacobian)(const double q[], double dbeta[]);
    void (*constraint_forces)(const double x[], const double tau[], double lambda[]);
    void (*contact_forces)(const double x[], const double tau[], double F[]);
    void (*normal_loads)(const double x[], const double nudot[], double N[]);
    void (*inverse_dynamics)(const double x[], const double nudot[], double tau[]);
    void (*rhs_jacobian)(const double x[], const double tau[], double Jx[], double Jtau[]);
    void (*wheel_speeds)(const double x[], double dphi[]);
    void (*odometry)(const double q[], const double dphi_measured[], double nu[]);
} baked_api;

/* Operation counts, baked + regular, by the same names: the bound's n, to
 * which a function that calls another (contact_forces projects the result of
 * constraint_forces) adds the callee's. */
typedef struct baked_ops {
    int constraint_matrix, null_space, velocity_map, mass_matrix, bias_forces, joint_forces, reduced_mass, reduced_bias,
        input_map, rhs, dynamics, kinetic_energy, body_twist, steering_angles, steering_jacobian, constraint_forces,
        contact_forces, normal_loads, inverse_dynamics, rhs_jacobian, wheel_speeds, odometry;
} baked_ops;

typedef struct baked_model {
    const ws_model *regular;
    baked_api api;
    baked_ops ops;
    int listed; /* functions in the X list */
} baked_model;

#define FUNCTION(name, fn, ops, regular_ops) .name = fn,
#define OPS(name, fn, ops, regular_ops) .name = (ops) + (regular_ops),
#define COUNT(name, fn, ops, regular_ops) +1
#define DECLARE(n, N) extern const ws_model n##_model;
#define ENTRY(n, N) {&n##_model, {N##_BAKED_FUNCTIONS(FUNCTION)}, {N##_BAKED_FUNCTIONS(OPS)}, 0 N##_BAKED_FUNCTIONS(COUNT)},

BAKED_MODELS(DECLARE)
static const baked_model models[] = {BAKED_MODELS(ENTRY)};
#define NMODELS ((int)(sizeof models / sizeof models[0]))

/* 2-norm condition number of the nonzero part of a (r x c): sigma_max over the
 * smallest singular value above MC_ROUNDOFF sigma_max, below which an exactly
 * dependent row leaves only rounding noise; 1 for a zero matrix. */
static double condition(int r, int c, const double *a)
{
    int n = r > c ? r : c;
    double u[n * n], v[n * n], sv[n], work[n];
    for (int i = 0; i < n * n; i++) u[i] = 0;
    for (int i = 0; i < r; i++)
        for (int j = 0; j < c; j++) u[i * n + j] = a[i * c + j];
    gsl_matrix_view U = gsl_matrix_view_array(u, (size_t)n, (size_t)n), V = gsl_matrix_view_array(v, (size_t)n, (size_t)n);
    gsl_vector_view S = gsl_vector_view_array(sv, (size_t)n), W = gsl_vector_view_array(work, (size_t)n);
    assert_int_equal(gsl_linalg_SV_decomp(&U.matrix, &V.matrix, &S.vector, &W.vector), 0);
    double smin = sv[0];
    for (int i = 0; i < n; i++)
        if (sv[i] > MC_ROUNDOFF * sv[0]) smin = sv[i];
    return sv[0] > 0 ? sv[0] / smin : 1;
}

/* One check per function; size is its largest |entry| over all samples,
 * which bounds the size of its terms at every sample, also where an entry
 * cancels (h, for one, vanishes wherever nu does). */
typedef struct check_set {
    mc_check c[22];
    double size[22];
    int n;
} check_set;

static int check_index(check_set *s, const char *model, const char *what, int ops)
{
    for (int i = 0; i < s->n; i++)
        if (strcmp(s->c[i].what, what) == 0) return i;
    assert_true(s->n < (int)(sizeof s->c / sizeof s->c[0]));
    mc_check_begin(&s->c[s->n], model, what, ops * DBL_EPSILON);
    s->size[s->n] = 0;
    return s->n++;
}

/* Pass 0 records the sizes, pass 1 compares: |got - want| <= tol * size * amp,
 * amp the condition factor of the solve inside the function. */
static void compare(check_set *s, int k, int pass, int n, const double got[], const double want[], double amp)
{
    if (pass == 0) {
        for (int i = 0; i < n; i++) s->size[k] = fmax(s->size[k], fabs(want[i]));
        return;
    }
    for (int i = 0; i < n; i++) mc_expect_sized(&s->c[k], i, 0, got[i], want[i], s->size[k] * amp, s->size[k]);
}

/* Where a function solves a linear system, rounding perturbations of its
 * coefficients (which is what folding and reordering make) are amplified by
 * that system's condition number; a solve by the normal equations, by its
 * square. At each sample, from the generated matrices at the defaults:
 *   kH  = cond(H): rhs (nudot = H^-1 (E tau - h)); squared for rhs_jacobian,
 *         which differentiates H^-1;
 *   kA  = cond(A): the minimum-norm multipliers solve the normal equations
 *         of A's rows, on rhs's nudot: kA^2 kH;
 *   kE  = cond(E): inverse_dynamics solves E E^T y = H nudot + h: kE^2;
 *   kW  = cond(W), W the rows of S for the steering and wheel rates, whose
 *         normal equations odometry solves: kW^2. */
typedef struct amplification {
    double rhs, jacobian, forces, inverse, odometry;
} amplification;

static amplification amplification_at(const ws_model *m, const double q[], const double p[])
{
    int nq = m->nq, nnu = m->nnu, nc = m->nc, ntau = m->ntau, nw = m->nwheel, ns = m->nsteer;
    double H[nnu * nnu], A[nc * nq + 1], E[nnu * ntau], S[nq * nnu], W[(ns + nw) * nnu];
    m->reduced_mass(q, p, H);
    m->constraint_matrix(q, p, A);
    m->input_map(q, p, E);
    m->null_space(q, p, S);
    for (int j = 0; j < nnu; j++) {
        for (int i = 0; i < ns; i++) W[i * nnu + j] = S[m->steer_q[i] * nnu + j];
        for (int w = 0; w < nw; w++) W[(ns + w) * nnu + j] = S[(nq - nw + w) * nnu + j];
    }
    double kH = condition(nnu, nnu, H), kA = nc > 0 ? condition(nc, nq, A) : 1;
    double kE = condition(nnu, ntau, E), kW = condition(ns + nw, nnu, W);
    amplification a = {kH, kH * kH, kA * kA * kH, kE * kE, kW * kW};
    return a;
}

static void test_baked_equals_regular_at_the_defaults(void **state)
{
    (void)state;
    assert_true(NMODELS > 0);
    for (int k = 0; k < NMODELS; k++) {
        const baked_model *b = &models[k];
        const ws_model *m = b->regular;
        const baked_api *f = &b->api;
        int nq = m->nq, nnu = m->nnu, nx = nq + nnu, ntau = m->ntau, nw = m->nwheel, nc = m->nc;
        int big = nx > nc ? nx : nc;
        double p[m->nparam + 1], x[nx], tau[ntau + 1], qdot[nq], nudot[nnu], dphi[m->nsteer + nw];
        double r[big * big + nx * (ntau + 1) + 1], g[big * big + nx * (ntau + 1) + 1];
        check_set set = {.n = 0};
        m->params_default(p);
        for (int pass = 0; pass < 2; pass++) {
            mc_rng rng;
            mc_rng_seed(&rng, SEED);
            for (int i = 0; i < MC_SAMPLES; i++) {
                mc_random_state(m, &rng, x);
                mc_random_tau(m, &rng, tau);
                for (int j = 0; j < nq; j++) qdot[j] = mc_uniform(&rng, -1, 1);
                for (int j = 0; j < nnu; j++) nudot[j] = mc_uniform(&rng, -1, 1);
                for (int j = 0; j < m->nsteer + nw; j++) dphi[j] = mc_uniform(&rng, -20, 20);
                const double *q = x, *nu = x + nq;
                amplification amp = amplification_at(m, q, p);
                int compared = 0;
                /* Each function the baked file has must be one the regular file has. */
#define SAME(fn, n, a, called_ops, regular_call, baked_call)              \
    if (f->fn) {                                                          \
        assert_non_null(m->fn);                                           \
        int c = check_index(&set, m->name, #fn, b->ops.fn + (called_ops)); \
        set.c[c].sample = i;                                \
        regular_call;                                       \
        baked_call;                                         \
        compare(&set, c, pass, (n), g, r, (a));             \
        compared++;                                         \
    }
                SAME(constraint_matrix, nc * nq, 1, 0, m->constraint_matrix(q, p, r), f->constraint_matrix(q, g))
                SAME(null_space, nq * nnu, 1, 0, m->null_space(q, p, r), f->null_space(q, g))
                SAME(velocity_map, nnu * nq, 1, 0, m->velocity_map(q, p, r), f->velocity_map(q, g))
                SAME(mass_matrix, nq * nq, 1, 0, m->mass_matrix(q, p, r), f->mass_matrix(q, g))
                SAME(bias_forces, nq, 1, 0, m->bias_forces(q, qdot, p, r), f->bias_forces(q, qdot, g))
                SAME(joint_forces, nq, 1, 0, m->joint_forces(qdot, tau, p, r), f->joint_forces(qdot, tau, g))
                SAME(reduced_mass, nnu * nnu, 1, 0, m->reduced_mass(q, p, r), f->reduced_mass(q, g))
                SAME(reduced_bias, nnu, 1, 0, m->reduced_bias(q, nu, p, r), f->reduced_bias(q, nu, g))
                SAME(input_map, nnu * ntau, 1, 0, m->input_map(q, p, r), f->input_map(q, g))
                SAME(rhs, nx, amp.rhs, 0, m->rhs(x, tau, p, r), f->rhs(x, tau, g))
                SAME(dynamics, nnu * nnu + nnu + nnu * ntau + nq, 1, 0,
                     m->dynamics(x, p, r, r + nnu * nnu, r + nnu * nnu + nnu, r + nnu * nnu + nnu + nnu * ntau),
                     f->dynamics(x, g, g + nnu * nnu, g + nnu * nnu + nnu, g + nnu * nnu + nnu + nnu * ntau))
                SAME(kinetic_energy, 1, 1, 0, r[0] = m->kinetic_energy(x, p), g[0] = f->kinetic_energy(x))
                SAME(body_twist, 3, 1, 0, m->body_twist(q, nu, p, r), f->body_twist(q, nu, g))
                SAME(steering_angles, m->nsteerable, 1, 0, m->steering_angles(q, p, r), f->steering_angles(q, g))
                SAME(steering_jacobian, m->nsteerable * m->nsteer, 1, 0, m->steering_jacobian(q, p, r),
                     f->steering_jacobian(q, g))
                SAME(constraint_forces, nc, amp.forces, 0, m->constraint_forces(x, tau, p, r), f->constraint_forces(x, tau, g))
                SAME(contact_forces, 2 * nw, amp.forces, b->ops.constraint_forces, m->contact_forces(x, tau, p, r), f->contact_forces(x, tau, g))
                SAME(normal_loads, nw, 1, 0, m->normal_loads(x, nudot, p, r), f->normal_loads(x, nudot, g))
                SAME(inverse_dynamics, ntau, amp.inverse, 0, m->inverse_dynamics(x, nudot, p, r),
                     f->inverse_dynamics(x, nudot, g))
                SAME(rhs_jacobian, nx * nx + nx * ntau, amp.jacobian, 0, m->rhs_jacobian(x, tau, p, r, r + nx * nx),
                     f->rhs_jacobian(x, tau, g, g + nx * nx))
                SAME(wheel_speeds, nw, 1, 0, m->wheel_speeds(x, p, r), f->wheel_speeds(x, g))
                SAME(odometry, nnu, amp.odometry, 0, m->odometry(q, dphi, p, r), f->odometry(q, dphi, g))
#undef SAME
                /* No function of the X list goes unchecked. */
                assert_int_equal(compared, b->listed);
            }
        }
        for (int i = 0; i < set.n; i++) mc_check_report(&set.c[i]);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_baked_equals_regular_at_the_defaults),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
