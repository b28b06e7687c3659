/* test_number_output.c: the runtime's number output. ws_format_double
 * (runtime/io/shortest_double.h) must read back bit for bit through strtod,
 * on random bit patterns at every exponent and on the special values, and
 * never be longer than %.17g; ws_line (runtime/io/line_buf.h) must write the
 * fields of lines longer than its buffer in order and report a write
 * error. */
#include <locale.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "line_buf.h"
#include "shortest_double.h"

static uint64_t bits_of(double v)
{
    uint64_t u;
    memcpy(&u, &v, sizeof u);
    return u;
}

static double from_bits(uint64_t u)
{
    double v;
    memcpy(&v, &u, sizeof v);
    return v;
}

/* xorshift64: a fixed seed, so a failure repeats. */
static uint64_t next(uint64_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return *s;
}

/* Print v, read it back, and check the bits and the length. A NaN's
 * payload has no decimal text: for NaN only NaN-ness and the sign must
 * survive, as with printf. */
static void check_round_trip(double v)
{
    char buf[WS_DOUBLE_BUF], ref[40];
    const int n = ws_format_double(v, buf);
    assert_true(n > 0 && n < WS_DOUBLE_BUF);
    buf[n] = '\0';
    const double back = strtod(buf, NULL);
    if (isnan(v)) {
        assert_true(isnan(back));
        assert_int_equal(signbit(back) != 0, signbit(v) != 0);
    } else if (bits_of(back) != bits_of(v)) {
        fail_msg("%s reads back as %016llx, not %016llx", buf, (unsigned long long)bits_of(back),
                 (unsigned long long)bits_of(v));
    }
    const int nref = snprintf(ref, sizeof ref, "%.17g", v);
    if (n > nref)
        fail_msg("%s is longer than %%.17g's %s", buf, ref);
}

static void test_random_bits_every_exponent(void **state)
{
    uint64_t s = 0x9E3779B97F4A7C15u;
    (void)state;
    /* Every biased exponent, subnormals (0) and inf/NaN (2047) included,
     * both signs, with random significands. */
    for (uint64_t e = 0; e < 2048; e++)
        for (int k = 0; k < 200; k++) {
            const uint64_t sign = (uint64_t)(k & 1) << 63;
            check_round_trip(from_bits(sign | e << 52 | (next(&s) & 0xFFFFFFFFFFFFFu)));
        }
    /* And wholly random patterns. */
    for (int k = 0; k < 200000; k++)
        check_round_trip(from_bits(next(&s)));
}

static void test_special_values(void **state)
{
    const double special[] = {
        0.0, -0.0, INFINITY, -INFINITY, NAN, -NAN,
        5e-324, -5e-324,                              /* smallest subnormal */
        from_bits(0x000FFFFFFFFFFFFFu),               /* largest subnormal */
        2.2250738585072014e-308,                      /* smallest normal */
        1.7976931348623157e308, -1.7976931348623157e308,
        1.0, -1.0, 0.1, 1.0 / 3.0, 2.0 / 3.0, 1e-5, 1e-4, 1e15, 1e16, 1e17, 1e22, 1e23,
        9007199254740993.0, 123456789012345678.0, 0.30000000000000004,
    };
    (void)state;
    for (size_t i = 0; i < sizeof special / sizeof special[0]; i++) {
        check_round_trip(special[i]);
        check_round_trip(nextafter(special[i], INFINITY));
        check_round_trip(nextafter(special[i], -INFINITY));
    }
    /* Every power of ten the format can hold, where the choice between
     * fixed and exponent notation changes. */
    for (int p = -323; p <= 308; p++) {
        char text[16];
        snprintf(text, sizeof text, "1e%d", p);
        const double v = strtod(text, NULL);
        check_round_trip(v);
        check_round_trip(nextafter(v, 0.0));
    }
}

static void test_signs_and_specials_spelled(void **state)
{
    char buf[WS_DOUBLE_BUF];
    int n;
    (void)state;
    n = ws_format_double(-0.0, buf);
    assert_int_equal(n, 2);
    assert_memory_equal(buf, "-0", 2);
    n = ws_format_double(-INFINITY, buf);
    assert_int_equal(n, 4);
    assert_memory_equal(buf, "-inf", 4);
}

/* The program never calls setlocale, but the printer must not depend on
 * that: under a decimal-comma locale the text is the same. */
static void test_locale_independent(void **state)
{
    const double v[] = { 0.5, -1234.5678, 1e-7, 6.02214076e23 };
    char c_text[4][WS_DOUBLE_BUF], de_text[WS_DOUBLE_BUF];
    int c_len[4];
    (void)state;
    for (int i = 0; i < 4; i++)
        c_len[i] = ws_format_double(v[i], c_text[i]);
    if (!setlocale(LC_ALL, "de_DE.UTF-8"))
        skip();
    for (int i = 0; i < 4; i++) {
        assert_int_equal(ws_format_double(v[i], de_text), c_len[i]);
        assert_memory_equal(de_text, c_text[i], (size_t)c_len[i]);
    }
    setlocale(LC_ALL, "C");
}

/* A line of more fields than fit in the buffer arrives whole and in order. */
static void test_long_line(void **state)
{
    enum { N = 3 * WS_LINE_CAP / 8 };
    static double v[N];
    static char text[N * (WS_DOUBLE_BUF + 1) + 16];
    uint64_t s = 12345;
    ws_line l;
    FILE *f = tmpfile();
    (void)state;
    assert_non_null(f);
    ws_line_start(&l, f);
    ws_line_str(&l, "label");
    for (int i = 0; i < N; i++) {
        v[i] = from_bits(next(&s) & 0x7FEFFFFFFFFFFFFFu);
        ws_line_num(&l, v[i]);
    }
    assert_int_equal(ws_line_end(&l, 1), 0);
    rewind(f);
    assert_non_null(fgets(text, sizeof text, f));
    assert_memory_equal(text, "label,", 6);
    char *p = text + 5;
    for (int i = 0; i < N; i++) {
        assert_int_equal(*p, ',');
        const double back = strtod(p + 1, &p);
        assert_true(bits_of(back) == bits_of(v[i]));
    }
    assert_int_equal(*p, '\n');
    assert_int_equal(fgetc(f), EOF);
    fclose(f);
}

static void test_write_error_reported(void **state)
{
    ws_line l;
    FILE *f = fopen("/dev/full", "w");
    (void)state;
    if (!f)
        skip();
    ws_line_start(&l, f);
    ws_line_num(&l, 1.5);
    assert_int_equal(ws_line_end(&l, 1), -1);
    fclose(f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_random_bits_every_exponent),
        cmocka_unit_test(test_special_values),
        cmocka_unit_test(test_signs_and_specials_spelled),
        cmocka_unit_test(test_locale_independent),
        cmocka_unit_test(test_long_line),
        cmocka_unit_test(test_write_error_reported),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
