/* test_footprint.c: the footprint (runtime/io/footprint.c) of the unicycle
 * test model, with a castor and an off-centre mass added: the outline, the
 * wheel bars in the world frame, a castor turned by its angle, and the mass
 * centre from the mass matrix, against values worked out by hand from the
 * conventions of wheel_model.h. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "footprint.h"

extern const ws_model unicycle_model;

/* The values are sums of a few products of numbers of order 1 with the
 * sines and cosines of multiples of pi/2: a few ulp of 2, 4e-15, covers
 * their rounding. */
#define TOL 4e-15
#define assert_near(a, b) assert_true(fabs((a) - (b)) <= TOL)

/* Mass centre at (A, B) in the body frame: T's cross terms give
 * M[x,theta] = -m (A sin + B cos), M[y,theta] = m (A cos - B sin). */
enum { NQ = 5 };
static const double A = 0.3, B = 0.1;

static void offset_mass_matrix(const double q[], const double p[], double M[])
{
    const double c = cos(q[2]), s = sin(q[2]);
    int i;
    for (i = 0; i < NQ * NQ; i++)
        M[i] = 0.0;
    M[0] = M[NQ + 1] = p[0];
    M[2] = M[2 * NQ] = -p[0] * (A * s + B * c);
    M[NQ + 2] = M[2 * NQ + 1] = p[0] * (A * c - B * s);
    M[2 * NQ + 2] = p[1];
}

/* The unicycle's two fixed wheels (at (0, -+1), axles along body y, radius
 * 1), then a castor whose steering axis is at (-1, 0), with alpha = pi,
 * offset 0.5 and radius 0.25, steered by q[4] (a stand-in coordinate). */
static const char *const names[] = { "right", "left", "castor" };
static const int types[] = { WS_WHEEL_FIXED, WS_WHEEL_FIXED, WS_WHEEL_CASTOR };
static const int steer_q1[] = { 0, 0, 5 };
static const int steerable1[] = { 0, 0, 0 };

static void geometry(const double p[], double out[])
{
    static const double g[3][WS_WHEEL_NGEO] = {
        { 0.0, -1.0, 1.5707963267948966, 0.0, 1.0 },
        { 0.0, 1.0, 1.5707963267948966, 0.0, 1.0 },
        { -1.0, 0.0, 3.141592653589793, 0.5, 0.25 },
    };
    (void)p;
    memcpy(out, g, sizeof g);
}

static ws_model model(void)
{
    ws_model m = unicycle_model;
    m.nwheel = 3;
    m.wheel_names = names;
    m.wheel_type = types;
    m.wheel_steer_q1 = steer_q1;
    m.wheel_steerable1 = steerable1;
    m.wheel_geometry = geometry;
    m.mass_matrix = offset_mass_matrix;
    return m;
}

/* Parse the segment lines of one block written to f. */
typedef struct seg { char part[16], name[16]; double x1, y1, x2, y2; } seg;

static int read_block(FILE *f, seg *s, int max)
{
    char line[512];
    int n = 0;
    rewind(f);
    while (fgets(line, sizeof line, f) && n < max) {
        char *c1, *c2;
        double t;
        if (line[0] == '#' || line[0] == 't' || line[0] == '\n')
            continue;
        c1 = strchr(line, ',');
        c2 = c1 ? strchr(c1 + 1, ',') : NULL;
        assert_non_null(c2);
        *c1 = *c2 = ' ';
        assert_int_equal(sscanf(line, "%lf %15s %15[^,],%lf,%lf,%lf,%lf", &t, s[n].part, s[n].name,
                                &s[n].x1, &s[n].y1, &s[n].x2, &s[n].y2), 7);
        n++;
    }
    return n;
}

static void test_outline_is_the_padded_hull(void **state)
{
    ws_model m = model();
    ws_footprint fp;
    double p[3];
    int k;
    (void)state;
    m.params_default(p);
    assert_int_equal(ws_footprint_init(&fp, &m, p), 0);
    /* Points: the fixed bars' ends (+-1, +-1) and the castor axis (-1, 0),
     * each padded by half the largest radius, 0.5. Every hull vertex lies
     * within [-1.5, 1.5]^2, each side of that square is reached, and the
     * polygon turns counter-clockwise. */
    assert_true(fp.nhull >= 8);
    for (k = 0; k < fp.nhull; k++) {
        const double *a = fp.hull + 2 * k, *b = fp.hull + 2 * ((k + 1) % fp.nhull),
                     *c = fp.hull + 2 * ((k + 2) % fp.nhull);
        assert_true(fabs(a[0]) <= 1.5 + TOL && fabs(a[1]) <= 1.5 + TOL);
        assert_true((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) > 0.0);
    }
    {
        double xmin = 9, xmax = -9, ymin = 9, ymax = -9;
        for (k = 0; k < fp.nhull; k++) {
            xmin = fmin(xmin, fp.hull[2 * k]);
            xmax = fmax(xmax, fp.hull[2 * k]);
            ymin = fmin(ymin, fp.hull[2 * k + 1]);
            ymax = fmax(ymax, fp.hull[2 * k + 1]);
        }
        assert_near(xmin, -1.5);
        assert_near(xmax, 1.5);
        assert_near(ymin, -1.5);
        assert_near(ymax, 1.5);
    }
    ws_footprint_free(&fp);
}

static void test_block_in_the_world_frame(void **state)
{
    ws_model m = model();
    ws_footprint fp;
    double p[3];
    /* Pose (1, 2, pi/2); castor angle beta = pi/2 (q[4]). */
    const double q[NQ] = { 1.0, 2.0, 1.5707963267948966, 0.0, 1.5707963267948966 };
    seg s[32];
    FILE *f = tmpfile();
    int n, k, nout = 0;
    (void)state;
    assert_non_null(f);
    m.params_default(p);
    assert_int_equal(ws_footprint_init(&fp, &m, p), 0);
    assert_int_equal(ws_footprint_header(f, &fp), 0);
    assert_int_equal(ws_footprint_block(f, &fp, 0.5, q, 1, 1), 0);
    n = read_block(f, s, 32);
    for (k = 0; k < n && strcmp(s[k].part, "outline") == 0; k++)
        nout++;
    assert_int_equal(nout, fp.nhull);
    assert_int_equal(n, nout + 3 + 1);

    /* Right wheel: body (0, -1) -> world (1, 2) + R(pi/2)(0, -1) = (2, 2);
     * its bar runs along R(pi/2)(-1, 0) = (0, -1), length 2. */
    assert_string_equal(s[nout].name, "right");
    assert_near(0.5 * (s[nout].x1 + s[nout].x2), 2.0);
    assert_near(0.5 * (s[nout].y1 + s[nout].y2), 2.0);
    assert_near(fabs(s[nout].y2 - s[nout].y1), 2.0);
    assert_near(s[nout].x2 - s[nout].x1, 0.0);
    /* Castor: wheel angle alpha + beta = 3 pi/2, so its centre is the axis
     * plus 0.5 (sin, -cos)(3 pi/2) = (-1.5, 0) in the body frame, that is
     * (1, 0.5) in the world, and it rolls along body (1, 0), world (0, 1). */
    assert_string_equal(s[nout + 2].name, "castor");
    assert_near(0.5 * (s[nout + 2].x1 + s[nout + 2].x2), 1.0);
    assert_near(0.5 * (s[nout + 2].y1 + s[nout + 2].y2), 0.5);
    assert_near(fabs(s[nout + 2].y2 - s[nout + 2].y1), 0.5);
    assert_near(s[nout + 2].x2 - s[nout + 2].x1, 0.0);
    /* Mass centre: (1, 2) + R(pi/2)(0.3, 0.1) = (0.9, 2.3). */
    assert_string_equal(s[nout + 3].part, "com");
    assert_near(s[nout + 3].x1, 0.9);
    assert_near(s[nout + 3].y1, 2.3);
    assert_true(s[nout + 3].x2 == s[nout + 3].x1 && s[nout + 3].y2 == s[nout + 3].y1);
    fclose(f);
    ws_footprint_free(&fp);
}

static void test_no_geometry_refused(void **state)
{
    ws_model m = model();
    ws_footprint fp;
    double p[3];
    (void)state;
    m.wheel_geometry = NULL;
    m.params_default(p);
    assert_int_not_equal(ws_footprint_init(&fp, &m, p), 0);
    ws_footprint_free(&fp);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_outline_is_the_padded_hull),
        cmocka_unit_test(test_block_in_the_world_frame),
        cmocka_unit_test(test_no_geometry_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
