/* test_lagrange.c: the paper's eq. 2, solved with its multipliers, gives the
 * same accelerations as the reduced eq. 3.
 *
 * At random states and torques we solve
 *     M qdd + V = Q - A^T lambda,    A qdd + Adot qdot = 0
 * (Q = B tau - D, the inputs less the joints' friction and back-EMF)
 * for (qdd, lambda), with Adot by central differences of the generated A, and
 * compare qdd with S nudot + Sdot nu, nudot taken from the generated rhs. A has
 * dependent rows (HILARE's rows 4 and 5 are opposite), so the KKT matrix
 * K = [M A^T; A 0] is singular: only lambda is undetermined, qdd is unique
 * while H = S^T M S is positive definite. A truncated-SVD (pseudo-inverse)
 * solve picks the least-norm lambda and the one qdd. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include "model_check.h"

#define SEED 0x4c414752414e47ULL   /* "LAGRANG" */

/* Singular values below MC_ROUNDOFF * sigma_max are rounding noise: an exactly
 * dependent row leaves one at a few n eps sigma_max (n <= 20 here). The
 * tests assert that exactly the expected number fall below this cut. */
#define RANK_CUT MC_ROUNDOFF

/* SVD of the n x n matrix K (destroyed: it becomes U), into sv and V. */
static void svd(int n, double *K, double *V, double *sv)
{
    double work[n];
    gsl_matrix_view Kv = gsl_matrix_view_array(K, (size_t)n, (size_t)n);
    gsl_matrix_view Vv = gsl_matrix_view_array(V, (size_t)n, (size_t)n);
    gsl_vector_view sv_v = gsl_vector_view_array(sv, (size_t)n);
    gsl_vector_view wv = gsl_vector_view_array(work, (size_t)n);
    assert_int_equal(gsl_linalg_SV_decomp(&Kv.matrix, &Vv.matrix, &sv_v.vector, &wv.vector), 0);
}

/* Singular values (descending) at or below RANK_CUT * sigma_max. */
static int count_negligible(int n, const double *sv)
{
    int k = 0;
    for (int i = 0; i < n; i++)
        k += sv[i] <= RANK_CUT * sv[0];
    return k;
}

/* rank A = nq - nnu: the mobility is the number of independent velocities.
 * GSL's SVD wants rows >= columns, so A^T (nq x nc) is padded with zeros to a
 * square of side max(nq, nc); the padding adds only zero singular values. */
static void test_constraint_rank_is_nq_minus_mobility(void **state)
{
    (void)state;
    assert_non_null(ws_models[0]);
    for (const ws_model *const *mp = ws_models; *mp; mp++) {
        const ws_model *m = *mp;
        int nq = m->nq, nc = m->nc, n = nq > nc ? nq : nc;
        double p[m->nparam], x[nq + m->nnu], A[nc * nq], K[n * n], V[n * n], sv[n];
        double worst_gap = INFINITY;
        mc_rng rng;
        mc_rng_seed(&rng, SEED);
        for (int i = 0; i < MC_SAMPLES; i++) {
            mc_random_params(m, &rng, p);
            mc_random_state(m, &rng, x);
            m->constraint_matrix(x, p, A);
            memset(K, 0, sizeof K);
            for (int r = 0; r < nc; r++)
                for (int c = 0; c < nq; c++)
                    K[c * n + r] = A[r * nq + c];   /* A^T, padded */
            svd(n, K, V, sv);
            /* The padding contributes only zero singular values. */
            int rank = n - count_negligible(n, sv);
            if (rank != nq - m->nnu)
                fail_msg("%s: sample %d: rank A = %d, expected nq - nnu = %d", m->name, i,
                         rank, nq - m->nnu);
            worst_gap = fmin(worst_gap, sv[rank - 1] / sv[0]);
        }
        print_message("%-20s rank A = %d at every sample; smallest kept sigma/sigma_max %.2e "
                      "(cut %.0e)\n", m->name, nq - m->nnu, worst_gap, RANK_CUT);
    }
}

/* The Lagrange-multiplier solve at one sample: qdd (nq) and the 2-norm bound
 * on its error. Errors in the right-hand side b = [B tau - V; -Adot qdot] and
 * in K move the least-norm solution x = K^+ b by at most
 *     (|db|_2 + |dK x|_2) / sigma_min,
 * sigma_min the smallest singular value kept. Here
 *     |db| <= | Adot_err |qdot| |_2        (mc_rate's bound on each entry)
 *           + MC_ROUNDOFF |Vscale|_2        (V's rounding)
 *     |dK x| <= MC_ROUNDOFF (| |K| |x| |_2 + sigma_max |x|_2)
 * (rounding of M and A, and the backward error of the SVD solve). The same
 * bound holds for the whole solution x = (qdd, lambda), and lambda, when not
 * NULL, receives its least-norm multipliers (nc). */
static void lagrange_solve(const mc_sample *s, double qdd[], double lambda[], double *bound)
{
    const ws_model *m = s->m;
    int nq = m->nq, nc = m->nc, n = nq + nc;
    double K[n * n], U[n * n], V[n * n], sv[n], b[n], y[n], x[n];
    double Adot[nc * nq], Adot_err[nc * nq], Adq[nc], Adq_err[nc], qd_abs[nq], Kx[n], Kx_abs[n];

    memset(K, 0, sizeof K);
    for (int i = 0; i < nq; i++)
        for (int j = 0; j < nq; j++)
            K[i * n + j] = s->M[i * nq + j];
    for (int r = 0; r < nc; r++)
        for (int c = 0; c < nq; c++)
            K[(nq + r) * n + c] = K[c * n + nq + r] = s->A[r * nq + c];

    mc_rate(m, m->constraint_matrix, nc, nq, s->q, s->qdot, s->p, Adot, Adot_err);
    mc_mul(nc, nq, 1, Adot, 0, s->qdot, Adq, NULL);
    mc_abs(nq, s->qdot, qd_abs);
    mc_mul(nc, nq, 1, Adot_err, 0, qd_abs, Adq_err, NULL);
    for (int i = 0; i < nq; i++)
        b[i] = s->Q[i] - s->V[i];
    for (int r = 0; r < nc; r++)
        b[nq + r] = -Adq[r];

    memcpy(U, K, sizeof K);
    svd(n, U, V, sv);
    /* Only lambda's directions (A^T mu = 0) may be negligible: nc - rank A. */
    assert_int_equal(count_negligible(n, sv), nc - (nq - m->nnu));

    /* x = V diag(1/sv, kept only) U^T b */
    int kept = n - count_negligible(n, sv);
    for (int k = 0; k < n; k++) {
        double t = 0.0;
        if (k < kept)
            for (int i = 0; i < n; i++)
                t += U[i * n + k] * b[i];
        y[k] = k < kept ? t / sv[k] : 0.0;
    }
    mc_mul(n, n, 1, V, 0, y, x, NULL);
    memcpy(qdd, x, sizeof(double) * (size_t)nq);
    if (lambda)
        memcpy(lambda, x + nq, sizeof(double) * (size_t)nc);

    mc_mul(n, n, 1, K, 0, x, Kx, Kx_abs);
    double db = mc_norm2(nc, Adq_err) + MC_ROUNDOFF * mc_norm2(nq, s->Vscale);
    double dKx = MC_ROUNDOFF * (mc_norm2(n, Kx_abs) + sv[0] * mc_norm2(n, x));
    *bound = (db + dKx) / sv[kept - 1];
}

/* The reduced form: qdd = S nudot + Sdot nu, nudot from the generated rhs, and
 * the 2-norm bound on its error: Sdot's differencing, Sdot_err |nu|; nudot's
 * error (mc_reference_nudot's scale) through |S|; and the rounding of the
 * products. */
static void reduced_qdd(const mc_sample *s, double qdd[], double *bound)
{
    const ws_model *m = s->m;
    int nq = m->nq, nnu = m->nnu;
    const double *nudot = s->xdot + nq;
    double Sn[nq], Sn_abs[nq], Sdn[nq], Sdn_abs[nq], ref[nnu], scale[nnu], Sa[nq * nnu];
    double dS[nq], round[nq], nu_abs[nnu], fd[nq];

    assert_int_equal(mc_reference_nudot(s, ref, scale), 0);
    mc_mul(nq, nnu, 1, s->S, 0, nudot, Sn, Sn_abs);
    mc_mul(nq, nnu, 1, s->Sdot, 0, s->nu, Sdn, Sdn_abs);
    mc_abs(nq * nnu, s->S, Sa);
    mc_mul(nq, nnu, 1, Sa, 0, scale, dS, NULL);
    mc_abs(nnu, s->nu, nu_abs);
    mc_mul(nq, nnu, 1, s->Sdot_err, 0, nu_abs, fd, NULL);
    for (int i = 0; i < nq; i++) {
        qdd[i] = Sn[i] + Sdn[i];
        round[i] = Sn_abs[i] + Sdn_abs[i] + dS[i];
    }
    *bound = mc_norm2(nq, fd) + MC_ROUNDOFF * mc_norm2(nq, round);
}

static void test_lagrange_multiplier_form_matches_reduced_equations(void **state)
{
    (void)state;
    assert_non_null(ws_models[0]);
    for (const ws_model *const *mp = ws_models; *mp; mp++) {
        const ws_model *m = *mp;
        int nq = m->nq;
        double q_kkt[nq], q_red[nq], diff[nq], b_kkt, b_red;
        double worst_ratio = 0.0, worst_rel = 0.0;
        mc_rng rng;
        mc_sample *s = mc_sample_new(m);
        assert_non_null(s);
        mc_rng_seed(&rng, SEED);
        for (int i = 0; i < MC_SAMPLES; i++) {
            mc_sample_draw(s, &rng);
            lagrange_solve(s, q_kkt, NULL, &b_kkt);
            reduced_qdd(s, q_red, &b_red);
            for (int k = 0; k < nq; k++)
                diff[k] = q_kkt[k] - q_red[k];
            double err = mc_norm2(nq, diff), bound = b_kkt + b_red;
            if (!(err <= bound))
                fail_msg("%s: sample %d: |qdd_lagrange - qdd_reduced| = %.3g > bound %.3g "
                         "(|qdd| = %.3g)", m->name, i, err, bound, mc_norm2(nq, q_red));
            worst_ratio = fmax(worst_ratio, err / bound);
            worst_rel = fmax(worst_rel, err / mc_norm2(nq, q_red));
        }
        print_message("%-20s qdd: worst |diff|/|qdd| %.2e, worst |diff|/bound %.2e\n", m->name,
                      worst_rel, worst_ratio);
        mc_sample_free(s);
    }
}

/* The generated constraint_forces against the KKT solve: the pseudo-inverse
 * gives the least-norm x = (qdd, lambda), and since qdd is unique its lambda
 * is the least-norm lambda, the one the generator documents. So the two agree
 * outright, not only up to the null space of A^T, within the KKT solve's
 * 2-norm bound plus the rounding of the generated lambda (MC_ROUNDOFF of its
 * size: a few hundred straight-line operations). */
static void test_constraint_forces_match_the_kkt_multipliers(void **state)
{
    (void)state;
    assert_non_null(ws_models[0]);
    for (const ws_model *const *mp = ws_models; *mp; mp++) {
        const ws_model *m = *mp;
        if (!m->constraint_forces) {
            print_message("%-20s has no constraint_forces (see its report)\n", m->name);
            continue;
        }
        int nq = m->nq, nc = m->nc;
        double qdd[nq], l_kkt[nc], l_gen[nc], diff[nc], b_kkt, worst_ratio = 0.0, worst_rel = 0.0;
        mc_rng rng;
        mc_sample *s = mc_sample_new(m);
        assert_non_null(s);
        mc_rng_seed(&rng, SEED + 1);
        for (int i = 0; i < MC_SAMPLES; i++) {
            mc_sample_draw(s, &rng);
            lagrange_solve(s, qdd, l_kkt, &b_kkt);
            m->constraint_forces(s->x, s->tau, s->p, l_gen);
            for (int k = 0; k < nc; k++)
                diff[k] = l_gen[k] - l_kkt[k];
            double err = mc_norm2(nc, diff), size = mc_norm2(nc, l_gen);
            double bound = b_kkt + MC_ROUNDOFF * size;
            if (!(err <= bound))
                fail_msg("%s: sample %d: |lambda - lambda_kkt| = %.3g > bound %.3g (|lambda| = %.3g)",
                         m->name, i, err, bound, size);
            worst_ratio = fmax(worst_ratio, err / bound);
            if (size > 0)
                worst_rel = fmax(worst_rel, err / size);
        }
        print_message("%-20s lambda vs KKT: worst |diff|/|lambda| %.2e, worst |diff|/bound %.2e\n",
                      m->name, worst_rel, worst_ratio);
        mc_sample_free(s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_constraint_rank_is_nq_minus_mobility),
        cmocka_unit_test(test_lagrange_multiplier_form_matches_reduced_equations),
        cmocka_unit_test(test_constraint_forces_match_the_kkt_multipliers),
    };
    /* GSL failures come back as status codes, which the tests assert on. */
    gsl_set_error_handler_off();
    return cmocka_run_group_tests(tests, NULL, NULL);
}
