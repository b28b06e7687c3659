/* test_plan.c: the flat-output planner (runtime/plan/plan.c) against its own
 * definition: boundary conditions, finite differences of the analytic
 * derivatives, heading continuity, and the cases it must refuse. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>
#include <cmocka.h>
#include <gsl/gsl_errno.h>

#include "plan.h"

#define PI 3.14159265358979323846

/* The planner reads the class, the sizes, nu_body and the fixed wheels'
 * geometry of a model: here one fixed wheel per model, whose axle (at the
 * angle of WS_WHEEL_ANGLE) is perpendicular to the velocity row's axis. */
static const double hilare_like_body[6] = { 0, 1, 0, 0, 0, 1 };   /* forward body +y */
static const double diffdrive_like_body[6] = { 1, 0, 0, 0, 0, 1 }; /* forward body +x */
static const double skewed_body[6] = { 0.6, 0.8, 0, 0, 0, 1 };    /* a unit axis at 53 deg */
static const double no_params[1] = { 0 };
static const int one_fixed[1] = { WS_WHEEL_FIXED };

static void wheel_at(double out[], double x, double y, double angle)
{
    out[WS_WHEEL_X] = x;
    out[WS_WHEEL_Y] = y;
    out[WS_WHEEL_ANGLE] = angle;
    out[WS_WHEEL_OFFSET] = 0.0;
    out[WS_WHEEL_RADIUS] = 0.1;
}
/* Axles through the origin: the origin is the flat point. */
static void axle_along_x(const double p[], double out[]) { (void)p; wheel_at(out, 0.3, 0, 0); }
static void axle_along_y(const double p[], double out[]) { (void)p; wheel_at(out, 0, -0.2, PI / 2); }
static void axle_skewed(const double p[], double out[]) { (void)p; wheel_at(out, 0.16, -0.12, atan2(-0.6, 0.8)); }
/* The axle line x = 0.18 ahead of the origin: flat point (0.18, 0). */
static void axle_ahead(const double p[], double out[]) { (void)p; wheel_at(out, 0.18, -0.18, PI / 2); }

static ws_model fake_model(const double *nu_body, int nnu, int ntau)
{
    ws_model m = { 0 };
    m.name = "fake";
    m.nnu = nnu;
    m.ntau = ntau;
    m.mobility_degree = nnu;
    m.nu_body = nu_body;
    m.nwheel = 1;
    m.wheel_type = one_fixed;
    m.wheel_geometry = nu_body == hilare_like_body ? axle_along_x
                     : nu_body == skewed_body ? axle_skewed : axle_along_y;
    return m;
}

static const double paper_from[3] = { 0, 0, 0 }, paper_to[3] = { 1.5, -0.4, 0 };

static void world_forward(const double f[2], double th, double out[2])
{
    out[0] = cos(th) * f[0] - sin(th) * f[1];
    out[1] = sin(th) * f[0] + cos(th) * f[1];
}

/* ---- boundary conditions ---------------------------------------------- */

static void test_plan_starts_and_ends_at_rest_on_the_given_poses(void **state)
{
    ws_model m = fake_model(hilare_like_body, 2, 2);
    ws_plan pl;
    ws_ref r;
    (void)state;
    assert_int_equal(ws_plan_init(&pl, &m, no_params, paper_from, paper_to, 4.0, hypot(1.5, 0.4)), 0);

    ws_plan_eval(&pl, 0.0, &r);
    /* At s = 0 the cubic is p_i exactly: the other terms carry a factor s. */
    assert_true(r.x == 0.0 && r.y == 0.0);
    assert_true(fabs(r.theta - paper_from[2]) < 1e-15);
    assert_true(r.nu[0] == 0.0 && r.nu[1] == 0.0);
    assert_true(r.nudot[0] == 0.0 && r.nudot[1] == 0.0);

    /* Just before tf the quintic's s is 1 to within (1-u)^3: at 1e-9 s that
     * puts the pose at the goal to 1e-20 m, far below rounding (1e-16). */
    ws_plan_eval(&pl, 4.0 - 1e-9, &r);
    assert_true(fabs(r.x - 1.5) < 1e-14 && fabs(r.y + 0.4) < 1e-14);
    /* v, omega ~ (1-u)^2 and their rates ~ (1-u): tiny, not exactly 0. */
    assert_true(fabs(r.nu[0]) < 1e-12 && fabs(r.nu[1]) < 1e-12);
    assert_true(fabs(r.nudot[0]) < 1e-6 && fabs(r.nudot[1]) < 1e-6);
    /* The heading arrives at theta_f itself, not theta_f + 2 pi n: the
     * Z-shaped manoeuvre turns away and back without a full turn. */
    assert_true(fabs(r.theta - paper_to[2]) < 1e-9);
}

static void test_plan_holds_the_goal_after_tf(void **state)
{
    ws_model m = fake_model(hilare_like_body, 2, 2);
    ws_plan pl;
    ws_ref r;
    double t;
    (void)state;
    assert_int_equal(ws_plan_init(&pl, &m, no_params, paper_from, paper_to, 4.0, 1.0), 0);
    for (t = 4.0; t < 10.0; t += 0.7) {
        ws_plan_eval(&pl, t, &r);
        assert_true(r.x == 1.5 && r.y == -0.4);
        assert_true(fabs(r.theta) < 1e-9);
        assert_true(r.nu[0] == 0.0 && r.nu[1] == 0.0 && r.nudot[0] == 0.0 && r.nudot[1] == 0.0);
    }
}

/* The start tangent is k f(theta_i): the heading boundary condition is the
 * model's forward axis, whatever it is. */
static void test_plan_starts_along_the_models_forward_axis(void **state)
{
    const double *bodies[3] = { hilare_like_body, diffdrive_like_body, skewed_body };
    const double from[3] = { 0.3, -0.2, 0.7 }, to[3] = { -1.0, 2.0, -2.5 };
    int i;
    (void)state;
    for (i = 0; i < 3; i++) {
        ws_model m = fake_model(bodies[i], 2, 2);
        ws_plan pl;
        ws_ref a, b;
        double fw[2], dx, dy, n;
        ws_plan_axes ax;
        const double *f = ax.f;
        assert_int_equal(ws_plan_find_axes(&m, no_params, &ax, NULL), 0);
        assert_int_equal(ws_plan_init(&pl, &m, no_params, from, to, 3.0, 2.0), 0);
        ws_plan_eval(&pl, 0.0, &a);
        ws_plan_eval(&pl, 0.02, &b);
        world_forward(f, from[2], fw);
        dx = b.x - a.x;
        dy = b.y - a.y;
        n = hypot(dx, dy);
        /* In 0.02 s the quintic covers ~1e-5 m, over which the chord turns
         * from the tangent by ~curvature x 1e-5 m / 2: 1e-3 is ample, and
         * far tighter than a wrong axis (>= 0.6 rad off). */
        assert_true(fabs(dx / n - fw[0]) < 1e-3 && fabs(dy / n - fw[1]) < 1e-3);
        assert_true(fabs(a.theta - from[2]) < 1e-15);
    }
}

/* ---- analytic derivatives against finite differences ------------------ */

/* Central differences with step dt: truncation dt^2/6 |f'''| and rounding
 * eps |f| / dt. With dt = 1e-5 s the rounding is ~1e-11 |f|, and the
 * truncation stays below 1e-7 (1 + |f|) as long as the plan's derivatives
 * grow by less than ~1e3 per derivative order, true even through the tight
 * turns below (peak omega_r dot ~ 800 rad/s^2). The tolerance
 * 1e-6 (1 + |f|) leaves a factor 10 over that. */
static int close(double fd, double exact)
{
    return fabs(fd - exact) < 1e-6 * (1.0 + fabs(exact));
}

static void check_derivatives(const ws_model *m, const double from[3], const double to[3],
                              double tf, double k)
{
    const double dt = 1e-5;
    ws_plan pl;
    ws_plan_axes ax;
    const double *f = ax.f;
    double t;
    assert_int_equal(ws_plan_init(&pl, m, no_params, from, to, tf, k), 0);
    assert_int_equal(ws_plan_find_axes(m, no_params, &ax, NULL), 0);
    for (t = 0.013 * tf; t < tf; t += 0.0371 * tf) {
        ws_ref r, rp, rm;
        double fw[2];
        ws_plan_eval(&pl, t, &r);
        ws_plan_eval(&pl, t + dt, &rp);
        ws_plan_eval(&pl, t - dt, &rm);
        world_forward(f, r.theta, fw);
        /* The flat point moves along the heading at speed v_r. */
        assert_true(close((rp.cx - rm.cx) / (2 * dt), r.nu[0] * fw[0]));
        assert_true(close((rp.cy - rm.cy) / (2 * dt), r.nu[0] * fw[1]));
        /* The origin is the flat point less Rot(theta) c, exactly. */
        assert_true(fabs(r.x - (r.cx - (cos(r.theta) * ax.c[0] - sin(r.theta) * ax.c[1]))) < 1e-15);
        assert_true(fabs(r.y - (r.cy - (sin(r.theta) * ax.c[0] + cos(r.theta) * ax.c[1]))) < 1e-15);
        /* The heading turns at omega_r. */
        assert_true(close((rp.theta - rm.theta) / (2 * dt), r.nu[1]));
        /* nudot_r is the rate of nu_r. */
        assert_true(close((rp.nu[0] - rm.nu[0]) / (2 * dt), r.nudot[0]));
        assert_true(close((rp.nu[1] - rm.nu[1]) / (2 * dt), r.nudot[1]));
        /* Forward motion only: the flat-output plan never reverses. */
        assert_true(r.nu[0] > 0.0);
    }
}

static void test_plan_derivatives_match_finite_differences(void **state)
{
    ws_model hil = fake_model(hilare_like_body, 2, 2);
    ws_model dd = fake_model(diffdrive_like_body, 2, 2);
    ws_model sk = fake_model(skewed_body, 2, 2);
    const double from2[3] = { 0.5, 1.0, 2.0 }, to2[3] = { -0.7, 0.2, -1.0 };
    (void)state;
    check_derivatives(&hil, paper_from, paper_to, 4.0, hypot(1.5, 0.4));
    check_derivatives(&dd, paper_from, paper_to, 4.0, hypot(1.5, 0.4));
    check_derivatives(&sk, from2, to2, 5.0, 1.3);
    check_derivatives(&hil, from2, to2, 3.0, 3.0);
    dd.wheel_geometry = axle_ahead;
    check_derivatives(&dd, paper_from, paper_to, 4.0, hypot(1.5, 0.4));
    check_derivatives(&dd, from2, to2, 5.0, 1.3);
}

/* Off the axle: the flat point is the axle line's point nearest the origin,
 * and the origin's reference starts and ends on the given postures. */
static void test_an_origin_off_the_axle_plans_its_flat_point(void **state)
{
    static const double body[6] = { 1, 0, 0, 0, 0, 1 };
    ws_model m = fake_model(body, 2, 2);
    const double from[3] = { 0.2, 0.1, 0.5 }, to[3] = { 1.5, -0.4, 1.0 };
    ws_plan_axes ax;
    ws_plan pl;
    ws_ref r;
    (void)state;
    m.wheel_geometry = axle_ahead;
    assert_int_equal(ws_plan_find_axes(&m, no_params, &ax, NULL), 0);
    /* 0.18 - 0.18 cos^2(pi/2): rounding of the O(0.2) products, 1e-16. */
    assert_true(fabs(ax.c[0] - 0.18) < 1e-15 && fabs(ax.c[1]) < 1e-15);
    assert_true(fabs(ax.f[0] - 1.0) < 1e-15 && fabs(ax.f[1]) < 1e-15);
    /* nu = (v_x, omega) of the origin: v_x = v, omega = omega, and the
     * origin's lateral speed -0.18 omega enters no row. */
    assert_true(fabs(ax.G[0] - 1.0) < 1e-15 && fabs(ax.G[1]) < 1e-15);
    assert_true(fabs(ax.G[2]) < 1e-15 && ax.G[3] == 1.0);
    assert_int_equal(ws_plan_init(&pl, &m, no_params, from, to, 4.0, 1.5), 0);
    ws_plan_eval(&pl, 0.0, &r);
    assert_true(fabs(r.x - from[0]) < 1e-15 && fabs(r.y - from[1]) < 1e-15);
    assert_true(fabs(r.cx - (from[0] + 0.18 * cos(from[2]))) < 1e-15);
    assert_true(fabs(r.cy - (from[1] + 0.18 * sin(from[2]))) < 1e-15);
    ws_plan_eval(&pl, 4.0, &r);
    assert_true(fabs(r.x - to[0]) < 1e-14 && fabs(r.y - to[1]) < 1e-14);
    assert_true(fabs(ws_wrap_angle(r.theta - to[2])) < 1e-9);
}

/* ---- heading continuity ----------------------------------------------- */

static void test_heading_stays_continuous_through_plus_minus_pi(void **state)
{
    /* Facing world -y at theta = 3 (HILARE axes), a goal off to the left
     * swings the heading up through pi and back: a wrapped heading would
     * jump by 2 pi. */
    ws_model m = fake_model(hilare_like_body, 2, 2);
    const double from[3] = { 0, 0, 3.0 }, to[3] = { 0.8, -1.5, 3.0 };
    ws_plan pl;
    ws_ref prev, r;
    double t, lo = 1e9, hi = -1e9;
    int i;
    (void)state;
    assert_int_equal(ws_plan_init(&pl, &m, no_params, from, to, 2.0, 1.7), 0);
    ws_plan_eval(&pl, 0.0, &prev);
    for (i = 1; i <= 20000; i++) {
        t = 2.0 * i / 20000;
        ws_plan_eval(&pl, t, &r);
        /* |omega_r| dt stays below 1e-2 rad here: a 2 pi jump cannot hide. */
        assert_true(fabs(r.theta - prev.theta) < 1e-2);
        if (r.theta < lo) lo = r.theta;
        if (r.theta > hi) hi = r.theta;
        prev = r;
    }
    assert_true(hi > PI + 0.1);   /* it really crossed pi */
    assert_true(lo > 3.0 - 1e-9); /* and turned back without overshoot */
    assert_true(fabs(r.theta - 3.0) < 1e-9);
}

/* The start heading is kept as given, not wrapped into (-pi, pi]. */
static void test_heading_starts_unwrapped(void **state)
{
    ws_model m = fake_model(diffdrive_like_body, 2, 2);
    const double from[3] = { 0, 0, 4 * PI + 0.2 }, to[3] = { 1, 1, 0.2 };
    ws_plan pl;
    ws_ref r;
    (void)state;
    assert_int_equal(ws_plan_init(&pl, &m, no_params, from, to, 2.0, 1.0), 0);
    ws_plan_eval(&pl, 0.0, &r);
    assert_true(fabs(r.theta - from[2]) < 1e-14);
    ws_plan_eval(&pl, 2.0, &r);
    assert_true(fabs(ws_wrap_angle(r.theta - to[2])) < 1e-9);
}

/* ---- refusals ----------------------------------------------------------- */

static void test_plan_refuses_models_it_cannot_drive(void **state)
{
    static const double three[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    static const double dependent[6] = { 1, 0, 0, 2, 0, 0 };
    ws_model omni = fake_model(three, 3, 3);
    ws_model one_input = fake_model(diffdrive_like_body, 2, 1);
    ws_model no_wheels = fake_model(diffdrive_like_body, 2, 2);
    ws_model steered = fake_model(diffdrive_like_body, 2, 2);
    ws_model rows = fake_model(dependent, 2, 2);
    ws_plan pl;
    const char *why = NULL;
    ws_plan_axes ax;
    (void)state;
    no_wheels.nwheel = 0;
    steered.mobility_degree = 1;
    steered.steer_degree = 1;
    assert_int_equal(ws_plan_init(&pl, &omni, no_params, paper_from, paper_to, 4, 1), GSL_EINVAL);
    assert_int_equal(ws_plan_init(&pl, &one_input, no_params, paper_from, paper_to, 4, 1), GSL_EINVAL);
    assert_int_equal(ws_plan_init(&pl, &no_wheels, no_params, paper_from, paper_to, 4, 1), GSL_EINVAL);
    assert_int_equal(ws_plan_init(&pl, &steered, no_params, paper_from, paper_to, 4, 1), GSL_EINVAL);
    assert_int_equal(ws_plan_init(&pl, &rows, no_params, paper_from, paper_to, 4, 1), GSL_EINVAL);
    assert_int_equal(ws_plan_find_axes(&steered, no_params, &ax, &why), GSL_EINVAL);
    assert_true(why && strstr(why, "(2,0)"));
}

/* Any velocity rows that span the motion map to (v, omega) through G:
 * swapped, scaled or mixed with the yaw rate. */
static void test_plan_maps_any_velocity_rows(void **state)
{
    static const double spin_first[6] = { 0, 0, 1, 1, 0, 0 };
    static const double scaled_mixed[6] = { 2, 0, 0.1, 0, 0, 1 };
    ws_model swapped = fake_model(spin_first, 2, 2);
    ws_model mixed = fake_model(scaled_mixed, 2, 2);
    ws_plan_axes ax;
    (void)state;
    assert_int_equal(ws_plan_find_axes(&swapped, no_params, &ax, NULL), 0);
    /* cos(pi/2) = 6e-17 in double tilts the axle by that much: 1e-15. */
    assert_true(fabs(ax.G[0]) < 1e-15 && ax.G[1] == 1.0 && fabs(ax.G[2] - 1.0) < 1e-15 && fabs(ax.G[3]) < 1e-15);
    assert_true(fabs(ax.f[0] - 1.0) < 1e-15 && fabs(ax.f[1]) < 1e-15);
    assert_int_equal(ws_plan_find_axes(&mixed, no_params, &ax, NULL), 0);
    assert_true(fabs(ax.G[0] - 2.0) < 1e-15 && fabs(ax.G[1] - 0.1) < 1e-15);
    assert_true(fabs(ax.G[2]) < 1e-15 && ax.G[3] == 1.0);
}

static void test_plan_refuses_bad_times_and_gains(void **state)
{
    ws_model m = fake_model(hilare_like_body, 2, 2);
    const double nan_pose[3] = { NAN, 0, 0 };
    ws_plan pl;
    (void)state;
    assert_int_equal(ws_plan_init(&pl, &m, no_params, paper_from, paper_to, 0.0, 1.0), GSL_EINVAL);
    assert_int_equal(ws_plan_init(&pl, &m, no_params, paper_from, paper_to, -1.0, 1.0), GSL_EINVAL);
    assert_int_equal(ws_plan_init(&pl, &m, no_params, paper_from, paper_to, INFINITY, 1.0), GSL_EINVAL);
    assert_int_equal(ws_plan_init(&pl, &m, no_params, paper_from, paper_to, 4.0, 0.0), GSL_EINVAL);
    assert_int_equal(ws_plan_init(&pl, &m, no_params, paper_from, paper_to, 4.0, NAN), GSL_EINVAL);
    assert_int_equal(ws_plan_init(&pl, &m, no_params, nan_pose, paper_to, 4.0, 1.0), GSL_EINVAL);
}

/* A goal straight behind the robot with the same heading puts the cubic on
 * one line, going out and back: its tangent vanishes twice (cusps). */
static void test_plan_refuses_a_path_with_a_cusp(void **state)
{
    ws_model m = fake_model(hilare_like_body, 2, 2);
    const double behind[3] = { 0, -1, 0 };
    ws_plan pl;
    (void)state;
    assert_int_equal(ws_plan_init(&pl, &m, no_params, paper_from, behind, 4.0, 1.0), GSL_ESING);
}

static void test_wrap_angle_maps_into_half_open_interval(void **state)
{
    (void)state;
    assert_true(fabs(ws_wrap_angle(2 * PI + 0.1) - 0.1) < 1e-15);
    assert_true(fabs(ws_wrap_angle(-2 * PI - 0.1) + 0.1) < 1e-15);
    assert_true(ws_wrap_angle(PI) > 0.0);
    assert_true(ws_wrap_angle(-PI) > 0.0);
    assert_true(fabs(fabs(ws_wrap_angle(101 * PI)) - PI) < 1e-12);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_plan_starts_and_ends_at_rest_on_the_given_poses),
        cmocka_unit_test(test_plan_holds_the_goal_after_tf),
        cmocka_unit_test(test_plan_starts_along_the_models_forward_axis),
        cmocka_unit_test(test_plan_derivatives_match_finite_differences),
        cmocka_unit_test(test_heading_stays_continuous_through_plus_minus_pi),
        cmocka_unit_test(test_heading_starts_unwrapped),
        cmocka_unit_test(test_plan_refuses_models_it_cannot_drive),
        cmocka_unit_test(test_plan_maps_any_velocity_rows),
        cmocka_unit_test(test_an_origin_off_the_axle_plans_its_flat_point),
        cmocka_unit_test(test_plan_refuses_bad_times_and_gains),
        cmocka_unit_test(test_plan_refuses_a_path_with_a_cusp),
        cmocka_unit_test(test_wrap_angle_maps_into_half_open_interval),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
