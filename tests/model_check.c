/* model_check.c: sampling, finite differences, reference values, products and
 * checks shared by the tests of the generated equations (see model_check.h). */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>
#include <gsl/gsl_linalg.h>

#include "model_check.h"

static const double pi = 3.14159265358979323846;

/* ---- random numbers ------------------------------------------------------ */

void mc_rng_seed(mc_rng *rng, uint64_t seed)
{
    rng->state = seed;
}

/* splitmix64 (Steele, Lea, Flood 2014): every seed gives a full-period stream. */
static uint64_t next_u64(mc_rng *rng)
{
    uint64_t z = (rng->state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

double mc_uniform(mc_rng *rng, double lo, double hi)
{
    /* The top 53 bits give a uniform double in [0, 1). */
    double u = (double)(next_u64(rng) >> 11) * (1.0 / 9007199254740992.0);
    return lo + (hi - lo) * u;
}

void mc_random_params(const ws_model *m, mc_rng *rng, double p[])
{
    m->params_default(p);
    for (int i = 0; i < m->nparam; i++)
        p[i] *= exp2(mc_uniform(rng, -1.0, 1.0));
}

void mc_random_state(const ws_model *m, mc_rng *rng, double x[])
{
    const int first_steer = 3 + m->ncastor, end_steer = first_steer + m->nsteer;
    for (int i = 0; i < m->nq; i++) {
        /* Steering coordinates within +-1 rad: steering mechanisms have a
         * limited range, and a car's velocity rows degenerate at pi/2. */
        double range = i >= first_steer && i < end_steer ? 1.0 : pi;
        x[i] = i < 2 ? mc_uniform(rng, -10.0, 10.0)
                     : ldexp(round(ldexp(mc_uniform(rng, -range, range), 30)), -30);
    }
    for (int i = 0; i < m->nnu; i++)
        x[m->nq + i] = mc_uniform(rng, -1.0, 1.0);
}

void mc_random_tau(const ws_model *m, mc_rng *rng, double tau[])
{
    for (int i = 0; i < m->ntau; i++)
        tau[i] = mc_uniform(rng, -5.0, 5.0);
}

/* ---- central-difference rates -------------------------------------------- */

void mc_rate(const ws_model *m, mc_qfun f, int rows, int cols, const double q[],
             const double qdot[], const double p[], double out[], double err[])
{
    const int n = rows * cols, nq = m->nq;
    double qs[nq], F[5][n];   /* F at q + k h e_i, k = -2 .. 2 */

    memset(out, 0, sizeof(double) * (size_t)n);
    memset(err, 0, sizeof(double) * (size_t)n);
    /* The angles F depends on: theta, the castors and the steering
     * coordinates, q[2 .. 2 + ncastor + nsteer]. */
    for (int a = 2; a < 3 + m->ncastor + m->nsteer; a++) {
        if (qdot[a] == 0.0)
            continue;
        for (int k = -2; k <= 2; k++) {
            memcpy(qs, q, sizeof qs);
            qs[a] += k * MC_FD_STEP;
            if (qs[a] - q[a] != k * MC_FD_STEP)
                fail_msg("mc_rate: q[%d] = %.17g %+d h is not exact", a, q[a], k);
            f(qs, p, F[k + 2]);
        }
        for (int r = 0; r < rows; r++) {
            double rowmax = 0.0;
            for (int k = 0; k < 5; k++)
                for (int c = 0; c < cols; c++)
                    rowmax = fmax(rowmax, fabs(F[k][r * cols + c]));
            for (int c = 0; c < cols; c++) {
                int i = r * cols + c;
                if (F[0][i] == F[2][i] && F[1][i] == F[2][i] && F[3][i] == F[2][i] &&
                    F[4][i] == F[2][i])
                    continue;   /* constant along the stencil: exactly zero */
                double d1 = (F[3][i] - F[1][i]) / (2.0 * MC_FD_STEP);
                double d2 = (F[4][i] - F[0][i]) / (4.0 * MC_FD_STEP);
                out[i] += qdot[a] * d1;
                err[i] += fabs(qdot[a]) *
                          (fabs(d1 - d2) + MC_FD_ULPS * DBL_EPSILON * rowmax / MC_FD_STEP);
            }
        }
    }
}

/* ---- products -------------------------------------------------------------- */

void mc_mul(int n, int k, int m, const double *A, int ta, const double *B,
            double *C, double *Cabs)
{
    for (int i = 0; i < n; i++)
        for (int j = 0; j < m; j++) {
            double s = 0.0, sa = 0.0;
            for (int l = 0; l < k; l++) {
                double a = ta ? A[l * n + i] : A[i * k + l];
                s += a * B[l * m + j];
                sa += fabs(a) * fabs(B[l * m + j]);
            }
            C[i * m + j] = s;
            if (Cabs)
                Cabs[i * m + j] = sa;
        }
}

void mc_abs(int n, const double *A, double *out)
{
    for (int i = 0; i < n; i++)
        out[i] = fabs(A[i]);
}

double mc_norm2(int n, const double *v)
{
    double s = 0.0;
    for (int i = 0; i < n; i++)
        s += v[i] * v[i];
    return sqrt(s);
}

/* ---- samples ------------------------------------------------------------------ */

mc_sample *mc_sample_new(const ws_model *m)
{
    int nq = m->nq, nnu = m->nnu;
    size_t n = (size_t)m->nparam + (size_t)(nq + nnu) + (size_t)m->ntau + (size_t)nq
             + (size_t)(m->nc * nq) + 3u * (size_t)(nq * nnu) + 3u * (size_t)(nq * nq)
             + (size_t)nq + (size_t)(nnu * nnu) + (size_t)nnu + (size_t)(nnu * m->ntau)
             + (size_t)(nq + nnu) + 6u * (size_t)nq;
    mc_sample *s = calloc(1, sizeof *s);
    double *buf = calloc(n, sizeof *buf);
    if (!s || !buf) {
        free(s);
        free(buf);
        return NULL;
    }
    s->m = m;
    s->buf = buf;
    s->p = buf;              buf += m->nparam;
    s->x = buf;              buf += nq + nnu;
    s->q = s->x;
    s->nu = s->x + nq;
    s->tau = buf;            buf += m->ntau;
    s->qdot = buf;           buf += nq;
    s->A = buf;              buf += m->nc * nq;
    s->S = buf;              buf += nq * nnu;
    s->M = buf;              buf += nq * nq;
    s->V = buf;              buf += nq;
    s->H = buf;              buf += nnu * nnu;
    s->h = buf;              buf += nnu;
    s->E = buf;              buf += nnu * m->ntau;
    s->xdot = buf;           buf += nq + nnu;
    s->Sdot = buf;           buf += nq * nnu;
    s->Q = buf;              buf += nq;
    s->D = buf;              buf += nq;
    s->Sdot_err = buf;       buf += nq * nnu;
    s->Mdot = buf;           buf += nq * nq;
    s->Mdot_err = buf;       buf += nq * nq;
    s->dTdq = buf;           buf += nq;
    s->dTdq_err = buf;       buf += nq;
    s->dTdq_scale = buf;     buf += nq;
    s->Vscale = buf;
    return s;
}

void mc_sample_free(mc_sample *s)
{
    if (s) {
        free(s->buf);
        free(s);
    }
}

void mc_sample_draw(mc_sample *s, mc_rng *rng)
{
    const ws_model *m = s->m;
    int nq = m->nq;
    double e[nq], dM[nq * nq], dM_err[nq * nq], w[nq], w_abs[nq], we[nq], Mdq_abs[nq];
    double qd_abs[nq];

    mc_random_params(m, rng, s->p);
    mc_random_state(m, rng, s->x);
    mc_random_tau(m, rng, s->tau);

    m->null_space(s->q, s->p, s->S);
    mc_mul(nq, m->nnu, 1, s->S, 0, s->nu, s->qdot, NULL);
    m->constraint_matrix(s->q, s->p, s->A);
    m->mass_matrix(s->q, s->p, s->M);
    m->bias_forces(s->q, s->qdot, s->p, s->V);
    m->reduced_mass(s->q, s->p, s->H);
    m->reduced_bias(s->q, s->nu, s->p, s->h);
    m->input_map(s->q, s->p, s->E);
    m->rhs(s->x, s->tau, s->p, s->xdot);
    s->T = m->kinetic_energy(s->x, s->p);
    memset(s->Q, 0, (size_t)nq * sizeof *s->Q);
    memset(s->D, 0, (size_t)nq * sizeof *s->D);
    if (m->joint_forces) {
        double zero[m->ntau + 1];
        memset(zero, 0, sizeof zero);
        m->joint_forces(s->qdot, zero, s->p, s->D);
        for (int i = 0; i < nq; i++)
            s->D[i] = -s->D[i];
        m->joint_forces(s->qdot, s->tau, s->p, s->Q);
    } else {
        for (int j = 0; j < m->ntau; j++)
            s->Q[m->driven_q[j]] += s->tau[j];
    }

    mc_rate(m, m->null_space, nq, m->nnu, s->q, s->qdot, s->p, s->Sdot, s->Sdot_err);
    mc_rate(m, m->mass_matrix, nq, nq, s->q, s->qdot, s->p, s->Mdot, s->Mdot_err);

    /* dT/dq_i from dM/dq_i: along the unit direction e_i, mc_rate is a partial
     * derivative (and exactly zero off the angles). */
    mc_abs(nq, s->qdot, qd_abs);
    for (int i = 0; i < nq; i++) {
        memset(e, 0, sizeof e);
        e[i] = 1.0;
        mc_rate(m, m->mass_matrix, nq, nq, s->q, e, s->p, dM, dM_err);
        mc_mul(nq, nq, 1, dM, 0, s->qdot, w, w_abs);
        mc_mul(nq, nq, 1, dM_err, 0, qd_abs, we, NULL);
        s->dTdq[i] = s->dTdq_err[i] = s->dTdq_scale[i] = 0.0;
        for (int k = 0; k < nq; k++) {
            s->dTdq[i] += 0.5 * s->qdot[k] * w[k];
            s->dTdq_err[i] += 0.5 * qd_abs[k] * we[k];
            s->dTdq_scale[i] += 0.5 * qd_abs[k] * w_abs[k];
        }
    }
    mc_mul(nq, nq, 1, s->Mdot, 0, s->qdot, w, Mdq_abs);
    for (int i = 0; i < nq; i++)
        s->Vscale[i] = Mdq_abs[i] + s->dTdq_scale[i];
}

/* ---- reference values ------------------------------------------------------- */

void mc_reference_h(const mc_sample *s, double h[], double fd[], double terms[])
{
    const ws_model *m = s->m;
    int nq = m->nq, nnu = m->nnu;
    double Sdnu[nq], Sdnu_abs[nq], f[nq], f_abs[nq], nu_abs[nnu], Se[nq], MSe[nq];
    double Sa[nq * nnu], Ma[nq * nq];

    mc_mul(nq, nnu, 1, s->Sdot, 0, s->nu, Sdnu, Sdnu_abs);
    mc_mul(nq, nq, 1, s->M, 0, Sdnu, f, NULL);
    mc_abs(nq * nq, s->M, Ma);
    mc_mul(nq, nq, 1, Ma, 0, Sdnu_abs, f_abs, NULL);
    for (int k = 0; k < nq; k++) {
        f[k] += s->V[k] + s->D[k];
        f_abs[k] += s->Vscale[k] + fabs(s->D[k]);
    }
    mc_mul(nnu, nq, 1, s->S, 1, f, h, NULL);
    mc_abs(nq * nnu, s->S, Sa);
    mc_mul(nnu, nq, 1, Sa, 1, f_abs, terms, NULL);

    mc_abs(nnu, s->nu, nu_abs);
    mc_mul(nq, nnu, 1, s->Sdot_err, 0, nu_abs, Se, NULL);
    mc_mul(nq, nq, 1, Ma, 0, Se, MSe, NULL);
    mc_mul(nnu, nq, 1, Sa, 1, MSe, fd, NULL);
}

int mc_reference_nudot(const mc_sample *s, double nudot[], double scale[])
{
    const ws_model *m = s->m;
    int nnu = m->nnu, signum, status;
    double LU[nnu * nnu], Hinv[nnu * nnu], b[nnu], href[nnu], fd[nnu], terms[nnu];
    double sz[nnu], Ha[nnu * nnu], xa[nnu], Hx_abs[nnu];
    size_t perm_data[nnu];
    gsl_permutation perm = {(size_t)nnu, perm_data};
    gsl_matrix_view LUv = gsl_matrix_view_array(LU, (size_t)nnu, (size_t)nnu);
    gsl_matrix_view Hiv = gsl_matrix_view_array(Hinv, (size_t)nnu, (size_t)nnu);
    gsl_vector_view bv = gsl_vector_view_array(b, (size_t)nnu);
    gsl_vector_view xv = gsl_vector_view_array(nudot, (size_t)nnu);

    mc_mul(nnu, m->ntau, 1, s->E, 0, s->tau, b, sz);
    mc_reference_h(s, href, fd, terms);
    for (int i = 0; i < nnu; i++) {
        b[i] -= s->h[i];
        sz[i] += terms[i];
    }
    memcpy(LU, s->H, sizeof LU);
    if ((status = gsl_linalg_LU_decomp(&LUv.matrix, &perm, &signum)) != 0 ||
        (status = gsl_linalg_LU_solve(&LUv.matrix, &perm, &bv.vector, &xv.vector)) != 0 ||
        (status = gsl_linalg_LU_invert(&LUv.matrix, &perm, &Hiv.matrix)) != 0)
        return status;

    mc_abs(nnu * nnu, s->H, Ha);
    mc_abs(nnu, nudot, xa);
    mc_mul(nnu, nnu, 1, Ha, 0, xa, Hx_abs, NULL);
    for (int i = 0; i < nnu; i++)
        Hx_abs[i] += sz[i];
    mc_abs(nnu * nnu, Hinv, Ha);
    mc_mul(nnu, nnu, 1, Ha, 0, Hx_abs, scale, NULL);
    return 0;
}

/* ---- checks ---------------------------------------------------------------- */

void mc_check_begin(mc_check *c, const char *model, const char *what, double tol)
{
    c->model = model;
    c->what = what;
    c->tol = tol;
    c->worst = 0.0;
    c->worst_rel = 0.0;
    c->sample = 0;
}

void mc_expect_sized(mc_check *c, int row, int col, double got, double want,
                     double scale, double size)
{
    double err = fabs(got - want);
    /* Written so that NaN anywhere fails. */
    if (!(err <= c->tol * scale)) {
        print_error("%s: %s[%d][%d] at sample %d: got %.17g, want %.17g, "
                    "|diff| %.3g > %.3g * scale %.3g\n",
                    c->model, c->what, row, col, c->sample, got, want, err,
                    c->tol, scale);
        fail();
    }
    if (scale > 0.0)
        c->worst = fmax(c->worst, err / scale);
    if (size > 0.0)
        c->worst_rel = fmax(c->worst_rel, err / size);
}

void mc_expect(mc_check *c, int row, int col, double got, double want, double scale)
{
    mc_expect_sized(c, row, col, got, want, scale, scale);
}

void mc_check_report(const mc_check *c)
{
    print_message("%-20s %-34s worst rel. error %.2e, %.2e of tolerance %.0e\n", c->model,
                  c->what, c->worst_rel, c->worst, c->tol);
}
