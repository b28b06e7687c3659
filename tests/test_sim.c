/* test_sim.c: the integration loop (runtime/sim/sim.c) on the closed-form
 * unicycle test model: output timing, the zero-order hold, the energy
 * balance, and every way a run can stop early. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>
#include <cmocka.h>
#include <gsl/gsl_errno.h>

#include "control.h"
#include "plan.h"
#include "sim.h"

extern const ws_model unicycle_model;

#define MAX_ROWS 2048

/* Every row delivered, copied. */
typedef struct rows {
    int n, fail_at;   /* fail_at >= 0: the callback fails on that row */
    double t[MAX_ROWS], x[MAX_ROWS][7], qdot[MAX_ROWS][5], tau[MAX_ROWS][2];
    double energy[MAX_ROWS], work[MAX_ROWS];
} rows;

static int collect(void *ctx, const ws_sim_row *row)
{
    rows *r = ctx;
    if (r->n == r->fail_at)
        return -7;
    assert_true(r->n < MAX_ROWS);
    r->t[r->n] = row->t;
    memcpy(r->x[r->n], row->x, sizeof r->x[0]);
    memcpy(r->qdot[r->n], row->qdot, sizeof r->qdot[0]);
    memcpy(r->tau[r->n], row->tau, sizeof r->tau[0]);
    r->energy[r->n] = row->energy;
    r->work[r->n] = row->work;
    r->n++;
    return 0;
}

static rows R;   /* large: static, reset by each test */
static double p[3];
static const double torque[2] = { 0.3, 0.1 };
static const double rest[7] = { 0, 0, 0, 0, 0, 0, 0 };

static ws_torque_law law;   /* the latest config's, freed by the next */

/* c's torque law, with plan (or none), as cfg's torque. */
static void use_law(ws_sim_config *cfg, const ws_control *c, const ws_plan *plan)
{
    ws_gains g;
    ws_gains_default(&g);
    ws_torque_law_free(&law);
    assert_int_equal(ws_control_law(&law, c, plan, p, &g), 0);
    cfg->torque = law.torque;
    cfg->torque_ctx = law.ctx;
}

static void constant_torque_config(ws_sim_config *cfg, ws_control *c)
{
    unicycle_model.params_default(p);
    assert_int_equal(ws_control_init(c, WS_CONTROL_NONE, &unicycle_model, NULL, NULL, NULL, torque), 0);
    memset(cfg, 0, sizeof *cfg);
    cfg->model = &unicycle_model;
    cfg->p_plant = p;
    use_law(cfg, c, NULL);
    cfg->stepper = ws_sim_stepper("rk8pd");
    cfg->rtol = 1e-12;
    cfg->atol = 1e-14;
    cfg->duration = 1.0;
    cfg->dt_out = 0.01;
    cfg->x0 = rest;
    cfg->row = collect;
    cfg->row_ctx = &R;
    memset(&R, 0, sizeof R);
    R.fail_at = -1;
}

/* ---- output timing ---------------------------------------------------- */

static void test_rows_land_on_every_sample_and_on_the_final_time(void **state)
{
    ws_sim_config cfg;
    ws_control c;
    ws_sim_stats st;
    int k;
    (void)state;
    constant_torque_config(&cfg, &c);
    cfg.duration = 0.105;
    assert_int_equal(ws_sim_run(&cfg, &st), 0);
    assert_int_equal(R.n, 12);
    for (k = 0; k <= 10; k++)
        assert_true(R.t[k] == k * 0.01);   /* exactly the sample, not near it */
    assert_true(R.t[11] == 0.105);
    assert_true(st.t == 0.105);
    assert_true(st.rhs_evals > 0 && st.steps > 0);
}

/* A final time on a sample (to rounding) gives one row, not two. */
static void test_a_final_time_on_a_sample_gives_one_row(void **state)
{
    ws_sim_config cfg;
    ws_control c;
    ws_sim_stats st;
    (void)state;
    constant_torque_config(&cfg, &c);
    cfg.duration = 0.3;   /* 30 * 0.01 is 0.30000000000000004 */
    assert_int_equal(ws_sim_run(&cfg, &st), 0);
    assert_int_equal(R.n, 31);
    assert_true(R.t[30] == 0.3);
}

/* ---- the closed form ---------------------------------------------------- */

/* Under constant torques from rest: v = a t, omega = b t with
 * a = (tau_1 + tau_2)/m, b = (tau_1 - tau_2)/J, so theta = b t^2/2,
 * x = (a/b) sin(theta), y = (a/b)(1 - cos(theta)), phi = (a +- b) t^2/2,
 * and T = W. rtol 1e-12 bounds each step's local error (the state is O(1));
 * over the run's 100 to 250 steps the global error stays below 100 to 250
 * times that, so 1e-10 holds for every stepper, multistep included. */
static void check_closed_form(const char *stepper, double tol)
{
    ws_sim_config cfg;
    ws_control c;
    ws_sim_stats st;
    double a, b;
    int k;
    constant_torque_config(&cfg, &c);
    cfg.stepper = ws_sim_stepper(stepper);
    assert_non_null(cfg.stepper);
    assert_int_equal(ws_sim_run(&cfg, &st), 0);
    a = (torque[0] + torque[1]) / p[0];
    b = (torque[0] - torque[1]) / p[1];
    for (k = 0; k < R.n; k++) {
        const double t = R.t[k], th = 0.5 * b * t * t;
        const double *x = R.x[k];
        assert_true(fabs(x[0] - a / b * sin(th)) < tol);
        assert_true(fabs(x[1] - a / b * (1.0 - cos(th))) < tol);
        assert_true(fabs(x[2] - th) < tol);
        assert_true(fabs(x[3] - 0.5 * (a + b) * t * t) < tol);
        assert_true(fabs(x[4] - 0.5 * (a - b) * t * t) < tol);
        assert_true(fabs(x[5] - a * t) < tol && fabs(x[6] - b * t) < tol);
        assert_true(fabs(R.qdot[k][3] - (a + b) * t) < tol);
        /* The work integral is the energy: T = W from rest. */
        assert_true(fabs(R.energy[k] - R.work[k]) < tol * (1.0 + R.energy[k]));
        assert_true(R.tau[k][0] == torque[0] && R.tau[k][1] == torque[1]);
    }
    assert_true(fabs(st.energy - st.work) < tol);
    assert_true(st.energy0 == 0.0);
}

static void test_constant_torques_follow_the_closed_form_with_every_stepper(void **state)
{
    (void)state;
    check_closed_form("rk8pd", 1e-10);
    check_closed_form("rkf45", 1e-10);
    check_closed_form("rkck", 1e-10);
    check_closed_form("rk4", 1e-10);
    check_closed_form("msadams", 1e-10);
}

static void test_unknown_stepper_names_are_refused(void **state)
{
    (void)state;
    assert_null(ws_sim_stepper("euler"));
    assert_null(ws_sim_stepper(""));
    assert_null(ws_sim_stepper("RK8PD"));
}

/* ---- zero-order hold ---------------------------------------------------- */

static void test_a_sampled_controller_holds_its_torque_between_samples(void **state)
{
    ws_sim_config cfg;
    ws_control c;
    ws_sim_stats st;
    ws_plan pl;
    ws_gains g;
    const double from[3] = { 0, 0, 0 }, to[3] = { 1.0, 0.3, 0 };
    int k, changes = 0;
    (void)state;
    constant_torque_config(&cfg, &c);
    assert_int_equal(ws_plan_init(&pl, &unicycle_model, p, from, to, 1.0, 1.0), 0);
    ws_gains_default(&g);
    assert_int_equal(ws_control_init(&c, WS_CONTROL_TRACK, &unicycle_model, p, &pl, &g, NULL), 0);
    use_law(&cfg, &c, &pl);
    cfg.next_break = law.next_break;
    cfg.control_rate = 50.0;   /* samples every 0.02 s, rows every 0.01 s */
    assert_int_equal(ws_sim_run(&cfg, &st), 0);
    assert_int_equal(R.n, 101);
    for (k = 1; k < R.n; k++) {
        const int same = R.tau[k][0] == R.tau[k - 1][0] && R.tau[k][1] == R.tau[k - 1][1];
        if (k % 2 == 1)
            assert_true(same);   /* between samples: held bit for bit */
        else
            changes += !same;
    }
    /* The plan's torque varies all along (it is 0 only at t = 0 and 1). */
    assert_true(changes >= 48);
}

/* ---- early stops ---------------------------------------------------- */

static void test_the_step_limit_stops_the_run_with_its_rows(void **state)
{
    ws_sim_config cfg;
    ws_control c;
    ws_sim_stats st;
    int k;
    (void)state;
    constant_torque_config(&cfg, &c);
    cfg.max_steps = 5;
    assert_int_equal(ws_sim_run(&cfg, &st), GSL_EMAXITER);
    assert_true(st.steps == 5);
    assert_true(st.t > 0.0 && st.t < 1.0);
    assert_true(R.n >= 1);
    for (k = 0; k < R.n; k++)
        assert_true(R.t[k] <= st.t);
    assert_non_null(strstr(st.what, "step limit"));
}

/* fail_x zeroes the reduced mass matrix once x passes it: the right-hand
 * side must return GSL_EBADFUNC and the run stop at the last good step. */
static void test_a_singular_mass_matrix_stops_the_run_at_the_last_good_step(void **state)
{
    ws_sim_config cfg;
    ws_control c;
    ws_sim_stats st;
    const double a = (torque[0] + torque[1]) / 2.0, b = (torque[0] - torque[1]) / 0.5;
    double t_cross, th;
    int k;
    (void)state;
    constant_torque_config(&cfg, &c);
    p[2] = 0.05;
    /* x(t) = (a/b) sin(b t^2/2) reaches 0.05 at theta = asin(0.05 b/a). */
    th = asin(0.05 * b / a);
    t_cross = sqrt(2.0 * th / b);
    assert_int_equal(ws_sim_run(&cfg, &st), GSL_EBADFUNC);
    assert_true(st.t <= t_cross && st.t > t_cross - 0.2);
    assert_non_null(strstr(st.what, "reduced mass matrix"));
    for (k = 0; k < R.n; k++)
        assert_true(R.t[k] <= st.t && R.x[k][0] <= 0.05);
    assert_true(R.t[R.n - 1] > st.t - 0.01);   /* every sample before it arrived */
}

static void test_a_failing_row_callback_stops_the_run(void **state)
{
    ws_sim_config cfg;
    ws_control c;
    ws_sim_stats st;
    (void)state;
    constant_torque_config(&cfg, &c);
    R.fail_at = 3;
    assert_int_equal(ws_sim_run(&cfg, &st), -7);
    assert_int_equal(R.n, 3);
    assert_true(st.t == 0.03);
}

static void test_a_bad_configuration_is_refused_before_any_row(void **state)
{
    ws_sim_config cfg;
    ws_control c;
    ws_sim_stats st;
    const double nan_state[7] = { 0, NAN, 0, 0, 0, 0, 0 };
    (void)state;
    constant_torque_config(&cfg, &c);
    cfg.duration = 0.0;
    assert_int_equal(ws_sim_run(&cfg, &st), GSL_EINVAL);
    cfg.duration = 1.0;
    cfg.rtol = -1.0;
    assert_int_equal(ws_sim_run(&cfg, &st), GSL_EINVAL);
    cfg.rtol = 1e-10;
    cfg.x0 = nan_state;
    assert_int_equal(ws_sim_run(&cfg, &st), GSL_EINVAL);
    assert_int_equal(R.n, 0);
}

/* ---- GSL's global error handler ----------------------------------------- */

static int handler_calls;
static void counting_handler(const char *reason, const char *file, int line, int gsl_errno)
{
    (void)reason;
    (void)file;
    (void)line;
    (void)gsl_errno;
    handler_calls++;
}

static void test_the_callers_gsl_error_handler_is_restored(void **state)
{
    ws_sim_config cfg;
    ws_control c;
    ws_sim_stats st;
    gsl_error_handler_t *before;
    (void)state;
    constant_torque_config(&cfg, &c);
    cfg.max_steps = 3;
    before = gsl_set_error_handler(counting_handler);
    handler_calls = 0;
    assert_int_equal(ws_sim_run(&cfg, &st), GSL_EMAXITER);
    assert_true(gsl_set_error_handler(before) == counting_handler);
    assert_int_equal(handler_calls, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rows_land_on_every_sample_and_on_the_final_time),
        cmocka_unit_test(test_a_final_time_on_a_sample_gives_one_row),
        cmocka_unit_test(test_constant_torques_follow_the_closed_form_with_every_stepper),
        cmocka_unit_test(test_unknown_stepper_names_are_refused),
        cmocka_unit_test(test_a_sampled_controller_holds_its_torque_between_samples),
        cmocka_unit_test(test_the_step_limit_stops_the_run_with_its_rows),
        cmocka_unit_test(test_a_singular_mass_matrix_stops_the_run_at_the_last_good_step),
        cmocka_unit_test(test_a_failing_row_callback_stops_the_run),
        cmocka_unit_test(test_a_bad_configuration_is_refused_before_any_row),
        cmocka_unit_test(test_the_callers_gsl_error_handler_is_restored),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
