/* test_dense.c: the Hermite interpolant over step ends (runtime/sim/dense.c):
 * which intervals it fits when, exactness on polynomials of its degree, its
 * error's order in h, and that its error estimate bounds the true error. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <cmocka.h>

#include "dense.h"

#define N 2

static double mem[1024];

/* y = (sin 3t, exp(-t) cos t) and its derivative. */
static void smooth(double t, double y[N], double f[N])
{
    y[0] = sin(3.0 * t);
    f[0] = 3.0 * cos(3.0 * t);
    y[1] = exp(-t) * cos(t);
    f[1] = -exp(-t) * (cos(t) + sin(t));
}

/* Uneven steps, as a step size controller leaves them: t_k for k = 0, 1, ... */
static double node_time(int k, double h)
{
    return h * (k + 0.3 * sin(1.7 * k));
}

static void test_intervals_are_fitted_in_order_once_their_stencil_is_in(void **state)
{
    ws_dense d;
    double y[N], f[N];
    int k, fitted = 0;
    (void)state;
    assert_true(ws_dense_size(N) <= sizeof mem / sizeof mem[0]);
    ws_dense_init(&d, N, mem);
    ws_dense_clear(&d);
    for (k = 0; k < 9; k++) {
        int nodes;
        smooth(node_time(k, 0.1), y, f);
        ws_dense_push(&d, node_time(k, 0.1), y, f);
        while ((nodes = ws_dense_fit_next(&d, 0, -HUGE_VAL)) > 0) {
            /* Each interval once, in order, with the full stencil, as soon
             * as its stencil is in: from k to k + 1 with two step ends
             * beyond, and at the start, where nothing lies before k, more. */
            const int last = fitted >= 2 ? fitted + 3 : WS_DENSE_NODES - 1;
            assert_int_equal(nodes, WS_DENSE_NODES);
            assert_true(d.ta == node_time(fitted, 0.1) && d.tb == node_time(fitted + 1, 0.1));
            assert_int_equal(k, last);
            fitted++;
        }
    }
    /* Nodes 0..8: intervals up to 5 (from 5 to 6, with 7 and 8 ahead) are in. */
    assert_int_equal(fitted, 6);
    /* At the stretch's end the rest, with the nodes there are. */
    while (ws_dense_fit_next(&d, 1, -HUGE_VAL) > 0)
        fitted++;
    assert_int_equal(fitted, 8);
    assert_true(d.tb == node_time(8, 0.1));
    assert_int_equal(ws_dense_fit_next(&d, 1, -HUGE_VAL), 0);
}

static void test_a_short_stretch_gets_the_nodes_it_has(void **state)
{
    ws_dense d;
    double y[N], f[N];
    (void)state;
    ws_dense_init(&d, N, mem);
    ws_dense_clear(&d);
    smooth(0.0, y, f);
    ws_dense_push(&d, 0.0, y, f);
    assert_int_equal(ws_dense_fit_next(&d, 1, -HUGE_VAL), 0);   /* one node: no interval */
    smooth(0.1, y, f);
    ws_dense_push(&d, 0.1, y, f);
    assert_int_equal(ws_dense_fit_next(&d, 0, -HUGE_VAL), 0);   /* waits for more */
    assert_int_equal(ws_dense_fit_next(&d, 1, -HUGE_VAL), 2);   /* a cubic */
    assert_int_equal(ws_dense_error_order(&d), 3);
}

/* Every polynomial of degree 2 WS_DENSE_NODES - 1 is its own interpolant;
 * rounding of values of order 1 leaves it exact to a few 1e-15. */
static void test_polynomials_of_its_degree_are_reproduced(void **state)
{
    const int deg = 2 * WS_DENSE_NODES - 1;
    ws_dense d;
    double y[N], f[N], p[N];
    int k, j;
    (void)state;
    ws_dense_init(&d, N, mem);
    ws_dense_clear(&d);
    for (k = 0; k < WS_DENSE_NODES; k++) {
        const double t = node_time(k, 0.2);
        for (j = 0; j < N; j++) {
            /* (t - 0.5)^deg and a second polynomial with another centre */
            const double c = j ? 0.2 : 0.5;
            y[j] = pow(t - c, deg);
            f[j] = deg * pow(t - c, deg - 1);
        }
        ws_dense_push(&d, t, y, f);
    }
    assert_int_equal(ws_dense_fit_next(&d, 0, -HUGE_VAL), WS_DENSE_NODES);
    for (k = 0; k <= 10; k++) {
        const double t = d.ta + 0.1 * k * (d.tb - d.ta);
        ws_dense_eval(&d, t, p);
        for (j = 0; j < N; j++)
            assert_true(fabs(p[j] - pow(t - (j ? 0.2 : 0.5), deg)) < 1e-14);
    }
}

/* The largest error over an interior interval of steps h, and the largest
 * estimate there, in units of atol = 1, rtol = 0. */
static void worst(double h, double *err, double *est)
{
    ws_dense d;
    double y[N], f[N], p[N], exact[N];
    int k, j, found = 0;
    ws_dense_init(&d, N, mem);
    ws_dense_clear(&d);
    /* Up to the interval from node 3 to 4, inside the stretch: nodes 1 to 6. */
    for (k = 0; k < 8 && !found; k++) {
        smooth(node_time(k, h), y, f);
        ws_dense_push(&d, node_time(k, h), y, f);
        while (!found && ws_dense_fit_next(&d, 0, -HUGE_VAL) > 0)
            found = d.ta == node_time(3, h);
    }
    assert_true(found && d.nz == 2 * WS_DENSE_NODES);
    *err = *est = 0.0;
    for (k = 1; k < 20; k++) {
        const double t = d.ta + 0.05 * k * (d.tb - d.ta);
        ws_dense_eval(&d, t, p);
        smooth(t, exact, f);
        for (j = 0; j < N; j++)
            *err = fmax(*err, fabs(p[j] - exact[j]));
        *est = fmax(*est, ws_dense_error(&d, t, 1.0, 0.0));
    }
}

static void test_the_error_falls_as_h_to_the_twelfth_under_its_estimate(void **state)
{
    double e1, s1, e2, s2;
    (void)state;
    worst(0.2, &e1, &s1);
    worst(0.1, &e2, &s2);
    /* The estimate (the degree-9 interpolant's error) bounds the degree-11 one. */
    assert_true(e1 > 0.0 && e1 <= s1);
    assert_true(e2 <= s2);
    /* Halving h divides an O(h^12) error by 4096: at least 2^10 allows for
     * the higher terms at h = 0.2 and the uneven spacing. */
    assert_true(e1 / e2 > 1024.0);
    /* And the estimate, O(h^10), by about 1024: at least 2^8. */
    assert_true(s1 / s2 > 256.0 && s1 / s2 < 4096.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_intervals_are_fitted_in_order_once_their_stencil_is_in),
        cmocka_unit_test(test_a_short_stretch_gets_the_nodes_it_has),
        cmocka_unit_test(test_polynomials_of_its_degree_are_reproduced),
        cmocka_unit_test(test_the_error_falls_as_h_to_the_twelfth_under_its_estimate),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
