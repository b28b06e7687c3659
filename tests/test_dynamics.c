/* test_dynamics.c: the shared evaluation of the reduced dynamics, on every
 * model of the registry (models/ and tests/models/), at MC_SAMPLES random
 * parameters, states, inputs and accelerations:
 *   - the generated dynamics() gives the H, h and E that reduced_mass,
 *     reduced_bias and input_map give, and qdot = S nu;
 *   - ws_dynamics_nudot solves H nudot = E tau - h (the plant's rhs);
 *   - ws_computed_torque gives E^+ (H a + h), against an SVD solve;
 *   - the descriptor's reduced_mass_constant and input_map_constant hold,
 *     and the solves with a cache of their factors (ws_dynamics_cache) agree
 *     with the same references while the parameters change in place under
 *     the cache at every sample: a stale factorisation fails them.
 * Tolerances are stated with each check. */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include <cmocka.h>

#include "dynamics.h"
#include "model_check.h"

#define SEED 0x44594e414d494353ULL /* "DYNAMICS" */

/* The largest |entry| of v[n] into *size. */
static void grow(double *size, int n, const double *v)
{
    for (int i = 0; i < n; i++) *size = fmax(*size, fabs(v[i]));
}

/* dynamics() evaluates the very expressions that reduced_mass, reduced_bias,
 * input_map and rhs's qdot rows print, in one function whose CSE shares
 * subexpressions across the four outputs: the two differ only in rounding,
 * each a straight-line evaluation of a few dozen operations rounding by at
 * most an ulp of the size of its terms. The size is the output's largest
 * |entry| over all samples, which bounds its terms also where an entry
 * cancels (h vanishes with nu); MC_ROUNDOFF (450 eps) of it covers the
 * rounding, while a wrong or missing term is off at order 1. */
static void test_dynamics_equals_the_separate_functions(void **state)
{
    (void)state;
    for (int k = 0; ws_models[k]; k++) {
        const ws_model *m = ws_models[k];
        if (!m->dynamics) continue;
        const int nq = m->nq, nnu = m->nnu, nt = m->ntau;
        const int n[4] = {nnu * nnu, nnu, nnu * nt, nq};
        static const char *const what[4] = {"dynamics H", "dynamics h", "dynamics E", "dynamics qdot"};
        mc_sample *s = mc_sample_new(m);
        assert_non_null(s);
        double size[4] = {0, 0, 0, 0};
        mc_check c[4];
        for (int j = 0; j < 4; j++) mc_check_begin(&c[j], m->name, what[j], MC_ROUNDOFF);
        for (int pass = 0; pass < 2; pass++) {
            mc_rng rng;
            mc_rng_seed(&rng, SEED);
            for (int i = 0; i < MC_SAMPLES; i++) {
                double H[nnu * nnu], h[nnu], E[nnu * nt + 1], qd[nq];
                mc_sample_draw(s, &rng);
                m->dynamics(s->x, s->p, H, h, E, qd);
                const double *got[4] = {H, h, E, qd}, *want[4] = {s->H, s->h, s->E, s->qdot};
                for (int j = 0; j < 4; j++) {
                    if (pass == 0) {
                        grow(&size[j], n[j], want[j]);
                        continue;
                    }
                    c[j].sample = i;
                    for (int e = 0; e < n[j]; e++) mc_expect(&c[j], e, 0, got[j][e], want[j][e], size[j]);
                }
            }
        }
        for (int j = 0; j < 4; j++) mc_check_report(&c[j]);
        mc_sample_free(s);
    }
}

/* ws_dynamics_nudot against model_check's reference solve of the same
 * system, within MC_ROUNDOFF of Skeel's componentwise error scale
 * (mc_reference_nudot): the bound of any backward-stable solve with H. */
static void nudot_check(int cached)
{
    int remade = 0;
    for (int k = 0; ws_models[k]; k++) {
        const ws_model *m = ws_models[k];
        if (!m->dynamics) continue;
        const int nq = m->nq, nnu = m->nnu, nt = m->ntau;
        mc_sample *s = mc_sample_new(m);
        assert_non_null(s);
        double cache_p[m->nparam + 1];
        ws_dynamics_cache cache;
        ws_dynamics_cache_init(&cache, cache_p);
        mc_check c;
        mc_check_begin(&c, m->name, cached ? "ws_dynamics_nudot, cached" : "ws_dynamics_nudot", MC_ROUNDOFF);
        mc_rng rng;
        mc_rng_seed(&rng, SEED);
        for (int i = 0; i < MC_SAMPLES; i++) {
            double H[nnu * nnu], h[nnu], E[nnu * nt + 1], qd[nq], nudot[nnu], want[nnu], scale[nnu];
            mc_sample_draw(s, &rng);   /* new parameters in the same s->p */
            m->dynamics(s->x, s->p, H, h, E, qd);
            const ws_dynamics d = {s->p, H, h, E, qd, cached ? ws_dynamics_cache_at(&cache, m, s->p, H, E) : NULL};
            assert_int_equal(ws_dynamics_nudot(m, &d, s->tau, nudot), 0);
            assert_int_equal(mc_reference_nudot(s, want, scale), 0);
            c.sample = i;
            for (int j = 0; j < nnu; j++) mc_expect(&c, j, 0, nudot[j], want[j], scale[j]);
            if (i > 0 && d.cache && d.cache->h_const) remade++;
        }
        mc_check_report(&c);
        mc_sample_free(s);
    }
    /* Not vacuous: some model's H is constant, its factors remade often. */
    if (cached) assert_true(remade > 0);
}

static void test_nudot_solves_the_reduced_equations(void **state)
{
    (void)state;
    nudot_check(0);
}

/* The same with one cache per model while its parameters change under it. */
static void test_cached_nudot_follows_the_parameters(void **state)
{
    (void)state;
    nudot_check(1);
}

/* The least-norm solution of E tau = y (E is nnu x ntau, ntau >= nnu, full
 * row rank) by GSL's SVD of E^T = U S V^T: tau = U S^-1 V^T y; *cond is
 * S_max / S_min. */
static void svd_least_norm(int n, int nt, const double *E, const double *y, double *tau, double *cond)
{
    double u[nt * n], v[n * n], sv[n], work[n], z[n];
    for (int i = 0; i < n; i++)
        for (int k = 0; k < nt; k++) u[k * n + i] = E[i * nt + k];
    gsl_matrix_view U = gsl_matrix_view_array(u, (size_t)nt, (size_t)n), V = gsl_matrix_view_array(v, (size_t)n, (size_t)n);
    gsl_vector_view S = gsl_vector_view_array(sv, (size_t)n), W = gsl_vector_view_array(work, (size_t)n);
    assert_int_equal(gsl_linalg_SV_decomp(&U.matrix, &V.matrix, &S.vector, &W.vector), 0);
    for (int j = 0; j < n; j++) {
        double acc = 0;
        for (int i = 0; i < n; i++) acc += v[i * n + j] * y[i];
        z[j] = acc / sv[j];
    }
    for (int k = 0; k < nt; k++) {
        double acc = 0;
        for (int j = 0; j < n; j++) acc += u[k * n + j] * z[j];
        tau[k] = acc;
    }
    *cond = sv[0] / sv[n - 1];
}

/* ws_computed_torque against the SVD's least-norm solution. The least-norm
 * solution of a consistent system moves by about cond(E) times a relative
 * perturbation of E and y; the normal equations E E^T z = y that the
 * over-actuated branch solves square that. So the bound is MC_ROUNDOFF
 * cond(E)^2 max|tau| (an overestimate for the square branch's LU), with y's
 * own rounding, |H||a| + |h|, carried through E^+ at the same cond(E)^2.
 * Models whose inputs do not reach every velocity (ntau < nnu, or E of
 * lower rank) have no computed torque: the function refuses them. */
static void torque_check(int cached)
{
    int total = 0, remade = 0;
    for (int k = 0; ws_models[k]; k++) {
        const ws_model *m = ws_models[k];
        if (!m->dynamics) continue;
        const int nq = m->nq, nnu = m->nnu, nt = m->ntau;
        mc_sample *s = mc_sample_new(m);
        assert_non_null(s);
        double cache_p[m->nparam + 1];
        ws_dynamics_cache cache;
        ws_dynamics_cache_init(&cache, cache_p);
        mc_check c;
        mc_check_begin(&c, m->name, cached ? "ws_dynamics_torque, cached" : "ws_computed_torque", MC_ROUNDOFF);
        mc_rng rng;
        mc_rng_seed(&rng, SEED);
        int solved = 0;
        for (int i = 0; i < MC_SAMPLES; i++) {
            double H[nnu * nnu], h[nnu], E[nnu * nt + 1], qd[nq], a[nnu], y[nnu], tau[nt + 1], want[nt + 1], cond;
            mc_sample_draw(s, &rng);
            for (int j = 0; j < nnu; j++) a[j] = mc_uniform(&rng, -1, 1);
            m->dynamics(s->x, s->p, H, h, E, qd);
            const ws_dynamics d = {s->p, H, h, E, qd, ws_dynamics_cache_at(&cache, m, s->p, H, E)};
            int status = cached ? ws_dynamics_torque(m, &d, a, tau) : ws_computed_torque(nnu, nt, H, h, E, a, tau);
            if (nt < nnu) {
                assert_int_equal(status, GSL_EINVAL);
                continue;
            }
            for (int j = 0; j < nnu; j++) {
                y[j] = h[j];
                for (int l = 0; l < nnu; l++) y[j] += H[j * nnu + l] * a[l];
            }
            svd_least_norm(nnu, nt, E, y, want, &cond);
            /* Beyond 1e6 the squared condition leaves no digit to compare,
             * and ws_computed_torque may call E singular; an E of lower rank
             * (an input-less steering: a zero row) it must call singular. */
            if (!(cond < 1e6)) {
                if (!(cond < 1e15)) assert_int_equal(status, GSL_ESING);
                continue;
            }
            assert_int_equal(status, 0);
            double size = 0;
            grow(&size, nt, want);
            c.sample = i;
            for (int j = 0; j < nt; j++) mc_expect_sized(&c, j, 0, tau[j], want[j], size * cond * cond, size);
            solved++;
            if (i > 0 && d.cache && d.cache->e_const) remade++;
        }
        mc_check_report(&c);
        total += solved;
        mc_sample_free(s);
    }
    /* Not vacuous: most models' E is square or wide and well conditioned,
     * and some model's E is constant, its factors remade often. */
    assert_true(total > 5 * MC_SAMPLES);
    if (cached) assert_true(remade > 0);
}

static void test_computed_torque_is_the_least_norm_solution(void **state)
{
    (void)state;
    torque_check(0);
}

/* The same through ws_dynamics_torque with one cache per model while its
 * parameters change under it. */
static void test_cached_torque_follows_the_parameters(void **state)
{
    (void)state;
    torque_check(1);
}

/* A model whose descriptor calls H or E constant gives the same entries at
 * every state for the same parameters: the very operations on the same
 * parameter values, so equal to the bit. */
static void test_constant_parts_do_not_depend_on_the_state(void **state)
{
    int constant = 0;
    (void)state;
    for (int k = 0; ws_models[k]; k++) {
        const ws_model *m = ws_models[k];
        if (!m->dynamics || !(m->reduced_mass_constant || m->input_map_constant)) continue;
        const int nq = m->nq, nx = m->nq + m->nnu, nnu = m->nnu, nt = m->ntau;
        mc_sample *s = mc_sample_new(m);
        assert_non_null(s);
        mc_rng rng;
        mc_rng_seed(&rng, SEED);
        double p[m->nparam + 1], H0[nnu * nnu], h[nnu], E0[nnu * nt + 1], qd[nq], H[nnu * nnu], E[nnu * nt + 1];
        mc_sample_draw(s, &rng);
        for (int j = 0; j < m->nparam; j++) p[j] = s->p[j];
        m->dynamics(s->x, p, H0, h, E0, qd);
        for (int i = 1; i < MC_SAMPLES; i++) {
            mc_sample_draw(s, &rng);   /* a new state; p stays */
            double x[nx];
            for (int j = 0; j < nx; j++) x[j] = s->x[j];
            m->dynamics(x, p, H, h, E, qd);
            if (m->reduced_mass_constant)
                for (int j = 0; j < nnu * nnu; j++) assert_true(H[j] == H0[j]);
            if (m->input_map_constant)
                for (int j = 0; j < nnu * nt; j++) assert_true(E[j] == E0[j]);
        }
        constant++;
        mc_sample_free(s);
    }
    assert_true(constant > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dynamics_equals_the_separate_functions),
        cmocka_unit_test(test_nudot_solves_the_reduced_equations),
        cmocka_unit_test(test_computed_torque_is_the_least_norm_solution),
        cmocka_unit_test(test_cached_nudot_follows_the_parameters),
        cmocka_unit_test(test_cached_torque_follows_the_parameters),
        cmocka_unit_test(test_constant_parts_do_not_depend_on_the_state),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
