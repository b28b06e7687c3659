/* test_control.c: the torque laws (runtime/control/control.c) on the closed-form
 * unicycle test model (H = diag(m, J), h = 0, E = [[1, 1], [1, -1]]), on
 * variants of it that must be refused, and on generated models whose mass
 * centre is off the axle (tests/models/offset_drive*.toml: H has
 * off-diagonal terms and h does not vanish), once with nu = (v, omega) and
 * once with nu = (omega, v). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>
#include <cmocka.h>
#include <gsl/gsl_errno.h>

#include "control.h"
#include "plan.h"
#include "select.h"

#define PI 3.14159265358979323846

extern const ws_model unicycle_model;
extern const ws_model offset_drive_model, offset_drive_wv_model;
extern const ws_model bicycle_passive_steer_model;

static const double from[3] = { 0, 0, 0 }, to[3] = { 1.5, -0.4, 0 };

static void setup(ws_plan *pl, double p[3])
{
    unicycle_model.params_default(p);
    assert_int_equal(ws_plan_init(pl, &unicycle_model, p, from, to, 4.0, hypot(1.5, 0.4)), 0);
}

/* x = [q; nu] sitting exactly on the reference at time t. */
static void state_on_reference(const ws_plan *pl, double t, double x[7], ws_ref *r)
{
    ws_plan_eval(pl, t, r);
    x[0] = r->x;
    x[1] = r->y;
    x[2] = r->theta;
    x[3] = 0.3;   /* wheel angles do not enter the law */
    x[4] = -1.1;
    x[5] = r->nu[0];
    x[6] = r->nu[1];
}

/* The unicycle's E tau = [tau_1 + tau_2, tau_1 - tau_2]. Both sides are
 * O(1) sums of a few rounded products: 1e-12 is ~1e4 ulp. */
static void assert_generalised_force(const double tau[2], double f0, double f1)
{
    assert_true(fabs(tau[0] + tau[1] - f0) < 1e-12 * (1.0 + fabs(f0)));
    assert_true(fabs(tau[0] - tau[1] - f1) < 1e-12 * (1.0 + fabs(f1)));
}

/* ---- computed torque ---------------------------------------------------- */

static void test_on_the_reference_the_torque_is_the_inverse_dynamics(void **state)
{
    ws_plan pl;
    ws_control c;
    ws_gains g;
    ws_ref r;
    double p[3], x[7], tau[2], t;
    (void)state;
    setup(&pl, p);
    ws_gains_default(&g);
    assert_int_equal(ws_control_init(&c, WS_CONTROL_TRACK, &unicycle_model, p, &pl, &g, NULL), 0);
    for (t = 0.1; t < 4.0; t += 0.45) {
        state_on_reference(&pl, t, x, &r);
        assert_int_equal(ws_control_torque(&c, t, x, tau), 0);
        /* Zero error: nu_c = nu_r, so E tau = H nudot_r + h with h = 0. */
        assert_generalised_force(tau, p[0] * r.nudot[0], p[1] * r.nudot[1]);
    }
}

/* A third input on the unicycle: E = [[1, 1, 1], [1, -1, 0]], more inputs
 * than velocities. */
static void three_input_map(const double q[], const double p[], double E[])
{
    (void)q;
    (void)p;
    E[0] = 1.0; E[1] = 1.0; E[2] = 1.0;
    E[3] = 1.0; E[4] = -1.0; E[5] = 0.0;
}

/* Over-actuated: the torque still gives the inverse dynamics, E tau = H
 * nudot_r, and it is the least-norm one, orthogonal to E's null space
 * n = (1, 1, -2). Both from O(10) sums of O(10) terms: 1e-12 relative. */
static void test_an_over_actuated_robot_gets_the_least_norm_torque(void **state)
{
    static const double n[3] = { 1.0, 1.0, -2.0 };
    ws_model m = unicycle_model;
    ws_plan pl;
    ws_control c;
    ws_gains g;
    ws_ref r;
    double p[3], x[7], tau[3], t;
    (void)state;
    m.ntau = 3;
    m.input_map = three_input_map;
    setup(&pl, p);
    ws_gains_default(&g);
    assert_int_equal(ws_control_init(&c, WS_CONTROL_TRACK, &m, p, &pl, &g, NULL), 0);
    for (t = 0.1; t < 4.0; t += 0.45) {
        double size;
        state_on_reference(&pl, t, x, &r);
        assert_int_equal(ws_control_torque(&c, t, x, tau), 0);
        size = fabs(tau[0]) + fabs(tau[1]) + fabs(tau[2]);
        assert_true(fabs(tau[0] + tau[1] + tau[2] - p[0] * r.nudot[0]) < 1e-12 * (1.0 + fabs(p[0] * r.nudot[0])));
        assert_true(fabs(tau[0] - tau[1] - p[1] * r.nudot[1]) < 1e-12 * (1.0 + fabs(p[1] * r.nudot[1])));
        assert_true(fabs(tau[0] * n[0] + tau[1] * n[1] + tau[2] * n[2]) < 1e-12 * (1.0 + size));
    }
}

/* Fewer inputs than velocities: the computed torque cannot be met. */
static void test_an_under_actuated_robot_is_refused(void **state)
{
    ws_model m = unicycle_model;
    ws_plan pl;
    ws_control c;
    ws_gains g;
    double p[3];
    (void)state;
    setup(&pl, p);
    ws_gains_default(&g);
    m.ntau = 1;
    assert_int_equal(ws_control_init(&c, WS_CONTROL_TRACK, &m, p, &pl, &g, NULL), GSL_EINVAL);
}

static void test_a_velocity_error_is_fed_back_through_K_v(void **state)
{
    ws_plan pl;
    ws_control c;
    ws_gains g;
    ws_ref r;
    double p[3], x[7], tau[2];
    const double dv = 0.02, dw = -0.05;
    (void)state;
    setup(&pl, p);
    ws_gains_default(&g);
    g.kv[0] = 7.0;
    g.kv[1] = 13.0;
    assert_int_equal(ws_control_init(&c, WS_CONTROL_TRACK, &unicycle_model, p, &pl, &g, NULL), 0);
    state_on_reference(&pl, 1.7, x, &r);
    x[5] += dv;
    x[6] += dw;
    assert_int_equal(ws_control_torque(&c, 1.7, x, tau), 0);
    assert_generalised_force(tau, p[0] * (r.nudot[0] - 7.0 * dv), p[1] * (r.nudot[1] - 13.0 * dw));
}

/* On the reference the computed torque is the inverse dynamics: the plant's
 * own rhs, driven by it, accelerates exactly as planned, whatever H, h and
 * the order of nu. Both sides solve 2 x 2 systems with cond(H) ~ 10 from
 * O(10) sums: 1e-10 relative is ~1e5 ulp. */
static void check_inverse_dynamics(const ws_model *m)
{
    ws_plan pl;
    ws_plan_axes ax;
    ws_control c;
    ws_gains g;
    ws_ref r;
    double p[16], x[16], xdot[16], tau[2], t, worst = 0.0;
    int i;
    assert_true(m->nparam <= 16 && m->nq + m->nnu <= 16 && m->ncastor == 0);
    m->params_default(p);
    assert_int_equal(ws_plan_find_axes(m, p, &ax, NULL), 0);
    assert_int_equal(ws_plan_init(&pl, m, p, from, to, 4.0, hypot(1.5, 0.4)), 0);
    ws_gains_default(&g);
    assert_int_equal(ws_control_init(&c, WS_CONTROL_TRACK, m, p, &pl, &g, NULL), 0);
    for (t = 0.1; t < 4.0; t += 0.45) {
        ws_plan_eval(&pl, t, &r);
        for (i = 0; i < m->nq; i++)
            x[i] = 0.1 * i;   /* wheel angles do not enter the dynamics */
        x[0] = r.x;
        x[1] = r.y;
        x[2] = r.theta;
        for (i = 0; i < 2; i++)
            x[m->nq + i] = ax.G[2 * i] * r.nu[0] + ax.G[2 * i + 1] * r.nu[1];
        assert_int_equal(ws_control_torque(&c, t, x, tau), 0);
        m->rhs(x, tau, p, xdot);
        for (i = 0; i < 2; i++) {
            const double planned = ax.G[2 * i] * r.nudot[0] + ax.G[2 * i + 1] * r.nudot[1];
            worst = fmax(worst, fabs(xdot[m->nq + i] - planned) / (1.0 + fabs(planned)));
        }
    }
    assert_true(worst < 1e-10);
}

static void test_computed_torque_inverts_an_offset_mass_centre(void **state)
{
    double p[16], x[16] = { 0 }, H[4], h[2];
    (void)state;
    /* The test model really exercises h and the off-diagonal of H. */
    offset_drive_model.params_default(p);
    x[offset_drive_model.nq] = 0.7;
    x[offset_drive_model.nq + 1] = -0.9;
    offset_drive_model.reduced_mass(x, p, H);
    offset_drive_model.reduced_bias(x, x + offset_drive_model.nq, p, h);
    assert_true(fabs(H[1]) > 0.1 && fabs(h[0]) > 0.1 && fabs(h[1]) > 0.1);
    check_inverse_dynamics(&offset_drive_model);
}

static void test_computed_torque_follows_the_model_s_velocity_order(void **state)
{
    (void)state;
    check_inverse_dynamics(&offset_drive_wv_model);
}

/* ---- the kinematic layer ---------------------------------------------- */

/* Place the reference at offsets (a along the robot's forward axis, b along
 * its left normal, c in heading) and compare with Kanayama's law written
 * out. Forward axis body +y (HILARE), at a heading where no axis is
 * aligned with the world's. */
/* Two fixed wheels at (+-1, 0), axles along body x: forward is body +y. */
static void axles_along_x(const double p[], double out[])
{
    int k;
    (void)p;
    for (k = 0; k < 2; k++) {
        out[WS_WHEEL_NGEO * k + WS_WHEEL_X] = k ? -1.0 : 1.0;
        out[WS_WHEEL_NGEO * k + WS_WHEEL_Y] = 0.0;
        out[WS_WHEEL_NGEO * k + WS_WHEEL_ANGLE] = 0.0;
        out[WS_WHEEL_NGEO * k + WS_WHEEL_OFFSET] = 0.0;
        out[WS_WHEEL_NGEO * k + WS_WHEEL_RADIUS] = 1.0;
    }
}

static void test_kanayama_errors_are_taken_in_the_robot_frame(void **state)
{
    static const double body[6] = { 0, 1, 0, 0, 0, 1 };
    ws_model m = unicycle_model;
    ws_plan pl;
    ws_control c;
    ws_gains g = { 2.0, 30.0, 5.0, { 1.0, 1.0 }, 0.0 };
    ws_ref r;
    double p[3], x[7] = { 0.2, -0.5, 0.4, 0, 0, 0.1, 0.2 }, nu_c[2];
    const double a = 0.03, b = -0.02, e = 0.1, v_r = 0.7, w_r = -0.3;
    /* Forward axis Rot(theta) (0, 1) and left normal Rot(theta) (-1, 0). */
    const double fw[2] = { -sin(x[2]), cos(x[2]) }, lw[2] = { -cos(x[2]), -sin(x[2]) };
    (void)state;
    m.nu_body = body;
    m.wheel_geometry = axles_along_x;
    unicycle_model.params_default(p);
    assert_int_equal(ws_plan_init(&pl, &m, p, from, to, 4.0, 1.0), 0);
    assert_int_equal(ws_control_init(&c, WS_CONTROL_TRACK, &m, p, &pl, &g, NULL), 0);
    r.x = x[0] + a * fw[0] + b * lw[0];
    r.y = x[1] + a * fw[1] + b * lw[1];
    r.theta = x[2] + e;
    r.cx = r.x;   /* both axles pass through the origin: it is the flat point */
    r.cy = r.y;
    r.nu[0] = v_r;
    r.nu[1] = w_r;
    r.nudot[0] = r.nudot[1] = 0.0;
    ws_control_kinematic(&c, x, &r, nu_c);
    /* Rounding of the O(1) pose arithmetic only: 1e-14. */
    assert_true(fabs(nu_c[0] - (v_r * cos(e) + g.kx * a)) < 1e-14);
    assert_true(fabs(nu_c[1] - (w_r + v_r * (g.ky * b + g.kth * sin(e)))) < 1e-14);

    /* The heading error is wrapped: 2 pi more changes nothing. */
    {
        double nu_w[2];
        r.theta += 2.0 * PI;
        ws_control_kinematic(&c, x, &r, nu_w);
        assert_true(fabs(nu_w[0] - nu_c[0]) < 1e-14 && fabs(nu_w[1] - nu_c[1]) < 1e-14);
    }
}

static void test_feedforward_ignores_the_pose_error(void **state)
{
    ws_plan pl;
    ws_control c;
    ws_gains g;
    ws_ref r;
    double p[3], x[7], tau[2];
    (void)state;
    setup(&pl, p);
    ws_gains_default(&g);
    assert_int_equal(ws_control_init(&c, WS_CONTROL_FEEDFORWARD, &unicycle_model, p, &pl, &g, NULL), 0);
    state_on_reference(&pl, 2.2, x, &r);
    x[0] += 0.1;
    x[1] -= 0.05;
    x[2] += 0.3;
    assert_int_equal(ws_control_torque(&c, 2.2, x, tau), 0);
    assert_generalised_force(tau, p[0] * r.nudot[0], p[1] * r.nudot[1]);
}

static void test_none_applies_the_given_torques(void **state)
{
    const double torque[2] = { 0.25, -3.5 };
    ws_control c;
    double x[7] = { 1, 2, 3, 4, 5, 6, 7 }, tau[2];
    (void)state;
    assert_int_equal(ws_control_init(&c, WS_CONTROL_NONE, &unicycle_model, NULL, NULL, NULL, torque), 0);
    assert_int_equal(ws_control_torque(&c, 0.7, x, tau), 0);
    assert_true(tau[0] == 0.25 && tau[1] == -3.5);
}

/* ---- refusals ----------------------------------------------------------- */

static void singular_input_map(const double q[], const double p[], double E[])
{
    (void)q;
    (void)p;
    E[0] = 1.0; E[1] = 2.0;
    E[2] = 0.5; E[3] = 1.0;   /* rank 1 */
}

static void nan_reduced_mass(const double q[], const double p[], double H[])
{
    (void)q;
    (void)p;
    H[0] = NAN; H[1] = 0.0; H[2] = 0.0; H[3] = 1.0;
}

/* The status of one tracking torque on the reference, with model m. */
static int torque_status(const ws_model *m)
{
    ws_plan pl;
    ws_control c;
    ws_gains g;
    ws_ref r;
    double p[3], x[7], tau[2];
    setup(&pl, p);
    ws_gains_default(&g);
    assert_int_equal(ws_control_init(&c, WS_CONTROL_TRACK, m, p, &pl, &g, NULL), 0);
    state_on_reference(&pl, 1.0, x, &r);
    return ws_control_torque(&c, 1.0, x, tau);
}

static void test_a_singular_input_map_is_refused(void **state)
{
    ws_model m = unicycle_model;
    (void)state;
    m.input_map = singular_input_map;
    assert_int_equal(torque_status(&m), GSL_ESING);
}

static void test_a_non_finite_model_value_is_refused(void **state)
{
    ws_model m = unicycle_model;
    (void)state;
    m.reduced_mass = nan_reduced_mass;
    assert_int_equal(torque_status(&m), GSL_EBADFUNC);
}

static void test_init_refuses_what_it_cannot_use(void **state)
{
    static const double three_dof[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    ws_model omni = unicycle_model;
    ws_plan pl;
    ws_control c;
    ws_gains g;
    double p[3];
    (void)state;
    setup(&pl, p);
    ws_gains_default(&g);
    omni.nnu = 3;
    omni.nu_body = three_dof;
    assert_int_equal(ws_control_init(&c, WS_CONTROL_TRACK, &omni, p, &pl, &g, NULL), GSL_EINVAL);
    assert_int_equal(ws_control_init(&c, WS_CONTROL_TRACK, &unicycle_model, p, NULL, &g, NULL), GSL_EINVAL);
    assert_int_equal(ws_control_init(&c, WS_CONTROL_NONE, &unicycle_model, p, NULL, NULL, NULL), GSL_EINVAL);
    g.ky = -1.0;
    assert_int_equal(ws_control_init(&c, WS_CONTROL_TRACK, &unicycle_model, p, &pl, &g, NULL), GSL_EINVAL);
    g.ky = NAN;
    assert_int_equal(ws_control_init(&c, WS_CONTROL_TRACK, &unicycle_model, p, &pl, &g, NULL), GSL_EINVAL);
}

/* A steering coordinate no input drives, on a car with one input fewer
 * than velocities (the passive model's front drive left out): the refusal
 * names the coordinate, not the count of inputs. */
static void test_a_passive_steering_coordinate_is_named(void **state)
{
    ws_model m = bicycle_passive_steer_model;
    ws_select_request rq;
    ws_selection sel;
    double p_ctrl[64], p_plant[64], x0[64];
    char err[512];
    (void)state;
    assert_true(m.nparam <= 64 && m.nq + m.nnu <= 64 && m.nsteer == 1 && m.ntau == m.nnu);
    m.ntau = m.nnu - 1;
    memset(&rq, 0, sizeof rq);
    rq.controller = WS_CONTROL_TRACK;
    rq.controller_name = "track";
    memcpy(rq.to, to, sizeof to);
    rq.tf = rq.duration = 4.0;
    rq.path_gain = hypot(to[0], to[1]);
    rq.dt_out = 0.01;
    ws_gains_default(&rq.gains);
    assert_int_equal(ws_select(&m, &rq, p_ctrl, p_plant, x0, &sel, err, sizeof err), -1);
    assert_non_null(strstr(err, "is passive"));
    assert_non_null(strstr(err, m.q_names[m.steer_q[0]]));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_on_the_reference_the_torque_is_the_inverse_dynamics),
        cmocka_unit_test(test_a_velocity_error_is_fed_back_through_K_v),
        cmocka_unit_test(test_an_over_actuated_robot_gets_the_least_norm_torque),
        cmocka_unit_test(test_an_under_actuated_robot_is_refused),
        cmocka_unit_test(test_kanayama_errors_are_taken_in_the_robot_frame),
        cmocka_unit_test(test_feedforward_ignores_the_pose_error),
        cmocka_unit_test(test_computed_torque_inverts_an_offset_mass_centre),
        cmocka_unit_test(test_computed_torque_follows_the_model_s_velocity_order),
        cmocka_unit_test(test_none_applies_the_given_torques),
        cmocka_unit_test(test_a_singular_input_map_is_refused),
        cmocka_unit_test(test_a_non_finite_model_value_is_refused),
        cmocka_unit_test(test_init_refuses_what_it_cannot_use),
        cmocka_unit_test(test_a_passive_steering_coordinate_is_named),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
