/* test_firmware_api.c: the generated firmware API of every model, at
 * MC_SAMPLES random states, parameters and inputs (model_check.h):
 *   - the multipliers satisfy A^T lambda = Q - M qdd - V (Q = B tau - D);
 *   - the contact forces and their moments add up to the rates of the linear
 *     and the angular momentum (the force and moment balance of the robot);
 *   - the normal loads carry the weight, whatever the motion;
 *   - inverse_dynamics inverts rhs;
 *   - rhs_jacobian and rhs_param_jacobian match central differences;
 *   - steering_jacobian matches central differences of steering_angles;
 *   - odometry inverts wheel_speeds on the constraint manifold.
 * The multipliers against the KKT solve are in test_lagrange.c. */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <gsl/gsl_linalg.h>

#include <cmocka.h>

#include "model_check.h"

#define SEED 0x4649524d57415245ULL  /* "FIRMWARE" */

/* The bound for identities that hold exactly in real arithmetic and
 * are evaluated in a few hundred double operations: 1e-12 of the size of
 * their terms (4500 eps). */
#define IDENTITY_TOL 1e-12

#define FOR_EACH_MODEL(m) for (const ws_model *const *mp_ = ws_models; (m = *mp_) != NULL; mp_++)

/* qdd = Sdot nu + S nudot with Sdot nu = d(S nu)/dq qdot, the q-block of Jx:
 * exact up to rounding, no differencing. */
static void acceleration(const mc_sample *s, const double Jx[], double qdd[], double qdd_abs[])
{
    const ws_model *m = s->m;
    int nq = m->nq, nx = nq + m->nnu;
    for (int i = 0; i < nq; i++) {
        double a = 0, aa = 0;
        for (int j = 0; j < nq; j++) {
            a += Jx[i * nx + j] * s->qdot[j];
            aa += fabs(Jx[i * nx + j] * s->qdot[j]);
        }
        for (int j = 0; j < m->nnu; j++) {
            a += s->S[i * m->nnu + j] * s->xdot[nq + j];
            aa += fabs(s->S[i * m->nnu + j] * s->xdot[nq + j]);
        }
        qdd[i] = a;
        qdd_abs[i] = aa;
    }
}

static void test_multipliers_balance_the_lagrangian_equations(void **state)
{
    (void)state;
    const ws_model *m;
    FOR_EACH_MODEL(m)
    {
        if (!m->constraint_forces) continue;
        int nq = m->nq, nc = m->nc, nx = nq + m->nnu;
        double lambda[nc], Jx[nx * nx], Jtau[nx * m->ntau], qdd[nq], qdd_abs[nq], Mq[nq], Mq_abs[nq];
        double Al[nq], Al_abs[nq];
        mc_check c;
        mc_rng rng;
        mc_sample *s = mc_sample_new(m);
        assert_non_null(s);
        mc_rng_seed(&rng, SEED);
        mc_check_begin(&c, m->name, "A^T lambda = Q - M qdd - V", IDENTITY_TOL);
        for (int i = 0; i < MC_SAMPLES; i++) {
            c.sample = i;
            mc_sample_draw(s, &rng);
            m->constraint_forces(s->x, s->tau, s->p, lambda);
            m->rhs_jacobian(s->x, s->tau, s->p, Jx, Jtau);
            acceleration(s, Jx, qdd, qdd_abs);
            mc_mul(nq, nq, 1, s->M, 0, qdd, Mq, NULL);
            {
                double Ma[nq * nq];
                mc_abs(nq * nq, s->M, Ma);
                mc_mul(nq, nq, 1, Ma, 0, qdd_abs, Mq_abs, NULL);
            }
            mc_mul(nq, nc, 1, s->A, 1, lambda, Al, Al_abs);
            /* Normwise: lambda mixes every row of the residual, so each entry
             * of A^T lambda carries rounding of the largest terms of any row. */
            double b[nq], scale = 0;
            for (int k = 0; k < nq; k++) {
                double sk = Al_abs[k] + Mq_abs[k] + s->Vscale[k];
                b[k] = s->Q[k] - Mq[k] - s->V[k];
                sk += fabs(s->Q[k]);
                scale = fmax(scale, sk);
            }
            for (int k = 0; k < nq; k++) mc_expect(&c, k, 0, Al[k], b[k], scale);
        }
        mc_check_report(&c);
        mc_sample_free(s);
    }
}

/* Newton and Euler for the whole robot: the horizontal ground forces add up
 * to the rate of the linear momentum P = (M qdot)[x, y], and their moments
 * about the world origin to the rate of the angular momentum about it,
 * L = x P_y - y P_x + (M qdot)[theta], with the world origin put where the
 * body origin is at the sample. L is the momentum conjugate to a
 * rotation of the whole robot about the origin (x, y and theta move, wheel
 * and steering angles do not), under which T is invariant, so dL/dt is that
 * rotation's generalized force (Noether): the moments of the ground forces.
 * The wheel torques act between the platform and its wheels about their
 * horizontal axles, so they drop out of both balances, as the bearings'
 * reactions do; the wheels' and castors' own masses and inertias are in M.
 * Each wheel's force is rebuilt in the world frame from the wheel geometry
 * and the documented frame of contact_forces (longitudinal along
 * (-sin a, cos a), lateral along (cos a, sin a), a = alpha + beta plus the
 * steering angle from q), applied at the contact point under the wheel
 * centre, the axis plus d (sin a, -cos a): so the test checks the sign
 * convention, the wheel frames and the points of application, not only the
 * multipliers. The rates are taken along the flow: P and L at x(t +- d), one
 * RK4 step each way (local error d^5), by a central difference whose
 * truncation error, d^2/6 times the third derivative, is estimated per sample
 * from the difference with step 2d (Richardson), plus the rounding of P and
 * L, 16 eps times the size of their terms over d. */
static void rk4_step(const ws_model *m, const double x[], const double tau[], const double p[], double dt,
                     double out[])
{
    int nx = m->nq + m->nnu;
    double k1[nx], k2[nx], k3[nx], k4[nx], y[nx];
    m->rhs(x, tau, p, k1);
    for (int i = 0; i < nx; i++) y[i] = x[i] + 0.5 * dt * k1[i];
    m->rhs(y, tau, p, k2);
    for (int i = 0; i < nx; i++) y[i] = x[i] + 0.5 * dt * k2[i];
    m->rhs(y, tau, p, k3);
    for (int i = 0; i < nx; i++) y[i] = x[i] + dt * k3[i];
    m->rhs(y, tau, p, k4);
    for (int i = 0; i < nx; i++) out[i] = x[i] + dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

/* P (x, y) and L about the world origin at x, and the size of their terms. */
static void momenta(const ws_model *m, const double x[], const double p[], double PL[3], double terms[3])
{
    int nq = m->nq, nnu = m->nnu;
    double S[nq * nnu], M[nq * nq], qd[nq], Mq[3] = {0, 0, 0}, Mq_abs[3] = {0, 0, 0};
    m->null_space(x, p, S);
    m->mass_matrix(x, p, M);
    mc_mul(nq, nnu, 1, S, 0, x + nq, qd, NULL);
    for (int r = 0; r < 3; r++)
        for (int j = 0; j < nq; j++) {
            Mq[r] += M[r * nq + j] * qd[j];
            Mq_abs[r] += fabs(M[r * nq + j] * qd[j]);
        }
    PL[0] = Mq[0];
    PL[1] = Mq[1];
    PL[2] = x[0] * Mq[1] - x[1] * Mq[0] + Mq[2];
    terms[0] = Mq_abs[0];
    terms[1] = Mq_abs[1];
    terms[2] = fabs(x[0]) * Mq_abs[1] + fabs(x[1]) * Mq_abs[0] + Mq_abs[2];
}

/* The world force (x, y) and the moment about the world origin of the
 * contact forces F at x, and the size of their terms. */
static void ground_wrench(const ws_model *m, const double x[], const double p[], const double F[],
                          double W[3], double size[3])
{
    int nw = m->nwheel;
    double geo[WS_WHEEL_NGEO * nw], beta[m->nsteerable > 0 ? m->nsteerable : 1];
    const double c = cos(x[2]), s = sin(x[2]);
    m->wheel_geometry(p, geo);
    if (m->nsteerable > 0)
        m->steering_angles(x, p, beta);
    W[0] = W[1] = W[2] = size[0] = size[1] = size[2] = 0;
    for (int w = 0; w < nw; w++) {
        const double *g = geo + WS_WHEEL_NGEO * w;
        const int sq = m->wheel_steer_q1[w], sb = m->wheel_steerable1[w];
        /* A castor turns by its q entry, a steerable wheel by beta(sigma); a
         * Swedish wheel's one force acts along its rollers' normal, at gamma. */
        const double a = g[WS_WHEEL_ANGLE] + (sq ? x[sq - 1] : sb ? beta[sb - 1] : 0) + g[WS_WHEEL_ROLLER];
        const double d = g[WS_WHEEL_OFFSET];
        const double cx = g[WS_WHEEL_X] + d * sin(a), cy = g[WS_WHEEL_Y] - d * cos(a);
        const double fbx = -F[2 * w] * sin(a) + F[2 * w + 1] * cos(a);
        const double fby = F[2 * w] * cos(a) + F[2 * w + 1] * sin(a);
        const double fx = c * fbx - s * fby, fy = s * fbx + c * fby;
        const double rx = x[0] + c * cx - s * cy, ry = x[1] + s * cx + c * cy;
        const double f = fabs(F[2 * w]) + fabs(F[2 * w + 1]);
        W[0] += fx;
        W[1] += fy;
        W[2] += rx * fy - ry * fx;
        size[0] += f;
        size[1] += f;
        size[2] += f * (fabs(x[0]) + fabs(x[1]) + fabs(cx) + fabs(cy));
    }
}

static void test_contact_forces_give_the_momentum_rates(void **state)
{
    (void)state;
    const double d = 1.0 / 1024;
    const ws_model *m;
    FOR_EACH_MODEL(m)
    {
        if (!m->contact_forces) continue;
        int nx = m->nq + m->nnu, nw = m->nwheel;
        double F[2 * nw], xs[4][nx], PL[4][3], terms[3], t[3], W[3], size[3];
        mc_check c;
        mc_rng rng;
        mc_sample *s = mc_sample_new(m);
        assert_non_null(s);
        mc_rng_seed(&rng, SEED + 1);
        mc_check_begin(&c, m->name, "ground force, moment = dP/dt, dL/dt", 1.0);
        for (int i = 0; i < MC_SAMPLES / 10; i++) {
            c.sample = i;
            mc_sample_draw(s, &rng);
            /* Moments about the fixed point where the body origin is now:
             * x and y are 0 there (nothing depends on them), so L carries
             * no large x P_y - y P_x whose rounding and truncation would
             * hide a small moment such as a castor's lateral force's. */
            double x0[nx];
            memcpy(x0, s->x, sizeof x0);
            x0[0] = x0[1] = 0;
            m->contact_forces(x0, s->tau, s->p, F);
            ground_wrench(m, x0, s->p, F, W, size);
            const double steps[4] = {-2 * d, -d, d, 2 * d};
            terms[0] = terms[1] = terms[2] = 0;
            for (int k = 0; k < 4; k++) {
                rk4_step(m, x0, s->tau, s->p, steps[k], xs[k]);
                momenta(m, xs[k], s->p, PL[k], t);
                for (int r = 0; r < 3; r++) terms[r] = fmax(terms[r], t[r]);
            }
            for (int r = 0; r < 3; r++) {
                double d1 = (PL[2][r] - PL[1][r]) / (2 * d), d2 = (PL[3][r] - PL[0][r]) / (4 * d);
                double bound = fabs(d1 - d2) + 16 * DBL_EPSILON * terms[r] / d + IDENTITY_TOL * size[r];
                mc_expect_sized(&c, r, 0, W[r], d1, bound, size[r] > 0 ? size[r] : 1);
            }
        }
        mc_check_report(&c);
        mc_sample_free(s);
    }
}

/* The vertical balance: the loads add up to the weight at rest, and to the
 * same weight under any motion (load transfer only moves load between the
 * wheels). At rest without acceleration nothing transfers. */
static void test_normal_loads_carry_the_weight(void **state)
{
    (void)state;
    const ws_model *m;
    FOR_EACH_MODEL(m)
    {
        if (!m->normal_loads) continue;
        int nq = m->nq, nx = nq + m->nnu, nw = m->nwheel;
        double N[nw], rest[nx], nudot[m->nnu], zero[m->nnu];
        mc_check c;
        mc_rng rng;
        mc_sample *s = mc_sample_new(m);
        assert_non_null(s);
        mc_rng_seed(&rng, SEED + 2);
        mc_check_begin(&c, m->name, "sum of normal loads = weight", IDENTITY_TOL);
        memset(zero, 0, sizeof zero);
        for (int i = 0; i < MC_SAMPLES; i++) {
            c.sample = i;
            mc_sample_draw(s, &rng);
            memcpy(rest, s->x, sizeof rest);
            memset(rest + nq, 0, sizeof(double) * (size_t)m->nnu);
            m->normal_loads(rest, zero, s->p, N);
            double weight = 0, wsize = 0;
            for (int w = 0; w < nw; w++) {
                weight += N[w];
                wsize += fabs(N[w]);
            }
            /* The weight is positive, and at rest it is M's translational mass times g > 0. */
            if (!(weight > 0)) fail_msg("%s: sample %d: the loads at rest add up to %g", m->name, i, weight);
            for (int j = 0; j < m->nnu; j++) nudot[j] = mc_uniform(&rng, -3, 3);
            m->normal_loads(s->x, nudot, s->p, N);
            double sum = 0, size = 0;
            for (int w = 0; w < nw; w++) {
                sum += N[w];
                size += fabs(N[w]);
            }
            mc_expect(&c, 0, 0, sum, weight, fmax(size, wsize));
        }
        mc_check_report(&c);
        mc_sample_free(s);
    }
}

/* tau -> nudot (rhs) -> tau (inverse_dynamics). Where E is square the torque
 * comes back; where it is wider the torque found gives the same nudot. */
static void test_inverse_dynamics_inverts_rhs(void **state)
{
    (void)state;
    const ws_model *m;
    FOR_EACH_MODEL(m)
    {
        if (!m->inverse_dynamics) {
            print_message("%-20s has no inverse_dynamics (see its report)\n", m->name);
            continue;
        }
        int nq = m->nq, nx = nq + m->nnu, nt = m->ntau;
        double tau2[nt], xdot2[nx];
        mc_check c;
        mc_rng rng;
        mc_sample *s = mc_sample_new(m);
        assert_non_null(s);
        mc_rng_seed(&rng, SEED + 3);
        mc_check_begin(&c, m->name, nt == m->nnu ? "inverse_dynamics(rhs(tau)) = tau" : "rhs(inverse_dynamics(nudot)) = nudot",
                       IDENTITY_TOL);
        for (int i = 0; i < MC_SAMPLES; i++) {
            c.sample = i;
            mc_sample_draw(s, &rng);
            m->inverse_dynamics(s->x, s->xdot + nq, s->p, tau2);
            double size = 0;
            for (int j = 0; j < nt; j++) size = fmax(size, fabs(s->tau[j]));
            if (nt == m->nnu) {
                for (int j = 0; j < nt; j++) mc_expect(&c, j, 0, tau2[j], s->tau[j], size);
            } else {
                double ref[m->nnu], scale[m->nnu];
                assert_int_equal(mc_reference_nudot(s, ref, scale), 0);
                m->rhs(s->x, tau2, s->p, xdot2);
                for (int j = 0; j < m->nnu; j++) mc_expect(&c, j, 0, xdot2[nq + j], s->xdot[nq + j], scale[j]);
            }
        }
        mc_check_report(&c);
        mc_sample_free(s);
    }
}

/* Central differences of rhs in each state entry, input and parameter. The
 * step of entry j is h_j = MC_FD_STEP |v_j| (MC_FD_STEP for a zero entry),
 * and the quotient divides by the step actually taken, (v + h) - (v - h),
 * exact by Sterbenz's lemma. The error of D(h) per entry: truncation
 * f''' h^2 / 6, estimated per entry by |D(h) - D(2h)| (three times it), and
 * rounding, MC_FD_ULPS eps |f|_max / h with |f|_max the largest |entry| of
 * rhs on the stencil (rhs is a few hundred operations, so 16 ulps of its
 * largest entry bounds each entry's rounding). A wrong derivative is wrong by
 * order one, outside this bound. */
static void check_columns(mc_check *c, const ws_model *m, const double x0[], const double tau0[],
                          const double p0[], int which, const double J[], int ncol)
{
    int nx = m->nq + m->nnu;
    double x[nx], tau[m->ntau], p[m->nparam], f[4][nx];
    for (int j = 0; j < ncol; j++) {
        double *v = which == 0 ? x : which == 1 ? tau : p;
        const double *v0 = which == 0 ? x0 : which == 1 ? tau0 : p0;
        double h = MC_FD_STEP * (v0[j] != 0 ? fabs(v0[j]) : 1), fmax_ = 0, step[4];
        for (int k = 0; k < 4; k++) {
            const double off[4] = {-2, -1, 1, 2};
            memcpy(x, x0, sizeof x);
            memcpy(tau, tau0, sizeof tau);
            memcpy(p, p0, sizeof p);
            v[j] = v0[j] + off[k] * h;
            step[k] = v[j];
            m->rhs(x, tau, p, f[k]);
            for (int i = 0; i < nx; i++) fmax_ = fmax(fmax_, fabs(f[k][i]));
        }
        /* The rounding of rhs itself, per entry: where an entry is a
         * difference of larger terms it exceeds an ulp of fmax_ by their
         * ratio. d1 meets it at the two points it differences, v0 -+ h:
         * measured there as the scatter of rhs about its tangent over a few
         * ulps of v_j, where the tangent moves it by far less. */
        double noise[nx], v1[nx];
        memset(noise, 0, sizeof noise);
        for (int at = 1; at <= 2; at++)
            for (int k = 1; k <= 3; k++) {
                memcpy(x, x0, sizeof x);
                memcpy(tau, tau0, sizeof tau);
                memcpy(p, p0, sizeof p);
                v[j] = step[at] + k * 4 * DBL_EPSILON * (step[at] != 0 ? fabs(step[at]) : 1);
                double dv = v[j] - step[at];
                m->rhs(x, tau, p, v1);
                for (int i = 0; i < nx; i++) {
                    double tangent = (f[2][i] - f[1][i]) / (step[2] - step[1]) * dv;
                    noise[i] = fmax(noise[i], fabs(v1[i] - f[at][i] - tangent));
                }
            }
        for (int i = 0; i < nx; i++) {
            double d1 = (f[2][i] - f[1][i]) / (step[2] - step[1]);
            double d2 = (f[3][i] - f[0][i]) / (step[3] - step[0]);
            /* d1's rounding: two entries' rounding over 2h. */
            double bound = fabs(d1 - d2) + MC_FD_ULPS * DBL_EPSILON * fmax_ / h + noise[i] / h;
            mc_expect_sized(c, i, j, J[i * ncol + j], d1, bound, fabs(d1) > 0 ? fabs(d1) : 1);
        }
    }
}

static void test_jacobians_match_central_differences(void **state)
{
    (void)state;
    const ws_model *m;
    FOR_EACH_MODEL(m)
    {
        int nx = m->nq + m->nnu;
        double Jx[nx * nx], Jtau[nx * m->ntau], Jp[nx * m->nparam];
        mc_check cx, ct, cp;
        mc_rng rng;
        mc_sample *s = mc_sample_new(m);
        assert_non_null(s);
        mc_rng_seed(&rng, SEED + 4);
        mc_check_begin(&cx, m->name, "Jx vs central differences", 1.0);
        mc_check_begin(&ct, m->name, "Jtau vs central differences", 1.0);
        mc_check_begin(&cp, m->name, "Jp vs central differences", 1.0);
        for (int i = 0; i < MC_SAMPLES; i++) {
            cx.sample = ct.sample = cp.sample = i;
            mc_sample_draw(s, &rng);
            m->rhs_jacobian(s->x, s->tau, s->p, Jx, Jtau);
            m->rhs_param_jacobian(s->x, s->tau, s->p, Jp);
            check_columns(&cx, m, s->x, s->tau, s->p, 0, Jx, nx);
            check_columns(&ct, m, s->x, s->tau, s->p, 1, Jtau, m->ntau);
            check_columns(&cp, m, s->x, s->tau, s->p, 2, Jp, m->nparam);
        }
        mc_check_report(&cx);
        mc_check_report(&ct);
        mc_check_report(&cp);
        mc_sample_free(s);
    }
}

/* Column j of steering_jacobian against mc_rate's central difference of
 * steering_angles along the unit rate of sigma_j, within mc_rate's error
 * bound plus the generated entry's own rounding, on every model with
 * steerable wheels. */
static void test_steering_jacobian_matches_central_differences(void **state)
{
    (void)state;
    const ws_model *m;
    int steered = 0;
    FOR_EACH_MODEL(m)
    {
        int nr = m->nsteerable, ns = m->nsteer;
        if (nr == 0) continue;
        steered++;
        assert_non_null(m->steering_jacobian);
        double D[nr * ns], d[nr], err[nr], rate[m->nq];
        mc_check c;
        mc_rng rng;
        mc_sample *s = mc_sample_new(m);
        assert_non_null(s);
        mc_rng_seed(&rng, SEED + 6);
        mc_check_begin(&c, m->name, "dbeta/dsigma vs central differences", 1.0);
        for (int i = 0; i < MC_SAMPLES; i++) {
            c.sample = i;
            mc_sample_draw(s, &rng);
            m->steering_jacobian(s->q, s->p, D);
            for (int j = 0; j < ns; j++) {
                memset(rate, 0, sizeof rate);
                rate[m->steer_q[j]] = 1;
                mc_rate(m, m->steering_angles, nr, 1, s->q, rate, s->p, d, err);
                for (int k = 0; k < nr; k++)
                    mc_expect_sized(&c, k, j, D[k * ns + j], d[k], err[k] + MC_ROUNDOFF * fabs(D[k * ns + j]),
                                    fabs(d[k]) > 0 ? fabs(d[k]) : 1);
            }
        }
        mc_check_report(&c);
        mc_sample_free(s);
    }
    assert_true(steered > 0);
}

/* The 2-norm condition number of the wheel rows of S on the platform
 * velocities eta (its first nnu - nsteer columns): of the driven wheels'
 * rows when they determine eta, as odometry chooses, else of all wheels'. */
static double odometry_condition(const ws_model *m, const double S[])
{
    int nw = m->nwheel, neta = m->nnu - m->nsteer, first = m->nq - nw;
    double kappa = INFINITY;
    for (int pass = 0; pass < 2 && !isfinite(kappa); pass++) {
        double rows[nw * neta], V[neta * neta], sv[neta], work[neta];
        int n = 0;
        for (int w = 0; w < nw; w++) {
            int driven = 0;
            for (int j = 0; j < m->ntau; j++) driven |= m->driven_q[j] == first + w;
            if (pass == 0 && !driven) continue;
            for (int j = 0; j < neta; j++) rows[n * neta + j] = S[(first + w) * m->nnu + j];
            n++;
        }
        if (n < neta) continue;
        gsl_matrix_view A = gsl_matrix_view_array(rows, (size_t)n, (size_t)neta);
        gsl_matrix_view Vv = gsl_matrix_view_array(V, (size_t)neta, (size_t)neta);
        gsl_vector_view svv = gsl_vector_view_array(sv, (size_t)neta), wv = gsl_vector_view_array(work, (size_t)neta);
        gsl_linalg_SV_decomp(&A.matrix, &Vv.matrix, &svv.vector, &wv.vector);
        /* Rank-deficient at this sample's scale: the generator's symbolic
         * rank test would not have picked these rows. */
        if (sv[neta - 1] > 1e-8 * sv[0]) kappa = sv[0] / sv[neta - 1];
    }
    return kappa;
}

/* nu -> wheel rates (on the manifold qdot = S nu) -> odometry -> nu; the
 * steering rates, which odometry reads first, as measured. The rates carry
 * the rounding of S nu, which the fit amplifies by up to the condition number
 * of the rows it fits: the bound is IDENTITY_TOL of |nu| times that. */
static void test_odometry_inverts_wheel_speeds(void **state)
{
    (void)state;
    const ws_model *m;
    FOR_EACH_MODEL(m)
    {
        if (!m->odometry) continue;
        int nq = m->nq, nw = m->nwheel, ns = m->nsteer;
        double dphi[nw], measured[ns + nw], nu[m->nnu];
        mc_check c;
        mc_rng rng;
        mc_sample *s = mc_sample_new(m);
        assert_non_null(s);
        mc_rng_seed(&rng, SEED + 5);
        mc_check_begin(&c, m->name, "odometry(wheel_speeds(nu)) = nu", IDENTITY_TOL);
        for (int i = 0; i < MC_SAMPLES; i++) {
            c.sample = i;
            mc_sample_draw(s, &rng);
            m->wheel_speeds(s->x, s->p, dphi);
            /* The wheel rates are the last rows of qdot = S nu, compared
             * normwise: a rate can be a near cancellation of terms as large as
             * the largest rate (a rear wheel's 1/r - T tan(delta)/(r Lw) at a
             * steering near its singularity), whose rounding is relative to
             * those terms, not to the small difference. */
            double rates = 1e-300;
            for (int w = 0; w < nw; w++)
                rates = fmax(rates, fabs(s->qdot[nq - nw + w]));
            for (int w = 0; w < nw; w++)
                mc_expect(&c, w, 0, dphi[w], s->qdot[nq - nw + w], rates);
            for (int z = 0; z < ns; z++)
                measured[z] = s->qdot[m->steer_q[z]];
            memcpy(measured + ns, dphi, sizeof dphi);
            m->odometry(s->x, measured, s->p, nu);
            double size = 0, kappa = odometry_condition(m, s->S);
            assert_true(isfinite(kappa));
            for (int j = 0; j < m->nnu; j++) size = fmax(size, fabs(s->nu[j]));
            size *= fmax(1.0, kappa);
            for (int j = 0; j < m->nnu; j++) mc_expect(&c, j, 1, nu[j], s->nu[j], size);
        }
        mc_check_report(&c);
        mc_sample_free(s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_multipliers_balance_the_lagrangian_equations),
        cmocka_unit_test(test_contact_forces_give_the_momentum_rates),
        cmocka_unit_test(test_normal_loads_carry_the_weight),
        cmocka_unit_test(test_inverse_dynamics_inverts_rhs),
        cmocka_unit_test(test_jacobians_match_central_differences),
        cmocka_unit_test(test_steering_jacobian_matches_central_differences),
        cmocka_unit_test(test_odometry_inverts_wheel_speeds),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
