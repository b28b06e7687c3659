/* test_car.c: the planner and the controller of Campion class (1,1)
 * (runtime/plan/plan.c, runtime/control/control.c) on every model of that class in the
 * registry (models/ and tests/models/), at its default parameters. The
 * reference is checked against the model's own kinematics (body_twist) and
 * against differences of itself in time; the torque law against the
 * model's own H, h and E. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>
#include <gsl/gsl_errno.h>

#include "control.h"
#include "plan.h"

#define SAMPLES 200
#define TF 4.0
#define MAX_N 64
#define FOR_EACH_CAR(m) \
    for (const ws_model *const *mp_ = ws_models; (m = *mp_) != NULL; mp_++) \
        if (m->mobility_degree == 1 && m->steer_degree == 1)
/* The cars whose every steering coordinate an input drives: the controller's. */
#define FOR_EACH_STEERED_CAR(m) FOR_EACH_CAR(m) if (ws_control_passive_steering(m) < 0)

/* The paper's goal and the one that turns by 1 rad. */
static const double from[3] = { 0, 0, 0 };
static const double goals[2][3] = { { 1.5, -0.4, 0 }, { 1.5, -0.4, 1.0 } };

/* Non-zero: plan_for plans straight ends (plan_path.h) instead of the cubic. */
static int straight;

static void plan_for(const ws_model *m, double p[], ws_plan *pl, int goal)
{
    int status;
    m->params_default(p);
    status = ws_plan_init_ends(pl, m, p, from, goals[goal], TF, hypot(1.5, 0.4), straight);
    if (status)
        fail_msg("%s: plan refused (%d): %s", m->name, status, pl->why);
    assert_true(pl->ax.steered);
}

/* x = [q; nu] on the reference at t: posture, steering, nu; the castors'
 * and wheels' angles (which the law does not read) at 0. */
static void state_on_reference(const ws_model *m, const ws_plan *pl, double t, double x[], ws_ref *r,
                               double nudot[])
{
    memset(x, 0, sizeof(double) * (size_t)(m->nq + m->nnu));
    ws_plan_eval(pl, t, r);
    assert_int_equal(r->steer_status, 0);
    x[0] = r->x;
    x[1] = r->y;
    x[2] = r->theta;
    ws_plan_model_steer(pl, m, r, x);
    ws_plan_model_nu(pl, r, x + m->nq, nudot);
}

/* The model's body twist at the reference steering and velocities is the
 * planned one, (v f + omega (c_y, -c_x), omega), and omega = v kappa. The
 * two sides are a few rounded products amplified by tan of the steering
 * (at most 1 / 0.05 = 20 by WS_PLAN_MIN_ROW_COS): 1e-12 of the twist. */
static void test_the_reference_twist_is_the_model_s(void **state)
{
    const ws_model *m;
    (void)state;
    FOR_EACH_CAR(m) {
        for (int goal = 0; goal < 2; goal++) {
            double p[MAX_N], x[MAX_N], nudot[2], tw[3], worst = 0.0;
            ws_plan pl;
            plan_for(m, p, &pl, goal);
            for (int i = 1; i < SAMPLES; i++) {
                const double t = TF * i / SAMPLES;
                ws_ref r;
                double want[3], size;
                state_on_reference(m, &pl, t, x, &r, nudot);
                m->body_twist(x, x + m->nq, p, tw);
                want[0] = r.nu[0] * pl.ax.f[0] + r.nu[1] * pl.ax.c[1];
                want[1] = r.nu[0] * pl.ax.f[1] - r.nu[1] * pl.ax.c[0];
                want[2] = r.nu[1];
                size = fabs(r.nu[0]) + fabs(r.nu[1]) * pl.ax.ell;
                for (int k = 0; k < 3; k++)
                    worst = fmax(worst, fabs(tw[k] - want[k]) / size);
                assert_true(fabs(r.nu[0] * r.kappa - r.nu[1]) <= 1e-12 * size / pl.ax.ell);
            }
            if (worst > 1e-12)
                fail_msg("%s goal %d: body twist off the plan by %.3g of its size", m->name, goal, worst);
            printf("%-18s goal %d: body twist matches the plan to %.2e\n", m->name, goal, worst);
        }
    }
}

/* zeta_r and zeta_dot_r against central differences of sigma_r and zeta_r.
 * Step 1e-4 s: truncation h^2 |sigma'''| / 6 < 1e-8 for the few hundred
 * rad/s^3 of these plans, rounding ~1e-13 / 1e-4. zeta_dot_r also carries
 * the smooth ~1e-6 relative error of its curvature difference
 * (WS_PLAN_DKAPPA): 1e-5 of the largest |zeta_dot| bounds both. */
static void test_steering_rates_match_differences(void **state)
{
    const ws_model *m;
    (void)state;
    FOR_EACH_CAR(m) {
        for (int goal = 0; goal < 2; goal++) {
            const double h = 1e-4;
            double p[MAX_N], ez = 0.0, ezd = 0.0, zmax = 0.0, zdmax = 0.0;
            ws_plan pl;
            plan_for(m, p, &pl, goal);
            for (int i = 1; i < SAMPLES; i++) {
                const double t = TF * i / SAMPLES;
                ws_ref r, rp, rm;
                ws_plan_eval(&pl, t, &r);
                ws_plan_eval(&pl, t + h, &rp);
                ws_plan_eval(&pl, t - h, &rm);
                ez = fmax(ez, fabs((rp.sigma - rm.sigma) / (2.0 * h) - r.zeta));
                ezd = fmax(ezd, fabs((rp.zeta - rm.zeta) / (2.0 * h) - r.zetadot));
                zmax = fmax(zmax, fabs(r.zeta));
                zdmax = fmax(zdmax, fabs(r.zetadot));
            }
            if (ez > 1e-5 * zmax || ezd > 1e-5 * zdmax)
                fail_msg("%s goal %d: zeta off by %.3g (max %.3g), zeta_dot by %.3g (max %.3g)",
                         m->name, goal, ez, zmax, ezd, zdmax);
            printf("%-18s goal %d: zeta error %.2e of %.3g rad/s, zeta_dot %.2e of %.3g rad/s^2\n",
                   m->name, goal, ez, zmax, ezd, zdmax);
        }
    }
}

/* At rest at both ends the steering does not move, and the held goal
 * continues the plan's last steering. */
static void test_the_steering_rests_at_the_ends(void **state)
{
    const ws_model *m;
    (void)state;
    FOR_EACH_CAR(m) {
        double p[MAX_N];
        ws_plan pl;
        ws_ref r0, r1, rl;
        plan_for(m, p, &pl, 1);
        ws_plan_eval(&pl, 0.0, &r0);
        ws_plan_eval(&pl, TF, &r1);
        ws_plan_eval(&pl, TF * (1.0 - 1e-9), &rl);
        assert_true(r0.zeta == 0.0 && r0.zetadot == 0.0);
        assert_true(r1.zeta == 0.0 && r1.zetadot == 0.0);
        assert_true(fabs(r1.sigma - rl.sigma) < 1e-6);
        /* Straight ahead is the model's own sigma = 0 branch: the
         * steering never leaves (-pi/2, pi/2) about it on these plans. */
        assert_true(fabs(r0.sigma) < 1.5707963267948966 && fabs(r1.sigma) < 1.5707963267948966);
    }
}

/* Straight ends: the quintic path's reference passes the same checks as
 * the cubic's (its curvature's second derivative has the p'''' term the
 * cubic lacks), and its steering is straight ahead at both ends: kappa is
 * 0 there to the rounding of the path's coefficients, and sigma with it. */
static void test_straight_ends(void **state)
{
    const ws_model *m;
    straight = 1;
    test_the_reference_twist_is_the_model_s(state);
    test_steering_rates_match_differences(state);
    FOR_EACH_CAR(m) {
        for (int goal = 0; goal < 2; goal++) {
            double p[MAX_N];
            ws_plan pl;
            ws_ref r0, r1;
            plan_for(m, p, &pl, goal);
            ws_plan_eval(&pl, 0.0, &r0);
            ws_plan_eval(&pl, TF, &r1);
            if (!(fabs(r0.sigma) < 1e-12 && fabs(r1.sigma) < 1e-12))
                fail_msg("%s goal %d, straight ends: sigma %.3g at the start, %.3g at the goal",
                         m->name, goal, r0.sigma, r1.sigma);
        }
    }
    straight = 0;
}

/* A goal a few centimetres away turned by 3 rad needs a curvature of tens
 * per metre: a steering at which the velocity row is singular. */
static void test_a_sharp_turn_is_refused(void **state)
{
    const ws_model *m;
    (void)state;
    FOR_EACH_CAR(m) {
        static const double sharp[3] = { 0.1, 0.1, 3.0 };
        double p[MAX_N];
        ws_plan pl;
        m->params_default(p);
        assert_int_equal(ws_plan_init(&pl, m, p, from, sharp, TF, hypot(0.1, 0.1)), GSL_ERANGE);
        assert_non_null(strstr(pl.why, m->q_names[m->steer_q[0]]));
        assert_non_null(strstr(pl.why, "singular"));
    }
}

/* E tau = H a + h for the model's own H, h, E at x, where E may be wide
 * (least norm): the residual is rounding of products of size |H||a| + |h|. */
static void assert_generalised_force(const ws_model *m, const double p[], const double x[],
                                     const double tau[], const double a[2])
{
    double H[4], h[2], E[2 * 16];
    assert_true(m->ntau <= 16);
    m->reduced_mass(x, p, H);
    m->reduced_bias(x, x + m->nq, p, h);
    m->input_map(x, p, E);
    for (int i = 0; i < 2; i++) {
        double lhs = 0.0, rhs = h[i], size = fabs(h[i]);
        for (int k = 0; k < m->ntau; k++)
            lhs += E[i * m->ntau + k] * tau[k];
        for (int j = 0; j < 2; j++) {
            rhs += H[2 * i + j] * a[j];
            size += fabs(H[2 * i + j] * a[j]);
        }
        if (!(fabs(lhs - rhs) <= 1e-10 * (size + 1e-300)))
            fail_msg("%s: E tau %.17g, H a + h %.17g", m->name, lhs, rhs);
    }
}

/* On the reference all errors vanish: track is feedforward, and both give
 * the model's inverse dynamics of the planned accelerations. */
static void test_on_the_reference_track_is_the_inverse_dynamics(void **state)
{
    const ws_model *m;
    (void)state;
    FOR_EACH_STEERED_CAR(m) {
        double p[MAX_N], x[MAX_N], nudot[2], tt[16], tf[16];
        ws_plan pl;
        ws_control ct, cf;
        ws_gains g;
        plan_for(m, p, &pl, 1);
        ws_gains_default(&g);
        assert_int_equal(ws_control_init(&ct, WS_CONTROL_TRACK, m, p, &pl, &g, NULL), 0);
        assert_int_equal(ws_control_init(&cf, WS_CONTROL_FEEDFORWARD, m, p, &pl, &g, NULL), 0);
        for (int i = 1; i < 40; i++) {
            const double t = TF * i / 40;
            ws_ref r;
            state_on_reference(m, &pl, t, x, &r, nudot);
            assert_int_equal(ws_control_torque(&ct, t, x, tt), 0);
            assert_int_equal(ws_control_torque(&cf, t, x, tf), 0);
            for (int k = 0; k < m->ntau; k++)
                assert_true(fabs(tt[k] - tf[k]) <= 1e-9 * (1.0 + fabs(tf[k])));
            assert_generalised_force(m, p, x, tt, nudot);
        }
    }
}

/* A steering error alone (the pose on the reference) commands
 * zeta_c = zeta_r - k_sigma e, so the steering acceleration gains
 * -k_v k_sigma e. */
static void test_a_steering_error_is_fed_back(void **state)
{
    const ws_model *m;
    (void)state;
    FOR_EACH_STEERED_CAR(m) {
        const double e = 0.01, t = 1.3;
        double p[MAX_N], x[MAX_N], nudot[2], tau[16], a[2];
        ws_plan pl;
        ws_control c;
        ws_gains g;
        ws_ref r;
        plan_for(m, p, &pl, 0);
        ws_gains_default(&g);
        assert_int_equal(ws_control_init(&c, WS_CONTROL_TRACK, m, p, &pl, &g, NULL), 0);
        state_on_reference(m, &pl, t, x, &r, nudot);
        x[m->steer_q[0]] += e;
        assert_int_equal(ws_control_torque(&c, t, x, tau), 0);
        a[0] = nudot[0];
        a[1] = nudot[1] - g.kv[1] * g.ksigma * e;
        assert_generalised_force(m, p, x, tau, a);
    }
}

/* A model whose steering no input drives is refused by the controller;
 * so is each driven one with its steering motor moved to an undriven
 * wheel's spin (as many inputs as before, but the steering passive). */
static void test_passive_steering_is_refused(void **state)
{
    const ws_model *m;
    (void)state;
    FOR_EACH_CAR(m) {
        if (ws_control_passive_steering(m) >= 0) {
            double p[MAX_N];
            ws_plan pl;
            ws_control c;
            ws_gains g;
            plan_for(m, p, &pl, 0);
            ws_gains_default(&g);
            assert_int_equal(ws_control_passive_steering(m), 0);
            assert_int_equal(ws_control_init(&c, WS_CONTROL_TRACK, m, p, &pl, &g, NULL), GSL_EINVAL);
            printf("%s: passive steering, refused\n", m->name);
        }
    }
    FOR_EACH_STEERED_CAR(m) {
        int driven[16], n = 0;
        ws_model passive = *m;
        double p[MAX_N];
        ws_plan pl;
        ws_control c;
        ws_gains g;
        plan_for(m, p, &pl, 0);
        ws_gains_default(&g);
        int spare = -1;
        for (int i = m->nq - m->nwheel; i < m->nq && spare < 0; i++) {
            int used = 0;
            for (int k = 0; k < m->ntau; k++)
                used |= m->driven_q[k] == i;
            if (!used)
                spare = i;
        }
        if (spare < 0) {
            printf("%s: every wheel is driven; no passive variant to build\n", m->name);
            continue;
        }
        for (int k = 0; k < m->ntau; k++)
            driven[n++] = m->driven_q[k] == m->steer_q[0] ? spare : m->driven_q[k];
        passive.driven_q = driven;
        assert_int_equal(ws_control_passive_steering(&passive), 0);
        assert_int_equal(ws_control_init(&c, WS_CONTROL_TRACK, &passive, p, &pl, &g, NULL), GSL_EINVAL);
        assert_int_equal(ws_control_init(&c, WS_CONTROL_FEEDFORWARD, &passive, p, &pl, &g, NULL), GSL_EINVAL);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_the_reference_twist_is_the_model_s),
        cmocka_unit_test(test_steering_rates_match_differences),
        cmocka_unit_test(test_the_steering_rests_at_the_ends),
        cmocka_unit_test(test_a_sharp_turn_is_refused),
        cmocka_unit_test(test_straight_ends),
        cmocka_unit_test(test_on_the_reference_track_is_the_inverse_dynamics),
        cmocka_unit_test(test_a_steering_error_is_fed_back),
        cmocka_unit_test(test_passive_steering_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
