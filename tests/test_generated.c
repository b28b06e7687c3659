/* test_generated.c: the generated equations of every linked model agree with
 * their definitions, checked numerically at MC_SAMPLES random states with
 * random parameters.
 *
 * Each test evaluates one identity from the derivation: A S = 0,
 * N S = I, E = S^T B, M symmetric and semidefinite, H = S^T M S, the three
 * forms of the kinetic energy, V = Mdot qdot - dT/dq, h = S^T (M Sdot nu + V + D)
 * and rhs = eq. 3; plus two physical facts the others rely on: nothing depends
 * on x, y or the wheel angles, and castor_trail is a stable trailing angle.
 * Rates are central differences (model_check.h derives the step and the error
 * bound), so nothing here shares code with the generator. Each test prints,
 * per model, its worst relative error and how much of its tolerance that
 * used. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>

#include "model_check.h"

/* One stream for every test: each test sees the same states. */
#define SEED 0x48494c415245ULL   /* "HILARE" */

#define MAX_CHECKS 2

typedef void (*sample_check)(const mc_sample *s, mc_check c[]);

/* Run check on MC_SAMPLES samples of every model, then report the worst
 * relative residual of each of its n properties. */
static void over_models(int n, const char *const what[], const double tol[],
                        sample_check check)
{
    assert_non_null(ws_models[0]);
    for (const ws_model *const *mp = ws_models; *mp; mp++) {
        mc_check c[MAX_CHECKS];
        mc_rng rng;
        mc_sample *s = mc_sample_new(*mp);
        assert_non_null(s);
        mc_rng_seed(&rng, SEED);
        for (int k = 0; k < n; k++)
            mc_check_begin(&c[k], (*mp)->name, what[k], tol[k]);
        for (int i = 0; i < MC_SAMPLES; i++) {
            for (int k = 0; k < n; k++)
                c[k].sample = i;
            mc_sample_draw(s, &rng);
            check(s, c);
        }
        for (int k = 0; k < n; k++)
            mc_check_report(&c[k]);
        mc_sample_free(s);
    }
}

/* ---- the descriptor --------------------------------------------------------- */

/* The layout promised by wheel_model.h: q = [x y theta beta.. sigma.. phi..],
 * each input drives its own coordinate after the pose, nu = [eta; zeta] with
 * delta_m + nsteer entries, the class is one of Campion's five, and the
 * mobility leaves room for the constraints. */
static void test_descriptor_layout_is_consistent(void **state)
{
    (void)state;
    assert_non_null(ws_models[0]);
    for (const ws_model *const *mp = ws_models; *mp; mp++) {
        const ws_model *m = *mp;
        assert_true(m->nnu >= 1 && m->ntau >= 1);
        assert_true(m->nq >= 3 + m->ncastor + m->nsteer + 1);
        assert_true(m->nc >= m->nq - m->nnu);
        assert_int_equal(m->nnu, m->mobility_degree + m->nsteer);
        assert_int_equal(m->nsteer, m->steer_degree);
        assert_true((m->mobility_degree == 3 && m->steer_degree == 0) || (m->mobility_degree == 2 && m->steer_degree <= 1) ||
                    (m->mobility_degree == 1 && (m->steer_degree == 1 || m->steer_degree == 2)));
        assert_true(m->nsteerable >= m->nsteer);
        for (int i = 0; i < m->ncastor; i++)
            assert_int_equal(m->castor_q[i], 3 + i);
        for (int i = 0; i < m->nsteer; i++)
            assert_int_equal(m->steer_q[i], 3 + m->ncastor + i);
        for (int j = 0; j < m->ntau; j++) {
            assert_true(m->driven_q[j] >= 3 && m->driven_q[j] < m->nq);
            for (int k = 0; k < j; k++)
                assert_int_not_equal(m->driven_q[j], m->driven_q[k]);
        }
    }
}

/* ---- symmetry -------------------------------------------------------------------- */

/* The equations are built in the body frame and wheels are symmetric about
 * their axles, so x, y and the wheel angles must not appear in any generated
 * function: moving them changes no output, bit for bit. (mc_rate relies on
 * this.) */
static void expect_same(mc_check *c, int n, const double *got, const double *want)
{
    for (int i = 0; i < n; i++)
        mc_expect(c, i, 0, got[i], want[i], 0.0);
}

static void check_invariance(const mc_sample *s, mc_check c[])
{
    const ws_model *m = s->m;
    int nq = m->nq, nnu = m->nnu, nx = nq + nnu;
    double x[nx], A[m->nc * nq], S[nq * nnu], M[nq * nq], V[nq], H[nnu * nnu], h[nnu];
    double E[nnu * m->ntau], xdot[nx], T;
    memcpy(x, s->x, sizeof x);
    x[0] += 3.25;
    x[1] -= 7.5;
    for (int i = 3 + m->ncastor + m->nsteer; i < nq; i++)
        x[i] += 1.0 + 0.5 * i;
    m->constraint_matrix(x, s->p, A);
    m->null_space(x, s->p, S);
    m->mass_matrix(x, s->p, M);
    m->bias_forces(x, s->qdot, s->p, V);
    m->reduced_mass(x, s->p, H);
    m->reduced_bias(x, x + nq, s->p, h);
    m->input_map(x, s->p, E);
    m->rhs(x, s->tau, s->p, xdot);
    T = m->kinetic_energy(x, s->p);
    expect_same(&c[0], m->nc * nq, A, s->A);
    expect_same(&c[0], nq * nnu, S, s->S);
    expect_same(&c[0], nq * nq, M, s->M);
    expect_same(&c[0], nq, V, s->V);
    expect_same(&c[0], nnu * nnu, H, s->H);
    expect_same(&c[0], nnu, h, s->h);
    expect_same(&c[0], nnu * m->ntau, E, s->E);
    expect_same(&c[0], nx, xdot, s->xdot);
    expect_same(&c[0], 1, &T, &s->T);
}

static void test_no_output_depends_on_position_or_wheel_angles(void **state)
{
    static const char *const what[] = {"independent of x, y, phi"};
    static const double tol[] = {0.0};
    (void)state;
    over_models(1, what, tol, check_invariance);
}

/* ---- kinematics ---------------------------------------------------------------- */

static void check_A_times_S(const mc_sample *s, mc_check c[])
{
    const ws_model *m = s->m;
    double AS[m->nc * m->nnu], scale[m->nc * m->nnu];
    mc_mul(m->nc, m->nq, m->nnu, s->A, 0, s->S, AS, scale);
    for (int i = 0; i < m->nc; i++)
        for (int j = 0; j < m->nnu; j++)
            mc_expect(&c[0], i, j, AS[i * m->nnu + j], 0.0, scale[i * m->nnu + j]);
}

static void test_A_times_S_is_zero(void **state)
{
    static const char *const what[] = {"A*S = 0"};
    static const double tol[] = {MC_ROUNDOFF};
    (void)state;
    over_models(1, what, tol, check_A_times_S);
}

/* N q' = nu: velocity_map's N against S; where the rows are constants,
 * nu_body's row k applied to the body twist R(theta) xi' gives the same N. */
static void check_N_times_S(const mc_sample *s, mc_check c[])
{
    const ws_model *m = s->m;
    int nq = m->nq, nnu = m->nnu, neta = nnu - m->nsteer;
    double N[nnu * nq], NS[nnu * nnu], scale[nnu * nnu];
    double ct = cos(s->q[2]), st = sin(s->q[2]);
    m->velocity_map(s->q, s->p, N);
    if (m->nu_body)
        for (int k = 0; k < neta; k++) {
            const double *b = m->nu_body + 3 * k;
            double row[3] = {b[0] * ct - b[1] * st, b[0] * st + b[1] * ct, b[2]};
            for (int j = 0; j < 3; j++)
                mc_expect(&c[0], k, j, N[k * nq + j], row[j], fabs(row[j]) + 1.0);
        }
    mc_mul(nnu, nq, nnu, N, 0, s->S, NS, scale);
    for (int i = 0; i < nnu; i++)
        for (int j = 0; j < nnu; j++)
            mc_expect(&c[0], i, j, NS[i * nnu + j], i == j ? 1.0 : 0.0, scale[i * nnu + j]);
}

static void test_N_times_S_is_identity(void **state)
{
    static const char *const what[] = {"N*S = I"};
    static const double tol[] = {MC_ROUNDOFF};
    (void)state;
    over_models(1, what, tol, check_N_times_S);
}

/* Inputs act on their own coordinates only: B[driven_q[j]][j] = g_j, so
 * (S^T B)[i][j] = g_j S[driven_q[j]][i]. g_j is 1 for a torque and n k_t / R
 * for a motor's voltage, read from joint_forces (Q = B tau - D is linear in
 * tau: g_j = Q(e_j) + D there). The two are printed separately, so an entry
 * that cancels differs by rounding of its terms, whose size the largest
 * entry of that row of S bounds. */
static void check_E(const mc_sample *s, mc_check c[])
{
    const ws_model *m = s->m;
    double g[m->ntau + 1], e[m->ntau + 1], Q[m->nq];
    for (int j = 0; j < m->ntau; j++) {
        g[j] = 1.0;
        if (!m->joint_forces) continue;
        memset(e, 0, sizeof e);
        e[j] = 1.0;
        m->joint_forces(s->qdot, e, s->p, Q);
        g[j] = Q[m->driven_q[j]] + s->D[m->driven_q[j]];
    }
    for (int i = 0; i < m->nnu; i++)
        for (int j = 0; j < m->ntau; j++) {
            const double *row = s->S + m->driven_q[j] * m->nnu;
            double want = g[j] * row[i], terms = 0.0;
            for (int k = 0; k < m->nnu; k++)
                terms = fmax(terms, fabs(g[j] * row[k]));
            mc_expect_sized(&c[0], i, j, s->E[i * m->ntau + j], want, terms, fabs(want));
        }
}

static void test_E_equals_St_B(void **state)
{
    static const char *const what[] = {"E = S^T B"};
    static const double tol[] = {MC_ROUNDOFF};
    (void)state;
    over_models(1, what, tol, check_E);
}

/* ---- inertia -------------------------------------------------------------------- */

/* M is the Hessian of T in qdot: symmetric, and positive semidefinite in every
 * direction, not only the admissible ones. GSL's symmetric eigensolver is
 * backward stable, so its smallest eigenvalue is exact to a few n eps |M|;
 * |M|_inf (largest absolute row sum) bounds |M|_2. */
static void check_M(const mc_sample *s, mc_check c[])
{
    int nq = s->m->nq;
    double Mc[nq * nq], ev[nq], norm = 0.0;
    for (int i = 0; i < nq; i++) {
        double row = 0.0;
        for (int j = 0; j < nq; j++)
            row += fabs(s->M[i * nq + j]);
        norm = fmax(norm, row);
        for (int j = 0; j < i; j++)
            mc_expect(&c[0], i, j, s->M[i * nq + j], s->M[j * nq + i], fabs(s->M[j * nq + i]));
    }
    memcpy(Mc, s->M, sizeof Mc);
    gsl_matrix_view Mv = gsl_matrix_view_array(Mc, (size_t)nq, (size_t)nq);
    gsl_vector_view evv = gsl_vector_view_array(ev, (size_t)nq);
    gsl_eigen_symm_workspace *w = gsl_eigen_symm_alloc((size_t)nq);
    assert_non_null(w);
    int status = gsl_eigen_symm(&Mv.matrix, &evv.vector, w);
    gsl_eigen_symm_free(w);
    assert_int_equal(status, 0);
    /* A negative eigenvalue beyond rounding fails; positive ones pass as is. */
    for (int i = 0; i < nq; i++)
        mc_expect(&c[1], i, 0, fmin(ev[i], 0.0), 0.0, norm);
}

static void test_M_is_symmetric_positive_semidefinite(void **state)
{
    static const char *const what[] = {"M = M^T", "eig(M) >= 0"};
    static const double tol[] = {MC_ROUNDOFF, MC_ROUNDOFF};
    (void)state;
    over_models(2, what, tol, check_M);
}

/* H = S^T M S must be symmetric and positive definite: every admissible
 * motion carries kinetic energy. As for M, the eigenvalues are exact to a few
 * n eps |H|; the smallest must be positive beyond that. */
static void check_H_definite(const mc_sample *s, mc_check c[])
{
    int n = s->m->nnu;
    double Hc[n * n], ev[n], norm = 0.0;
    for (int i = 0; i < n; i++) {
        double row = 0.0;
        for (int j = 0; j < n; j++)
            row += fabs(s->H[i * n + j]);
        norm = fmax(norm, row);
    }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < i; j++)
            mc_expect_sized(&c[0], i, j, s->H[i * n + j], s->H[j * n + i], norm, fabs(s->H[j * n + i]));
    memcpy(Hc, s->H, sizeof Hc);
    gsl_matrix_view Hv = gsl_matrix_view_array(Hc, (size_t)n, (size_t)n);
    gsl_vector_view evv = gsl_vector_view_array(ev, (size_t)n);
    gsl_eigen_symm_workspace *w = gsl_eigen_symm_alloc((size_t)n);
    assert_non_null(w);
    int status = gsl_eigen_symm(&Hv.matrix, &evv.vector, w);
    gsl_eigen_symm_free(w);
    assert_int_equal(status, 0);
    /* got is 0 exactly when the eigenvalue clears the rounding bound. */
    for (int i = 0; i < n; i++)
        mc_expect_sized(&c[1], i, 0, fmin(ev[i] - MC_ROUNDOFF * norm, 0.0), 0.0, 0.0, norm);
}

static void test_H_is_symmetric_positive_definite(void **state)
{
    static const char *const what[] = {"H = H^T", "eig(H) > 0"};
    static const double tol[] = {MC_ROUNDOFF, 0.0};
    (void)state;
    over_models(2, what, tol, check_H_definite);
}

static void check_H(const mc_sample *s, mc_check c[])
{
    const ws_model *m = s->m;
    int nq = m->nq, nnu = m->nnu;
    double MS[nq * nnu], MS_abs[nq * nnu], Sa[nq * nnu], StMS[nnu * nnu], scale[nnu * nnu];
    mc_mul(nq, nq, nnu, s->M, 0, s->S, MS, MS_abs);
    mc_mul(nnu, nq, nnu, s->S, 1, MS, StMS, NULL);
    mc_abs(nq * nnu, s->S, Sa);
    mc_mul(nnu, nq, nnu, Sa, 1, MS_abs, scale, NULL);
    for (int i = 0; i < nnu; i++)
        for (int j = 0; j < nnu; j++)
            mc_expect(&c[0], i, j, s->H[i * nnu + j], StMS[i * nnu + j], scale[i * nnu + j]);
}

static void test_H_equals_St_M_S(void **state)
{
    static const char *const what[] = {"H = S^T M S"};
    static const double tol[] = {MC_ROUNDOFF};
    (void)state;
    over_models(1, what, tol, check_H);
}

/* The quadratic form v^T K v / 2 and the scale of its rounding error. */
static void half_quadratic(int n, const double *K, const double *v, double *val, double *scale)
{
    double Kv[n], Kv_abs[n];
    mc_mul(n, n, 1, K, 0, v, Kv, Kv_abs);
    *val = *scale = 0.0;
    for (int i = 0; i < n; i++) {
        *val += 0.5 * v[i] * Kv[i];
        *scale += 0.5 * fabs(v[i]) * Kv_abs[i];
    }
}

static void check_kinetic_energy(const mc_sample *s, mc_check c[])
{
    const ws_model *m = s->m;
    double Tnu, Tnu_scale, Tq, Tq_scale;
    half_quadratic(m->nnu, s->H, s->nu, &Tnu, &Tnu_scale);
    half_quadratic(m->nq, s->M, s->qdot, &Tq, &Tq_scale);
    mc_expect(&c[0], 0, 0, s->T, Tnu, Tnu_scale);
    mc_expect(&c[1], 0, 0, s->T, Tq, Tq_scale);
}

static void test_kinetic_energy_equals_both_quadratic_forms(void **state)
{
    static const char *const what[] = {"T = nu^T H nu / 2", "T = qdot^T M qdot / 2"};
    static const double tol[] = {MC_ROUNDOFF, MC_ROUNDOFF};
    (void)state;
    over_models(2, what, tol, check_kinetic_energy);
}

/* ---- forces ------------------------------------------------------------------------ */

/* Lagrange: d/dt (M qdot) - dT/dq = M qdd + V, so V = Mdot qdot - dT/dq.
 * Both rates are central differences of the generated M; their error bounds
 * (mc_rate) summed against |qdot| are the budget, plus rounding on the size
 * of V's terms. */
static void check_V(const mc_sample *s, mc_check c[])
{
    int nq = s->m->nq;
    double Mdq[nq], qd_abs[nq], fd[nq];
    mc_mul(nq, nq, 1, s->Mdot, 0, s->qdot, Mdq, NULL);
    mc_abs(nq, s->qdot, qd_abs);
    mc_mul(nq, nq, 1, s->Mdot_err, 0, qd_abs, fd, NULL);
    for (int i = 0; i < nq; i++) {
        /* A tolerance of 1 on a scale that sums the error budgets. */
        double budget = fd[i] + s->dTdq_err[i] + MC_ROUNDOFF * s->Vscale[i];
        mc_expect_sized(&c[0], i, 0, s->V[i], Mdq[i] - s->dTdq[i], budget, s->Vscale[i]);
    }
}

static void test_V_equals_Mdot_qdot_minus_dT_dq(void **state)
{
    static const char *const what[] = {"V = Mdot qdot - dT/dq"};
    static const double tol[] = {1.0};
    (void)state;
    over_models(1, what, tol, check_V);
}

static void check_h(const mc_sample *s, mc_check c[])
{
    int nnu = s->m->nnu;
    double h[nnu], fd[nnu], terms[nnu];
    mc_reference_h(s, h, fd, terms);
    /* A tolerance of 1 on a scale that sums both budgets. */
    for (int i = 0; i < nnu; i++)
        mc_expect_sized(&c[0], i, 0, s->h[i], h[i], fd[i] + MC_ROUNDOFF * terms[i], terms[i]);
}

static void test_h_equals_St_M_Sdot_nu_plus_V(void **state)
{
    static const char *const what[] = {"h = S^T (M Sdot nu + V + D)"};
    static const double tol[] = {1.0};
    (void)state;
    over_models(1, what, tol, check_h);
}

/* ---- the state equation (eq. 3) ------------------------------------------------- */

static void check_rhs_velocity(const mc_sample *s, mc_check c[])
{
    const ws_model *m = s->m;
    double Snu[m->nq], scale[m->nq], twist[3];
    mc_mul(m->nq, m->nnu, 1, s->S, 0, s->nu, Snu, scale);
    /* xdot = c v_x - s v_y, ydot = s v_x + c v_y: where these cancel (a
     * heading across the motion), their terms, not S's entries, set the
     * size of the rounding. */
    m->body_twist(s->q, s->nu, s->p, twist);
    for (int i = 0; i < 2; i++)
        scale[i] = fmax(scale[i], fabs(cos(s->q[2])) * fabs(twist[i == 0 ? 0 : 1]) +
                                      fabs(sin(s->q[2])) * fabs(twist[i == 0 ? 1 : 0]));
    for (int i = 0; i < m->nq; i++)
        mc_expect(&c[0], i, 0, s->xdot[i], Snu[i], scale[i]);
}

static void test_rhs_velocity_part_is_S_nu(void **state)
{
    static const char *const what[] = {"rhs[0:nq] = S nu"};
    static const double tol[] = {MC_ROUNDOFF};
    (void)state;
    over_models(1, what, tol, check_rhs_velocity);
}

/* nudot = H^-1 (E tau - h), against a GSL LU solve with its componentwise
 * error scale (mc_reference_nudot). */
static void check_rhs_acceleration(const mc_sample *s, mc_check c[])
{
    int nq = s->m->nq, nnu = s->m->nnu;
    double nudot[nnu], scale[nnu];
    assert_int_equal(mc_reference_nudot(s, nudot, scale), 0);
    for (int i = 0; i < nnu; i++)
        mc_expect(&c[0], i, 0, s->xdot[nq + i], nudot[i], scale[i]);
}

static void test_rhs_acceleration_part_is_Hinv_E_tau_minus_h(void **state)
{
    static const char *const what[] = {"rhs[nq:] = H^-1 (E tau - h)"};
    static const double tol[] = {MC_ROUNDOFF};
    (void)state;
    over_models(1, what, tol, check_rhs_acceleration);
}

/* ---- castors --------------------------------------------------------------------- */

/* castor_trail gives, for the platform moving with the body twist of
 * nu = e_0 (read from S and turned into the body frame), the steering angles at which every castor trails: beta' = 0 there, and a
 * small deviation decays (d beta'/d beta < 0), which tells trailing from
 * leading (beta + pi), where beta' = 0 too. */
static int trailing_samples;   /* samples where every castor could trail */

static void check_castor_trail(const mc_sample *s, mc_check c[])
{
    const ws_model *m = s->m;
    int nq = m->nq, nnu = m->nnu;
    double q[nq], e[nq], beta[m->ncastor > 0 ? m->ncastor : 1], S[nq * nnu];
    double dS[nq * nnu], dS_err[nq * nnu];
    if (m->ncastor == 0)
        return;
    double twist[3], th;
    memcpy(q, s->q, sizeof q);
    th = q[2];
    m->null_space(q, s->p, S);
    twist[0] = cos(th) * S[0] + sin(th) * S[nnu];
    twist[1] = -sin(th) * S[0] + cos(th) * S[nnu];
    twist[2] = S[2 * nnu];
    m->castor_trail(s->p, twist, beta);
    /* A castor whose axis moves slower than |omega| d cannot trail (no beta
     * has beta' = 0): castor_trail says so with NaN, and there is nothing to
     * check at this sample. A swerve base turning about a point near its
     * castor does this. */
    for (int i = 0; i < m->ncastor; i++)
        if (!isfinite(beta[i]))
            return;
    trailing_samples++;
    for (int i = 0; i < m->ncastor; i++)
        q[m->castor_q[i]] = beta[i];
    m->null_space(q, s->p, S);
    for (int i = 0; i < m->ncastor; i++) {
        int r = m->castor_q[i];
        double terms = 0.0;
        /* beta_i' at nu = e_0 is column 0 of S's row for beta_i, a
         * difference of terms that vanishes at the trailing angle; the
         * terms are products of the twist and the geometry, as large as
         * S's largest entry (not this row's: near zero it says nothing). */
        for (int j = 0; j < nq * nnu; j++)
            terms = fmax(terms, fabs(S[j]));
        memset(e, 0, sizeof e);
        e[r] = 1.0;
        mc_rate(m, m->null_space, nq, nnu, q, e, s->p, dS, dS_err);
        /* The trailing angle itself is rounded by about an ulp of |beta_i|,
         * which moves beta_i' by the slope times that. */
        mc_expect(&c[0], i, 0, S[r * nnu], 0.0, fmax(terms, fabs(dS[r * nnu]) * fmax(fabs(beta[i]), 1.0)));
        /* Its slope in beta_i must be negative beyond its differencing error
         * (zero would be neutral). */
        mc_expect_sized(&c[1], i, 0, fmax(dS[r * nnu] + dS_err[r * nnu], 0.0), 0.0, 0.0, terms);
    }
}

static void test_castor_trail_is_a_stable_equilibrium(void **state)
{
    static const char *const what[] = {"castor beta' = 0 when trailing", "trailing is stable"};
    static const double tol[] = {MC_ROUNDOFF, 0.0};
    (void)state;
    trailing_samples = 0;
    over_models(2, what, tol, check_castor_trail);
    /* Most samples of every castor model trail: the check is not vacuous. */
    assert_true(trailing_samples > MC_SAMPLES);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_descriptor_layout_is_consistent),
        cmocka_unit_test(test_no_output_depends_on_position_or_wheel_angles),
        cmocka_unit_test(test_A_times_S_is_zero),
        cmocka_unit_test(test_N_times_S_is_identity),
        cmocka_unit_test(test_E_equals_St_B),
        cmocka_unit_test(test_M_is_symmetric_positive_semidefinite),
        cmocka_unit_test(test_H_is_symmetric_positive_definite),
        cmocka_unit_test(test_H_equals_St_M_S),
        cmocka_unit_test(test_kinetic_energy_equals_both_quadratic_forms),
        cmocka_unit_test(test_V_equals_Mdot_qdot_minus_dT_dq),
        cmocka_unit_test(test_h_equals_St_M_Sdot_nu_plus_V),
        cmocka_unit_test(test_rhs_velocity_part_is_S_nu),
        cmocka_unit_test(test_rhs_acceleration_part_is_Hinv_E_tau_minus_h),
        cmocka_unit_test(test_castor_trail_is_a_stable_equilibrium),
    };
    /* GSL failures come back as status codes, which the tests assert on. */
    gsl_set_error_handler_off();
    return cmocka_run_group_tests(tests, NULL, NULL);
}
