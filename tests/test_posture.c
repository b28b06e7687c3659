/* test_posture.c: the posture planner and the input-rank test
 * (runtime/plan/plan_posture.c, control_posture.c) on every model of the
 * registry (models/ and tests/models/) at its default parameters. The plan
 * is checked against its own definition and the model's body_twist, the
 * steering against the steering solver's rows, the rates against
 * differences in time, the singularity refusal on a start whose
 * instantaneous centre of rotation lies on a steerable wheel, and the rank
 * test against GSL's SVD. No model is known by name. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include "control_posture.h"
#include "plan_posture.h"
#include "steer.h"
#include "wheel_model.h"

#define PI 3.14159265358979323846
#define TF 4.0

static const double from0[3] = { 0, 0, 0 };
/* The paper's goal and one that turns by 1 rad while it translates. */
static const double goals[2][3] = { { 1.5, -0.4, 0.0 }, { 1.5, -0.4, 1.0 } };

static void config(const ws_model *m, const ws_posture_ref *ref, double q[])
{
    int k;
    for (k = 0; k < m->nq; k++)
        q[k] = 0.0;
    q[0] = ref->pose[0];
    q[1] = ref->pose[1];
    q[2] = ref->pose[2];
    for (k = 0; k < m->nsteer; k++)
        q[m->steer_q[k]] = ref->sigma[k];
}

static int planned_models(void)
{
    int n = 0;
    for (int i = 0; ws_models[i]; i++)
        n += ws_posture_plan_supports(ws_models[i], NULL);
    return n;
}

/* Rest at both ends on the given postures; the velocities nu_r give, through
 * the model's own body_twist, the planned pose rates; the steering keeps
 * every steerable wheel on its centre's velocity. */
static void test_plan_follows_its_definition(void **state)
{
    (void)state;
    assert_true(planned_models() > 0);
    for (int i = 0; ws_models[i]; i++) {
        const ws_model *m = ws_models[i];
        double p[64];
        if (!ws_posture_plan_supports(m, NULL))
            continue;
        m->params_default(p);
        for (int g = 0; g < 2; g++) {
            ws_posture_plan pl;
            ws_posture_ref ref;
            ws_steer st;
            const char *why = "";
            int status = ws_posture_plan_init(&pl, m, p, from0, goals[g], TF, NULL, &why, NULL);
            if (status)
                fail_msg("%s: plan to (%g, %g, %g) refused: %s", m->name, goals[g][0],
                         goals[g][1], goals[g][2], why);
            assert_int_equal(ws_posture_plan_eval(&pl, 0.0, &ref), 0);
            for (int k = 0; k < 3; k++)
                assert_true(fabs(ref.pose[k] - from0[k]) < 1e-15);
            for (int k = 0; k < m->nnu; k++)
                assert_true(ref.nu[k] == 0.0);
            assert_int_equal(ws_posture_plan_eval(&pl, TF + 1.0, &ref), 0);
            for (int k = 0; k < 3; k++)
                assert_true(fabs(ref.pose[k] - goals[g][k]) < 1e-15);
            for (int k = 0; k < m->nnu; k++)
                assert_true(ref.nu[k] == 0.0 && ref.nudot[k] == 0.0);
            if (m->nsteer > 0)
                assert_int_equal(ws_steer_init(&st, m, p), WS_STEER_OK);
            for (int j = 1; j < 40; j++) {
                const double t = TF * j / 40.0;
                double q[WS_POSTURE_MAX_Q], tw[3], want[3], res[WS_STEER_MAX];
                assert_int_equal(ws_posture_plan_eval(&pl, t, &ref), 0);
                config(m, &ref, q);
                m->body_twist(q, ref.nu, p, tw);
                want[0] = cos(ref.pose[2]) * ref.rate[0] + sin(ref.pose[2]) * ref.rate[1];
                want[1] = -sin(ref.pose[2]) * ref.rate[0] + cos(ref.pose[2]) * ref.rate[1];
                want[2] = ref.rate[2];
                /* A least-squares solve of a regular 3 x delta_m system and
                 * one body_twist: rounding, ~1e-15 of the speed (<= 1 m/s). */
                for (int k = 0; k < 3; k++)
                    if (!(fabs(tw[k] - want[k]) < 1e-12))
                        fail_msg("%s: t = %g: twist[%d] %.17g from nu_r, %.17g planned",
                                 m->name, t, k, tw[k], want[k]);
                if (m->nsteer > 0) {
                    assert_int_equal(ws_steer_residual(&st, ref.sigma, tw, res), WS_STEER_OK);
                    /* The solver's own stopping bound (steer.h: 1e-12 sines). */
                    for (int k = 0; k < m->nsteerable; k++)
                        if (!(fabs(res[k]) < 1e-10))
                            fail_msg("%s: t = %g: steerable wheel %d is %.3g rad off its "
                                     "centre's velocity", m->name, t, k, asin(res[k]));
                }
            }
        }
    }
}

/* nudot_r and zeta_r against central differences in time of nu_r and
 * sigma_r, step 1e-4 s: truncation ~h^2 |nu'''| / 6 below 1e-8 for these
 * 4 s plans, rounding ~1e-16 / h ~ 1e-12; 1e-6 of the peak bounds both with
 * a margin of 100 while a wrong term is of order 1. */
static void test_rates_match_differences(void **state)
{
    const double h = 1e-4;
    (void)state;
    for (int i = 0; ws_models[i]; i++) {
        const ws_model *m = ws_models[i];
        const int dm = m->nnu - m->nsteer;
        double p[64];
        ws_posture_plan pl;
        if (!ws_posture_plan_supports(m, NULL))
            continue;
        m->params_default(p);
        assert_int_equal(ws_posture_plan_init(&pl, m, p, from0, goals[1], TF, NULL, NULL, NULL), 0);
        for (int j = 1; j < 40; j++) {
            const double t = TF * (j + 0.37) / 41.0;
            ws_posture_ref r0, rm, rp;
            assert_int_equal(ws_posture_plan_eval(&pl, t, &r0), 0);
            assert_int_equal(ws_posture_plan_eval(&pl, t - h, &rm), 0);
            assert_int_equal(ws_posture_plan_eval(&pl, t + h, &rp), 0);
            for (int k = 0; k < m->nnu; k++) {
                const double d = (rp.nu[k] - rm.nu[k]) / (2 * h);
                if (!(fabs(d - r0.nudot[k]) < 1e-6 * (1.0 + fabs(r0.nudot[k]))))
                    fail_msg("%s: t = %g: d%s/dt %.12g planned, %.12g by differences",
                             m->name, t, m->nu_names[k], r0.nudot[k], d);
            }
            for (int k = 0; k < m->nsteer; k++) {
                const double d = (rp.sigma[k] - rm.sigma[k]) / (2 * h);
                if (!(fabs(d - r0.nu[dm + k]) < 1e-6 * (1.0 + fabs(r0.nu[dm + k]))))
                    fail_msg("%s: t = %g: steering rate %.12g planned, %.12g by differences",
                             m->name, t, r0.nu[dm + k], d);
            }
        }
    }
}

/* A plan whose instantaneous centre of rotation is a steerable wheel's
 * centre: w(s) = (R(theta(s))^T dp, dtheta) with R(theta(s))^T dp =
 * dtheta (y_k, -x_k) leaves that wheel's centre at rest, so its steering is
 * undefined. At the start (s = 0), and half-way (s = 1/2, which the
 * symmetric timing law reaches at tf/2): the refusal names the time, to
 * within the grid's detection band (the wheel's speed below 1e-3 of the
 * platform's: |s - 1/2| < ~1e-3, far inside 1 % of tf). */
static void test_icr_on_a_steerable_wheel_is_refused(void **state)
{
    (void)state;
    for (int i = 0; ws_models[i]; i++) {
        const ws_model *m = ws_models[i];
        double p[64], geo[WS_WHEEL_NGEO * WS_POSTURE_MAX_WHEEL];
        if (!ws_posture_plan_supports(m, NULL) || m->nsteer == 0)
            continue;
        m->params_default(p);
        m->wheel_geometry(p, geo);
        for (int w = 0; w < m->nwheel; w++) {
            const double *g = geo + WS_WHEEL_NGEO * w;
            const double to[3] = { 0.5 * g[WS_WHEEL_Y], -0.5 * g[WS_WHEEL_X], 0.5 };
            ws_posture_plan pl;
            const char *why = NULL;
            double where = -1.0;
            if (m->wheel_type[w] != WS_WHEEL_STEERABLE)
                continue;
            assert_int_equal(ws_posture_plan_init(&pl, m, p, from0, to, TF, NULL, &why, &where),
                             GSL_ESING);
            assert_non_null(why);
            assert_true(strstr(why, "instantaneous centre") != NULL);
            assert_true(where == 0.0);
            assert_int_equal(pl.singular_wheel, w);
            {
                /* dp = dtheta R(theta*) (y_k, -x_k) at theta* = 0.5 dtheta = 0.25. */
                const double th = 0.25, dth = 0.5, yk = g[WS_WHEEL_Y], xk = g[WS_WHEEL_X];
                const double mid[3] = { dth * (cos(th) * yk + sin(th) * xk),
                                        dth * (sin(th) * yk - cos(th) * xk), dth };
                assert_int_equal(ws_posture_plan_init(&pl, m, p, from0, mid, TF, NULL, &why,
                                                      &where), GSL_ESING);
                if (!(fabs(where - 0.5 * TF) < 0.01 * TF))
                    fail_msg("%s: the ICR crosses wheel %d at t = %g s, reported at %g s",
                             m->name, w, 0.5 * TF, where);
                assert_int_equal(pl.singular_wheel, w);
            }
        }
    }
}

/* The rank E(q) has at q = 0 (steering straight, castors at 0) by GSL's SVD,
 * and whether ws_posture_unreached agrees: -1 exactly for rank nnu, else the
 * index of a velocity. Fewer inputs than velocities is rank below nnu. */
static void test_rank_refusal_matches_the_svd(void **state)
{
    (void)state;
    for (int i = 0; ws_models[i]; i++) {
        const ws_model *m = ws_models[i];
        const int n = m->nnu, nt = m->ntau;
        double p[64], q[WS_POSTURE_MAX_Q] = { 0 }, E[WS_POSTURE_MAX_NU * 16];
        int rank = 0, got;
        if (n > WS_POSTURE_MAX_NU || nt > 16 || m->nq > WS_POSTURE_MAX_Q)
            continue;
        m->params_default(p);
        m->input_map(q, p, E);
        if (nt >= n) {
            /* E^T (nt x n) = U S V^T: rank = singular values above 1e-6 of the largest. */
            gsl_matrix *A = gsl_matrix_alloc((size_t)nt, (size_t)n);
            gsl_matrix *V = gsl_matrix_alloc((size_t)n, (size_t)n);
            gsl_vector *S = gsl_vector_alloc((size_t)n), *work = gsl_vector_alloc((size_t)n);
            for (int r = 0; r < nt; r++)
                for (int c = 0; c < n; c++)
                    gsl_matrix_set(A, (size_t)r, (size_t)c, E[c * nt + r]);
            gsl_linalg_SV_decomp(A, V, S, work);
            for (int k = 0; k < n; k++)
                rank += gsl_vector_get(S, (size_t)k) > 1e-6 * gsl_vector_get(S, 0);
            gsl_matrix_free(A);
            gsl_matrix_free(V);
            gsl_vector_free(S);
            gsl_vector_free(work);
        }
        got = ws_posture_unreached(m, p, q);
        if (rank == n)
            assert_int_equal(got, -1);
        else {
            if (!(got >= 0 && got < n))
                fail_msg("%s: E has rank %d < %d, but the test says %d", m->name, rank, n, got);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_plan_follows_its_definition),
        cmocka_unit_test(test_rates_match_differences),
        cmocka_unit_test(test_icr_on_a_steerable_wheel_is_refused),
        cmocka_unit_test(test_rank_refusal_matches_the_svd),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
