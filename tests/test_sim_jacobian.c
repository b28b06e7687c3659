/* test_sim_jacobian.c: the Jacobian that the simulator hands GSL's implicit
 * steppers (ws_sim_jacobian), for every model with rhs_jacobian, against
 * central differences of the closed loop it integrates:
 *   y = [q; nu; W],  y' = f(t, y) = [rhs(x, tau(t, x)); tau . dphi_driven].
 * The torque law is affine, tau = tau0 + K x + c t, so that the simulator's
 * own differences of it are exact but for rounding, which the bound below
 * counts; the generated Jx and Jtau themselves are checked against
 * differences of rhs in test_firmware_api.c. The same check must notice a
 * deliberately wrong model Jacobian; a held or saturated torque has no
 * derivative; a model without rhs_jacobian is refused. */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>
#include <gsl/gsl_errno.h>

#include "model_check.h"
#include "sim.h"

#define SEED 0x53494d4a4143ULL  /* "SIMJAC" */
#define SAMPLES 100
#define MAX_NX 32
#define MAX_TAU 8
#define FOR_EACH_MODEL(m) for (const ws_model *const *mp_ = ws_models; (m = *mp_) != NULL; mp_++)

/* The affine torque law and its model. */
typedef struct law {
    const ws_model *m;
    double tau0[MAX_TAU], K[MAX_TAU * MAX_NX], c[MAX_TAU];
} law;

static int affine(void *ctx, double t, const double x[], const ws_dynamics *plant, double tau[])
{
    const law *l = ctx;
    (void)plant;
    int nx = l->m->nq + l->m->nnu;
    for (int k = 0; k < l->m->ntau; k++) {
        tau[k] = l->tau0[k] + l->c[k] * t;
        for (int j = 0; j < nx; j++) tau[k] += l->K[k * nx + j] * x[j];
    }
    return 0;
}

/* |tau0| + sum |K x| + |c t| per input: the size of the terms of tau. */
static void affine_terms(const law *l, double t, const double x[], double T[])
{
    int nx = l->m->nq + l->m->nnu;
    for (int k = 0; k < l->m->ntau; k++) {
        T[k] = fabs(l->tau0[k]) + fabs(l->c[k] * t);
        for (int j = 0; j < nx; j++) T[k] += fabs(l->K[k * nx + j] * x[j]);
    }
}

/* The closed loop, written out here independently of runtime/sim/. */
static void closed_loop(const ws_model *m, const double p[], const law *l, double t, const double y[],
                        double f[])
{
    int nx = m->nq + m->nnu;
    double tau[MAX_TAU];
    affine((void *)l, t, y, NULL, tau);
    m->rhs(y, tau, p, f);
    f[nx] = 0;
    if (m->joint_forces) {   /* motors or friction: W' = qdot . Q(qdot, tau) */
        double Q[MAX_NX];
        m->joint_forces(f, tau, p, Q);
        for (int i = 0; i < m->nq; i++) f[nx] += f[i] * Q[i];
        return;
    }
    for (int k = 0; k < m->ntau; k++) f[nx] += tau[k] * f[m->driven_q[k]];
}

static void config(ws_sim_config *cfg, const ws_model *m, const double p[], law *l)
{
    memset(cfg, 0, sizeof *cfg);
    cfg->model = m;
    cfg->p_plant = p;
    cfg->torque = affine;
    cfg->torque_ctx = l;
    cfg->stepper = ws_sim_stepper("msbdf");
    cfg->rtol = 1e-10;
    cfg->atol = 1e-12;
    cfg->duration = 1;
    cfg->dt_out = 0.1;
    cfg->x0 = NULL;   /* set per sample */
    cfg->row = NULL;
}

static int no_row(void *ctx, const ws_sim_row *row)
{
    (void)ctx;
    (void)row;
    return 0;
}

/* With joint forces the simulator takes W's row as a central difference of
 * the power qdot . Q along the column's direction, its step e the largest that
 * moves no qdot_i or tau_k by more than cbrt(eps) of its size (law_jacobian.c).
 * Its rounding is (nq + 2) eps sum |qdot_i Q_i| / e; at that step the
 * truncation is of the same order (the step balances the two), hence twice it. */
static double power_slope_error(const ws_model *m, const double p[], const law *l, const double f0[],
                                const double tau0[], const double J[], const double dfdt[], int j)
{
    const int nx = m->nq + m->nnu, ny = nx + 1;
    double Q[MAX_NX], rate = 0, size = 0;
    for (int i = 0; i < m->nq; i++) {
        const double dq = j < ny ? J[i * ny + j] : dfdt[i];
        rate = fmax(rate, fabs(dq) / (cbrt(DBL_EPSILON) * fmax(fabs(f0[i]), 1)));
    }
    for (int k = 0; k < m->ntau; k++) {
        const double dt = j < nx ? l->K[k * nx + j] : l->c[k];
        rate = fmax(rate, fabs(dt) / (cbrt(DBL_EPSILON) * fmax(fabs(tau0[k]), 1)));
    }
    m->joint_forces(f0, tau0, p, Q);
    for (int i = 0; i < m->nq; i++) size += fabs(f0[i] * Q[i]);
    return 2 * (m->nq + 2) * DBL_EPSILON * size * rate;
}

/* The worst ratio |J - D| / bound over the entries of dfdy and dfdt, with D
 * the central difference of the closed loop in y_j (and in t, for dfdt).
 * The bound adds:
 *   - D's truncation, estimated per entry by |D(h) - D(2h)| (Richardson:
 *     three times D(h)'s), and its rounding, MC_FD_ULPS eps |f|max / h, as in
 *     test_firmware_api.c, the step h = MC_FD_STEP max(|v|, 1) and the
 *     quotient taken over the step actually made;
 *   - the rounding of the simulator's differences of the affine law: each tau_k
 *     is a sum of nx + 2 terms, off by (nx + 2) eps T_k, so its quotient over
 *     2 h_s (h_s = cbrt(eps) max(|v|, 1), see law_jacobian.c) by (nx + 2) eps T_k / h_s,
 *     which the Jacobian carries through |Jtau| (and |dphi| into the W row);
 *   - the rounding of the products Jx + Jtau dtau/dx: 1e-12 of their terms.
 * A wrong entry is off by its own relative error, far above this bound. */
static double worst_ratio(const ws_model *m, const double p[], const law *l, double t, const double y[],
                          const double J[], const double dfdt[])
{
    int nx = m->nq + m->nnu, ny = nx + 1, nt = m->ntau;
    double Jx[MAX_NX * MAX_NX], Jtau[MAX_NX * MAX_TAU], f0[MAX_NX + 1], T[MAX_TAU], yh[MAX_NX + 1];
    double f[4][MAX_NX + 1], worst = 0;
    double tau0[MAX_TAU];
    affine((void *)l, t, y, NULL, tau0);
    m->rhs_jacobian(y, tau0, p, Jx, Jtau);
    closed_loop(m, p, l, t, y, f0);
    affine_terms(l, t, y, T);
    for (int j = 0; j <= ny; j++) {   /* j = ny: the derivative in t */
        const double v0 = j < ny ? y[j] : t;
        const double h = MC_FD_STEP * fmax(fabs(v0), 1), hs = cbrt(DBL_EPSILON) * fmax(fabs(v0), 1);
        double at[4], fmax_ = 0;
        for (int s = 0; s < 4; s++) {
            const double off[4] = {-2, -1, 1, 2};
            double ts = t;
            memcpy(yh, y, sizeof(double) * (size_t)ny);
            if (j < ny) {
                yh[j] = v0 + off[s] * h;
                at[s] = yh[j];
            } else {
                ts = v0 + off[s] * h;
                at[s] = ts;
            }
            closed_loop(m, p, l, ts, yh, f[s]);
            for (int i = 0; i < ny; i++) fmax_ = fmax(fmax_, fabs(f[s][i]));
        }
        for (int i = 0; i < ny; i++) {
            const double d1 = (f[2][i] - f[1][i]) / (at[2] - at[1]);
            const double d2 = (f[3][i] - f[0][i]) / (at[3] - at[0]);
            const double got = j < ny ? J[i * ny + j] : dfdt[i];
            double sim_err = 0, terms = 0;
            if (j < nx || j == ny) {
                for (int k = 0; k < nt; k++) {
                    const double dk = (nx + 2) * DBL_EPSILON * T[k] / hs;
                    const double gain = i < nx ? fabs(Jtau[i * nt + k]) : fabs(f0[m->driven_q[k]]);
                    const double slope = j < nx ? fabs(l->K[k * nx + j]) : fabs(l->c[k]);
                    sim_err += dk * gain;
                    terms += gain * slope;
                }
                if (i < nx && j < nx) terms += fabs(Jx[i * nx + j]);
                if (i == nx)   /* W' = sum tau_k dphi_k: its second term, tau_k d(dphi_k) */
                    for (int k = 0; k < nt; k++)
                        terms += fabs(tau0[k]) * fabs(j < ny ? J[m->driven_q[k] * ny + j] : dfdt[m->driven_q[k]]);
            }
            if (i == nx && m->joint_forces && (j < nx || j == ny))
                sim_err += power_slope_error(m, p, l, f0, tau0, J, dfdt, j);
            const double bound = fabs(d1 - d2) + MC_FD_ULPS * DBL_EPSILON * fmax_ / h + sim_err + 1e-12 * terms;
            const double err = fabs(got - d1);
            const double r = bound > 0 ? err / bound : (err > 0 ? INFINITY : 0);
            if (!(r <= worst)) worst = r;   /* NaN is worst */
        }
    }
    return worst;
}

static void draw(const ws_model *m, mc_rng *rng, double p[], double y[], law *l, double *t)
{
    int nx = m->nq + m->nnu;
    mc_random_params(m, rng, p);
    mc_random_state(m, rng, y);
    y[nx] = mc_uniform(rng, -10, 10);   /* W: nothing depends on it */
    l->m = m;
    for (int k = 0; k < m->ntau; k++) {
        l->tau0[k] = mc_uniform(rng, -5, 5);
        l->c[k] = mc_uniform(rng, -1, 1);
        for (int j = 0; j < nx; j++) l->K[k * nx + j] = mc_uniform(rng, -1, 1);
    }
    *t = mc_uniform(rng, 0.5, 3);
}

/* A wrong model Jacobian, built on the real one of the model under test. */
static void (*real_jacobian)(const double x[], const double tau[], const double p[], double Jx[], double Jtau[]);
static int real_nx, real_nt;
static void jtau_off_by_a_percent(const double x[], const double tau[], const double p[], double Jx[], double Jtau[])
{
    real_jacobian(x, tau, p, Jx, Jtau);
    for (int i = 0; i < real_nx * real_nt; i++) Jtau[i] *= 1.01;
}
static void jx_off_by_1e6(const double x[], const double tau[], const double p[], double Jx[], double Jtau[])
{
    real_jacobian(x, tau, p, Jx, Jtau);
    for (int i = 0; i < real_nx * real_nx; i++) Jx[i] *= 1 + 1e-6;
}

static void test_jacobian_matches_differences_of_the_closed_loop(void **state)
{
    (void)state;
    const ws_model *m;
    int tested = 0;
    FOR_EACH_MODEL(m)
    {
        if (!m->rhs_jacobian) continue;
        int nx = m->nq + m->nnu, ny = nx + 1;
        assert_true(nx <= MAX_NX && m->ntau <= MAX_TAU);
        double p[m->nparam], y[ny], J[ny * ny], dfdt[ny], t, worst = 0, worst_wrong[2] = {INFINITY, INFINITY};
        ws_model wrong[2];
        ws_sim_config cfg;
        law l;
        mc_rng rng;
        mc_rng_seed(&rng, SEED);
        wrong[0] = wrong[1] = *m;
        wrong[0].rhs_jacobian = jtau_off_by_a_percent;
        wrong[1].rhs_jacobian = jx_off_by_1e6;
        real_jacobian = m->rhs_jacobian;
        real_nx = nx;
        real_nt = m->ntau;
        for (int i = 0; i < SAMPLES; i++) {
            draw(m, &rng, p, y, &l, &t);
            config(&cfg, m, p, &l);
            cfg.x0 = y;
            cfg.row = no_row;
            assert_int_equal(ws_sim_jacobian(&cfg, t, y, NULL, J, dfdt), 0);
            double r = worst_ratio(m, p, &l, t, y, J, dfdt);
            if (!(r <= 1)) fail_msg("%s: sample %d: the Jacobian is %g of its bound off the differences", m->name, i, r);
            worst = fmax(worst, r);
            for (int w = 0; w < 2; w++) {
                cfg.model = &wrong[w];
                assert_int_equal(ws_sim_jacobian(&cfg, t, y, NULL, J, dfdt), 0);
                worst_wrong[w] = fmin(worst_wrong[w], worst_ratio(m, p, &l, t, y, J, dfdt));
            }
        }
        /* Every wrong sample must stand out, not only the worst one. */
        if (!(worst_wrong[0] > 1)) fail_msg("%s: Jtau off by 1 %% went unnoticed (%g of the bound)", m->name, worst_wrong[0]);
        if (!(worst_wrong[1] > 1)) fail_msg("%s: Jx off by 1e-6 went unnoticed (%g of the bound)", m->name, worst_wrong[1]);
        print_message("%-20s closed-loop Jacobian: worst %.2g of its bound; wrong Jtau (1 %%) at least %.3g, "
                      "wrong Jx (1e-6) at least %.3g of it\n", m->name, worst, worst_wrong[0], worst_wrong[1]);
        tested++;
    }
    assert_true(tested > 0);
}

/* A held sample (zero-order hold) and a torque clipped at its limit do not
 * vary with the state or the time: the Jacobian is the model's Jx, exactly. */
static void test_a_constant_torque_adds_nothing(void **state)
{
    (void)state;
    const ws_model *m;
    FOR_EACH_MODEL(m)
    {
        if (!m->rhs_jacobian) continue;
        int nx = m->nq + m->nnu, ny = nx + 1, nt = m->ntau;
        double p[m->nparam], y[ny], J[ny * ny], dfdt[ny], t, Jx[nx * nx], Jtau[nx * nt], tau[nt], lim[nt];
        ws_sim_config cfg;
        law l;
        mc_rng rng;
        mc_rng_seed(&rng, SEED + 1);
        for (int i = 0; i < SAMPLES; i++) {
            draw(m, &rng, p, y, &l, &t);
            for (int mode = 0; mode < 2; mode++) {
                config(&cfg, m, p, &l);
                cfg.x0 = y;
                cfg.row = no_row;
                if (mode == 0) {
                    cfg.control_rate = 100;
                    for (int k = 0; k < nt; k++) tau[k] = mc_uniform(&rng, -5, 5);
                } else {
                    /* Limits far below |tau|: every input sits at +-lim. */
                    affine(&l, t, y, NULL, tau);
                    for (int k = 0; k < nt; k++) {
                        lim[k] = 1e-3 * fabs(tau[k]) + 1e-300;
                        tau[k] = tau[k] > 0 ? lim[k] : -lim[k];
                    }
                    cfg.torque_limit = lim;
                }
                assert_int_equal(ws_sim_jacobian(&cfg, t, y, tau, J, dfdt), 0);
                m->rhs_jacobian(y, tau, p, Jx, Jtau);
                for (int r = 0; r < nx; r++) {
                    for (int c = 0; c < nx; c++) assert_true(J[r * ny + c] == Jx[r * nx + c]);
                    assert_true(J[r * ny + nx] == 0 && dfdt[r] == 0);
                }
            }
        }
    }
}

/* Without rhs_jacobian an implicit stepper has nothing to work with. */
static void test_a_model_without_jacobian_is_refused(void **state)
{
    (void)state;
    const ws_model *m = ws_models[0];
    assert_non_null(m);
    int nx = m->nq + m->nnu, ny = nx + 1;
    double p[m->nparam], y[ny], J[ny * ny], dfdt[ny], t;
    ws_model bare = *m;
    ws_sim_config cfg;
    ws_sim_stats st;
    law l;
    mc_rng rng;
    mc_rng_seed(&rng, SEED + 2);
    bare.rhs_jacobian = NULL;
    draw(&bare, &rng, p, y, &l, &t);
    config(&cfg, &bare, p, &l);
    cfg.x0 = y;
    cfg.row = no_row;
    assert_int_equal(ws_sim_jacobian(&cfg, t, y, NULL, J, dfdt), GSL_EINVAL);
    assert_int_equal(ws_sim_run(&cfg, &st), GSL_EINVAL);
    for (const char *const *s = (const char *const[]){"msbdf", "rk4imp", "bsimp", NULL}; *s; s++) {
        assert_non_null(ws_sim_stepper(*s));
        assert_true(ws_sim_stepper_implicit(ws_sim_stepper(*s)));
    }
    assert_false(ws_sim_stepper_implicit(ws_sim_stepper("rk8pd")));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_jacobian_matches_differences_of_the_closed_loop),
        cmocka_unit_test(test_a_constant_torque_adds_nothing),
        cmocka_unit_test(test_a_model_without_jacobian_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
