/* plan_posture.c: the quintic posture plan and its steering (see plan_posture.h). */
#include "plan_posture.h"

#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>

#include "plan.h"
#include "small_la.h"
#include "steer.h"

/* The s-derivatives of sigma(s) and eta(s) (the velocities per unit ds/dt)
 * are 5-point central differences of the exact functions, step H_S in s:
 * truncation ~H_S^4 f^(5)/30 ~ 1e-9 of f for the plans' turns of a few rad,
 * rounding ~1e-16 |f| / H_S^2 ~ 1e-12 for the second derivative. Both are far
 * below what the feedback corrects; the plan's own posture is exact. The
 * functions are smooth past s = 0 and 1 (theta(s) is linear), so the
 * stencils need no one-sided form at the ends. */
#define H_S 1e-2

int ws_posture_plan_supports(const ws_model *m, const char **why)
{
    const char *no = NULL;
    if (m->mobility_degree + m->steer_degree != 3)
        no = "the posture planner needs delta_m + delta_s = 3 (classes (3,0), (2,1), (1,2))";
    else if (m->nsteer != m->steer_degree)
        no = "the posture planner needs one steering coordinate per degree of steerability";
    else if (!m->body_twist || (m->nsteer > 0 && (!m->steering_angles || !m->wheel_geometry)))
        no = "the model descriptor lacks body_twist, steering_angles or wheel_geometry";
    else if (m->nnu > WS_POSTURE_MAX_NU || m->nq > WS_POSTURE_MAX_Q ||
             m->nwheel > WS_POSTURE_MAX_WHEEL || m->nsteer > WS_STEER_MAX)
        no = "the model is larger than the posture planner's fixed sizes";
    if (why && no)
        *why = no;
    return no == NULL;
}

/* The body twist direction w(s) = (R(theta(s))^T dp, dtheta). */
static void direction(const ws_posture_plan *pl, double s, double w[3])
{
    const double th = pl->from[2] + s * pl->delta[2], c = cos(th), sn = sin(th);
    w[0] = c * pl->delta[0] + sn * pl->delta[1];
    w[1] = -sn * pl->delta[0] + c * pl->delta[1];
    w[2] = pl->delta[2];
}

/* The timing law s(u) = 10u^3 - 15u^4 + 6u^5 on u = t/tf in [0, 1]. */
static double timing(double u)
{
    return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

/* The time at which the plan reaches s in [0, 1]: s(u) increases strictly,
 * so bisection to 1e-12 of tf (60 halvings) finds it. */
static double time_of(double s, double tf)
{
    double lo = 0.0, hi = 1.0;
    int i;
    for (i = 0; i < 60; i++) {
        const double mid = 0.5 * (lo + hi);
        if (timing(mid) < s)
            lo = mid;
        else
            hi = mid;
    }
    return tf * 0.5 * (lo + hi);
}

int ws_posture_eta(const ws_model *m, const double p[], const double q[], const double twist[3],
                   double eta[])
{
    const int dm = m->nnu - m->nsteer;
    double T[3 * WS_POSTURE_MAX_NU], nu[WS_POSTURE_MAX_NU], N[WS_POSTURE_MAX_NU * WS_POSTURE_MAX_NU];
    double col[3], res = 0.0, tw = 0.0;
    int i, j;
    /* T, 3 x delta_m: the twist of each unit eta (zeta moves no platform). */
    for (j = 0; j < m->nnu; j++)
        nu[j] = 0.0;
    for (j = 0; j < dm; j++) {
        nu[j] = 1.0;
        m->body_twist(q, nu, p, col);
        nu[j] = 0.0;
        for (i = 0; i < 3; i++) {
            if (!isfinite(col[i]))
                return GSL_ESING;
            T[i * dm + j] = col[i];
        }
    }
    /* The least-squares eta of T eta = twist (delta_m <= 3): well
     * conditioned wherever the rows are regular, which the residual check
     * below confirms. A pivot of T^T T lost below 1e-10 of its largest
     * diagonal entry: rows singular at this steering. */
    if (ws_la_normal_solve(T, 3, dm, twist, 0.0, 1e-10, N, eta))
        return GSL_ESING;
    /* The twist must be one the rows express: residual within rounding
     * (1e-9 of the twist; an admissible twist leaves ~1e-15). */
    for (i = 0; i < 3; i++) {
        double r = -twist[i];
        for (j = 0; j < dm; j++)
            r += T[i * dm + j] * eta[j];
        res += r * r;
        tw += twist[i] * twist[i];
    }
    return sqrt(res) <= 1e-9 * sqrt(tw) ? 0 : GSL_EDOM;
}

/* The configuration q at the reference steering (posture and the other
 * coordinates 0: body_twist and steering depend only on sigma). */
static void steer_q(const ws_model *m, const double sigma[], double q[])
{
    int k;
    for (k = 0; k < m->nq; k++)
        q[k] = 0.0;
    for (k = 0; k < m->nsteer; k++)
        q[m->steer_q[k]] = sigma[k];
}

/* sigma(s) from the grid's nearest warm start, and eta(s) per unit ds/dt. */
static int at_s(const ws_posture_plan *pl, double s, double sigma[], double eta[])
{
    const ws_model *m = pl->m;
    double w[3], q[WS_POSTURE_MAX_Q];
    int j = (int)floor(s * WS_POSTURE_NGRID + 0.5), k;
    j = j < 0 ? 0 : j > WS_POSTURE_NGRID ? WS_POSTURE_NGRID : j;
    direction(pl, s, w);
    for (k = 0; k < m->nsteer; k++)
        sigma[k] = pl->sigma_grid[j * WS_POSTURE_MAX_NU + k];
    if (m->nsteer > 0 && (w[0] != 0.0 || w[1] != 0.0 || w[2] != 0.0) &&
        ws_steer_solve(&pl->steer, w, WS_STEER_NEAREST, sigma, NULL))
        return GSL_ESING;
    steer_q(m, sigma, q);
    return ws_posture_eta(m, pl->p, q, w, eta);
}

/* The steering at grid point j, where the platform moves along w, solved
 * from sigma (the previous point's; overwritten) into the grid. A wheel
 * centre that (nearly) stops while the platform moves, a failed solve or a
 * jump is a singularity of the plan: GSL_ESING, with why. */
static int grid_steering(ws_posture_plan *pl, int j, const double w[3], double scale, double sigma[],
                         const char **why)
{
    const ws_model *m = pl->m;
    const ws_steer *st = &pl->steer;
    const double platform = hypot(hypot(w[0], w[1]), w[2] * scale);
    double prev[WS_POSTURE_MAX_NU];
    int k, status;
    for (k = 0; k < m->nsteer; k++)
        prev[k] = sigma[k];
    for (k = 0; k < m->nsteerable; k++) {
        /* 1e-3 of the platform's motion: the steering rate, ~1/|u|,
         * would be a thousand times the plan's turning rate. */
        if (hypot(w[0] - w[2] * st->y[k], w[1] + w[2] * st->x[k]) <= 1e-3 * platform) {
            pl->singular_wheel = st->wheel[k];
            if (why)
                *why = "the instantaneous centre of rotation crosses a steerable wheel's "
                       "centre, where its steering is undefined";
            return GSL_ESING;
        }
    }
    status = ws_steer_solve(st, w, WS_STEER_NEAREST, sigma, &pl->singular_wheel);
    if (status) {
        if (why)
            *why = ws_steer_status_text(status);
        return GSL_ESING;
    }
    for (k = 0; k < m->nsteer; k++)
        if (j > 0 && fabs(sigma[k] - prev[k]) > 0.25) {
            pl->singular_wheel = -1;
            if (why)
                *why = "the steering turns by more than 0.25 rad within 1/512 of the "
                       "plan: the path passes (nearly) through a steering singularity";
            return GSL_ESING;
        }
    for (k = 0; k < m->nsteer; k++)
        pl->sigma_grid[j * WS_POSTURE_MAX_NU + k] = sigma[k];
    return 0;
}

int ws_posture_plan_init(ws_posture_plan *pl, const ws_model *m, const double p[],
                         const double from[3], const double to[3], double tf,
                         const double sigma0[], const char **why, double *where)
{
    double sigma[WS_POSTURE_MAX_NU], scale;
    const ws_steer *st = &pl->steer;
    int i, j, k;

    if (!ws_posture_plan_supports(m, why) || !p || !(isfinite(tf) && tf > 0.0))
        return GSL_EINVAL;
    for (i = 0; i < 3; i++)
        if (!isfinite(from[i]) || !isfinite(to[i]))
            return GSL_EINVAL;
    memset(pl, 0, sizeof *pl);
    pl->singular_wheel = -1;
    pl->m = m;
    pl->p = p;
    pl->tf = tf;
    for (i = 0; i < 3; i++)
        pl->from[i] = from[i];
    pl->delta[0] = to[0] - from[0];
    pl->delta[1] = to[1] - from[1];
    pl->delta[2] = ws_wrap_angle(to[2] - from[2]);
    if (m->nsteer > 0 && ws_steer_init(&pl->steer, m, p))
        return GSL_EINVAL;
    for (k = 0; k < m->nsteer; k++)
        sigma[k] = sigma0 ? sigma0[k] : 0.0;
    /* A length that makes the rotation comparable with the translation. */
    scale = m->nsteer > 0 ? st->scale : 1.0;

    /* Walk the grid: each steering solve starts from the previous one, so
     * the steering is continuous; a wheel centre that (nearly) stops while
     * the platform moves, a failed solve, a jump, or a twist the velocity
     * rows cannot express is a singularity of the plan. */
    for (j = 0; j <= WS_POSTURE_NGRID; j++) {
        const double s = (double)j / WS_POSTURE_NGRID;
        double w[3], q[WS_POSTURE_MAX_Q], eta[WS_POSTURE_MAX_NU];
        direction(pl, s, w);
        if (where)
            *where = j == 0 ? 0.0 : time_of(s, tf);   /* the grid point being checked */
        if (m->nsteer > 0 && hypot(hypot(w[0], w[1]), w[2]) == 0.0) {
            /* No motion at all (from = to): the steering stays where it is. */
            for (k = 0; k < m->nsteer; k++)
                pl->sigma_grid[j * WS_POSTURE_MAX_NU + k] = sigma[k];
        } else if (m->nsteer > 0 && grid_steering(pl, j, w, scale, sigma, why)) {
            return GSL_ESING;
        }
        if (hypot(hypot(w[0], w[1]), w[2]) == 0.0)
            continue;   /* no motion at all: nothing to express */
        steer_q(m, sigma, q);
        if (ws_posture_eta(m, p, q, w, eta)) {
            if (why)
                *why = "the model's velocity rows cannot express the planned twist at this "
                       "steering (they are singular there)";
            return GSL_ESING;
        }
    }
    return 0;
}

int ws_posture_plan_eval(const ws_posture_plan *pl, double t, ws_posture_ref *ref)
{
    static const double c1[5] = { 1.0 / 12, -8.0 / 12, 0.0, 8.0 / 12, -1.0 / 12 };
    static const double c2[5] = { -1.0 / 12, 16.0 / 12, -30.0 / 12, 16.0 / 12, -1.0 / 12 };
    const ws_model *m = pl->m;
    const int dm = m->nnu - m->nsteer, ns = m->nsteer;
    double u, s, sd, sdd, w[3];
    double sig[5][WS_POSTURE_MAX_NU], eta[5][WS_POSTURE_MAX_NU];
    int i, k, moving;

    if (t >= pl->tf) {
        u = 1.0;
        sd = sdd = 0.0;
    } else {
        u = t > 0.0 ? t / pl->tf : 0.0;
        sd = u * u * (30.0 + u * (-60.0 + 30.0 * u)) / pl->tf;
        sdd = u * (60.0 + u * (-180.0 + 120.0 * u)) / (pl->tf * pl->tf);
    }
    s = timing(u);
    for (i = 0; i < 3; i++) {
        ref->pose[i] = pl->from[i] + s * pl->delta[i];
        ref->rate[i] = sd * pl->delta[i];
    }
    direction(pl, s, w);
    for (i = 0; i < 3; i++)
        ref->twist[i] = sd * w[i];

    /* Five points s + (i-2) H_S, the middle one s itself; at rest (both
     * rates 0) the derivatives are not needed. */
    moving = sd != 0.0 || sdd != 0.0;
    for (i = 0; i < 5; i++)
        if ((i == 2 || moving) && at_s(pl, s + (i - 2) * H_S, sig[i], eta[i]))
            return GSL_ESING;
    for (k = 0; k < ns; k++) {
        double d1 = 0.0, d2 = 0.0;
        for (i = 0; moving && i < 5; i++) {
            d1 += c1[i] * sig[i][k];
            d2 += c2[i] * sig[i][k];
        }
        d1 /= H_S;
        d2 /= H_S * H_S;
        ref->sigma[k] = sig[2][k];
        ref->nu[dm + k] = sd * d1;
        ref->nudot[dm + k] = sdd * d1 + sd * sd * d2;
    }
    for (k = 0; k < dm; k++) {
        double d1 = 0.0;
        for (i = 0; moving && i < 5; i++)
            d1 += c1[i] * eta[i][k];
        d1 /= H_S;
        ref->nu[k] = sd * eta[2][k];
        ref->nudot[k] = sdd * eta[2][k] + sd * sd * d1;
    }
    return 0;
}

void ws_posture_plan_reference(void *ctx, double t, double pose[3])
{
    const ws_posture_plan *pl = ctx;
    const double s = timing(t >= pl->tf ? 1.0 : t > 0.0 ? t / pl->tf : 0.0);
    int i;
    for (i = 0; i < 3; i++)
        pose[i] = pl->from[i] + s * pl->delta[i];
}

void ws_posture_plan_start_direction(const ws_posture_plan *pl, double w[3])
{
    direction(pl, 0.0, w);
}
