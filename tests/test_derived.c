/* test_derived.c: derived parameters (the descriptor's derive_params, which
 * calls the generated <name>_derive_params). On the payload model
 * (tests/models/payload.toml), at random base values, the derived fields
 * must be the model file's formulas for a platform carrying a payload,
 * evaluated here from the same base values; on every model of the registry,
 * recomputing the defaults must give the defaults, and a base field must
 * never change. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "wheel_model.h"

#define MAX_PARAM 64
#define DRAWS 1000
/* The derived fields are a few sums, products and one division of the base
 * ones, evaluated in another order than here: rounding only, some ulps. */
#define RTOL 1e-14

static const ws_model *model_named(const char *name)
{
    const ws_model *const *mp;
    for (mp = ws_models; *mp; mp++)
        if (strcmp((*mp)->name, name) == 0)
            return *mp;
    fail_msg("no model %s in the registry", name);
    return NULL;
}

static int index_of(const ws_model *m, const char *name)
{
    int k;
    for (k = 0; k < m->nparam; k++)
        if (strcmp(m->param_names[k], name) == 0)
            return k;
    fail_msg("model %s has no parameter %s", m->name, name);
    return -1;
}

/* scale: the size of the terms that the value sums, which bounds its rounding
 * error where they cancel (c_x of a payload balancing the body). */
static void assert_close(const char *what, double got, double want, double scale)
{
    if (!(fabs(got - want) <= RTOL * scale))
        fail_msg("%s = %.17g, the formula gives %.17g", what, got, want);
}

static double uniform(double lo, double hi)
{
    return lo + (hi - lo) * ((double)rand() / RAND_MAX);
}

static void payload_formulas(void **state)
{
    const ws_model *m = model_named("payload");
    double p[MAX_PARAM];
    int n;
    (void)state;
    assert_non_null(m->derive_params);
    assert_true(m->nparam <= MAX_PARAM);
    srand(20);
    for (n = 0; n < DRAWS; n++) {
        const int mb = index_of(m, "m_b"), ab = index_of(m, "a_b"), mp = index_of(m, "m_p");
        const int xp = index_of(m, "x_p"), ip = index_of(m, "I_p");
        double m_c, c_x, I_b, I_c;
        m->params_default(p);
        p[mb] = uniform(1, 50);
        p[ab] = uniform(-0.2, 0.2);
        p[mp] = uniform(0, 20);
        p[xp] = uniform(-0.3, 0.3);
        p[ip] = uniform(0, 0.1);
        m->derive_params(p);
        m_c = p[mb] + p[mp];
        c_x = (p[mb] * p[ab] + p[mp] * p[xp]) / m_c;
        I_b = p[mb] * (0.45 * 0.45 + 0.38 * 0.38) / 12.0;
        I_c = I_b + p[mb] * (p[ab] - c_x) * (p[ab] - c_x) + p[ip] + p[mp] * (p[xp] - c_x) * (p[xp] - c_x);
        assert_close("m_c", p[index_of(m, "m_c")], m_c, m_c);
        assert_close("c_x", p[index_of(m, "c_x")], c_x, (fabs(p[mb] * p[ab]) + fabs(p[mp] * p[xp])) / m_c);
        assert_close("I_b", p[index_of(m, "I_b")], I_b, I_b);
        assert_close("I_c", p[index_of(m, "I_c")], I_c, I_c);
    }
}

/* Every model: derive_params is present exactly when a parameter is
 * derived, keeps the base fields and reproduces the defaults (which no
 * model's sums cancel to nothing). */
static void defaults_reproduced(void **state)
{
    const ws_model *const *mp;
    (void)state;
    for (mp = ws_models; *mp; mp++) {
        const ws_model *m = *mp;
        double d[MAX_PARAM], p[MAX_PARAM];
        int k, derived = 0;
        assert_true(m->nparam <= MAX_PARAM);
        for (k = 0; m->param_expr && k < m->nparam; k++)
            derived += m->param_expr[k][0] != '\0';
        assert_int_equal(m->derive_params != NULL, derived > 0);
        if (!m->derive_params)
            continue;
        m->params_default(d);
        memcpy(p, d, sizeof(double) * (size_t)m->nparam);
        m->derive_params(p);
        for (k = 0; k < m->nparam; k++) {
            if (m->param_expr[k][0] == '\0' && p[k] != d[k])
                fail_msg("%s: base parameter %s changed", m->name, m->param_names[k]);
            if (!(fabs(p[k] - d[k]) <= RTOL * fabs(d[k])))
                fail_msg("%s: %s = %s: derived %.17g, default %.17g", m->name, m->param_names[k],
                         m->param_expr[k], p[k], d[k]);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(payload_formulas),
        cmocka_unit_test(defaults_reproduced),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
