/* test_sparsity.c: the nonzero patterns that each generated header gives for
 * its Jacobians (<NAME>_<FUNCTION>_<OUTPUT>_NNZ and _NZ(X)), for every model
 * of models/ and tests/models/, at MC_SAMPLES random states, inputs and
 * parameters (model_check.h):
 *   - the X list names each entry once, inside the matrix, and has NNZ of them;
 *   - every entry outside it is exactly 0 at every sample;
 *   - every entry inside it is nonzero at some sample (a structural zero
 *     listed as a nonzero would waste a firmware's work, and would hide a
 *     derivation that lost a term). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "model_check.h"

/* Written by the build: the header of every model, and SPARSITY_MODELS(M),
 * M(name, NAME) for each. */
#include "sparsity_models.h"

#define SEED 0x5350415253ULL /* "SPARS" */

/* The Jacobians of the registry, in the order each sample evaluates them. */
enum { JX, JTAU, JP, DBETA, NJAC };
static const char *const jac_names[NJAC] = {"rhs_jacobian Jx", "rhs_jacobian Jtau", "rhs_param_jacobian Jp",
                                            "steering_jacobian dbeta"};

typedef struct pattern {
    int rows, cols;
    unsigned char *in; /* rows x cols: 1 where the X list names the entry */
    int listed;        /* entries the X list names */
    int twice;         /* entries it names more than once, or outside the matrix */
} pattern;

static void mark(pattern *pt, int r, int c)
{
    if (r < 0 || r >= pt->rows || c < 0 || c >= pt->cols || pt->in[r * pt->cols + c])
        pt->twice++;
    else
        pt->in[r * pt->cols + c] = 1;
    pt->listed++;
}

typedef struct model_patterns {
    const ws_model *m;
    int nnz[NJAC];
    void (*fill[NJAC])(pattern *pt);
} model_patterns;

#define MARK(r, c) mark(pt, (r), (c));
#define FILLS(n, N)                                                                        \
    extern const ws_model n##_model;                                                       \
    static void n##_jx(pattern *pt) { (void)pt; N##_RHS_JACOBIAN_JX_NZ(MARK) }             \
    static void n##_jtau(pattern *pt) { (void)pt; N##_RHS_JACOBIAN_JTAU_NZ(MARK) }         \
    static void n##_jp(pattern *pt) { (void)pt; N##_RHS_PARAM_JACOBIAN_JP_NZ(MARK) }       \
    static void n##_dbeta(pattern *pt) { (void)pt; N##_STEERING_JACOBIAN_DBETA_NZ(MARK) }
#define ENTRY(n, N)                                                                          \
    {&n##_model,                                                                             \
     {N##_RHS_JACOBIAN_JX_NNZ, N##_RHS_JACOBIAN_JTAU_NNZ, N##_RHS_PARAM_JACOBIAN_JP_NNZ,     \
      N##_STEERING_JACOBIAN_DBETA_NNZ},                                                      \
     {n##_jx, n##_jtau, n##_jp, n##_dbeta}},

SPARSITY_MODELS(FILLS)
static const model_patterns models[] = {SPARSITY_MODELS(ENTRY)};
#define NMODELS ((int)(sizeof models / sizeof models[0]))

static void shapes(const ws_model *m, int rows[NJAC], int cols[NJAC])
{
    int nx = m->nq + m->nnu;
    rows[JX] = rows[JTAU] = rows[JP] = nx;
    cols[JX] = nx;
    cols[JTAU] = m->ntau;
    cols[JP] = m->nparam;
    rows[DBETA] = m->nsteerable;
    cols[DBETA] = m->nsteer;
}

/* Every Jacobian at one random point, each into out[k]. */
static void evaluate(const ws_model *m, mc_rng *rng, double *out[NJAC])
{
    int nx = m->nq + m->nnu;
    double p[m->nparam + 1], x[nx], tau[m->ntau + 1];
    mc_random_params(m, rng, p);
    mc_random_state(m, rng, x);
    mc_random_tau(m, rng, tau);
    m->rhs_jacobian(x, tau, p, out[JX], out[JTAU]);
    m->rhs_param_jacobian(x, tau, p, out[JP]);
    m->steering_jacobian(x, p, out[DBETA]);
}

static void check_model(const model_patterns *mp)
{
    const ws_model *m = mp->m;
    int rows[NJAC], cols[NJAC];
    pattern pt[NJAC];
    double *out[NJAC];
    unsigned char *seen[NJAC];
    shapes(m, rows, cols);
    assert_non_null(m->rhs_jacobian);
    assert_non_null(m->rhs_param_jacobian);
    assert_non_null(m->steering_jacobian);
    for (int k = 0; k < NJAC; k++) {
        size_t n = (size_t)(rows[k] * cols[k]) + 1;
        pt[k] = (pattern){rows[k], cols[k], calloc(n, 1), 0, 0};
        out[k] = calloc(n, sizeof(double));
        seen[k] = calloc(n, 1);
        assert_true(pt[k].in && out[k] && seen[k]);
        mp->fill[k](&pt[k]);
        if (pt[k].twice || pt[k].listed != mp->nnz[k])
            fail_msg("%s %s: the X list names %d entries, %d of them twice or outside the %d x %d matrix; NNZ is %d",
                     m->name, jac_names[k], pt[k].listed, pt[k].twice, rows[k], cols[k], mp->nnz[k]);
    }
    mc_rng rng;
    mc_rng_seed(&rng, SEED);
    for (int i = 0; i < MC_SAMPLES; i++) {
        evaluate(m, &rng, out);
        for (int k = 0; k < NJAC; k++)
            for (int e = 0; e < rows[k] * cols[k]; e++) {
                if (out[k][e] != 0.0) seen[k][e] = 1;
                if (!pt[k].in[e] && out[k][e] != 0.0)
                    fail_msg("%s %s: entry (%d, %d) is outside the pattern but %.17g at sample %d", m->name,
                             jac_names[k], e / cols[k], e % cols[k], out[k][e], i);
            }
    }
    for (int k = 0; k < NJAC; k++) {
        for (int e = 0; e < rows[k] * cols[k]; e++)
            if (pt[k].in[e] && !seen[k][e])
                fail_msg("%s %s: entry (%d, %d) is in the pattern but 0 at all %d samples", m->name, jac_names[k],
                         e / cols[k], e % cols[k], MC_SAMPLES);
        printf("%-20s %-24s %4d of %4d entries nonzero\n", m->name, jac_names[k], mp->nnz[k], rows[k] * cols[k]);
        free(pt[k].in);
        free(out[k]);
        free(seen[k]);
    }
}

static void test_jacobian_patterns_are_the_structural_nonzeros(void **state)
{
    (void)state;
    assert_true(NMODELS > 0);
    for (int k = 0; k < NMODELS; k++) check_model(&models[k]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_jacobian_patterns_are_the_structural_nonzeros),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
