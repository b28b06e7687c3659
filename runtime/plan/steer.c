/* steer.c: Gauss-Newton on the steerable wheels' no-slip rows (see steer.h). */
#include "steer.h"

#include <math.h>
#include <string.h>

#include "small_la.h"

#define WS_PI 3.14159265358979323846

/* A wheel centre moving slower than this fraction of the twist's size
 * (|v| + |omega| scale) is at the instantaneous centre of rotation: its
 * direction, computed to ~1e-16 of that size, would carry an angle error
 * above 1e-8 rad. */
#define ICR_TOL 1e-8
/* Converged when every row's sine of angle error is below this: each
 * wheel then points within 1e-12 rad of its centre's velocity normal. */
#define ROW_TOL 1e-12
/* Gauss-Newton moves no coordinate by more than this per step (rad): the
 * rows are periodic in beta with period pi, so a longer step could leave
 * the branch nearest the start. */
#define MAX_STEP 0.5
#define MAX_ITER 100
/* A coordinate that turns the rows less than this (in the normal matrix,
 * relative to its largest diagonal) is not determined by them. */
#define RANK_TOL 1e-12

const char *ws_steer_status_text(int status)
{
    switch (status) {
    case WS_STEER_OK: return "solved";
    case WS_STEER_BAD_INPUT: return "the model or the twist is not one the steering solver takes";
    case WS_STEER_ICR_AT_WHEEL: return "a steerable wheel's centre does not move (the instantaneous "
                                       "centre of rotation is at it): its steering is undetermined";
    case WS_STEER_NO_SOLUTION: return "no steering makes the twist admissible";
    case WS_STEER_RANK: return "the wheels' rows do not determine every steering coordinate here";
    case WS_STEER_NO_CONVERGENCE: return "the steering solver did not converge";
    }
    return "unknown steering status";
}

int ws_steer_init(ws_steer *s, const ws_model *m, const double p[])
{
    double geo[WS_WHEEL_NGEO * 32];
    int i, k;
    memset(s, 0, sizeof *s);
    if (!m || !p || m->nsteer <= 0 || m->nsteerable <= 0 || !m->steering_angles || !m->steering_jacobian ||
        !m->wheel_geometry || !m->wheel_steerable1 || !m->steer_q || m->nsteer > WS_STEER_MAX ||
        m->nsteerable > WS_STEER_MAX || m->nq > WS_STEER_MAX_Q || m->nwheel > 32)
        return WS_STEER_BAD_INPUT;
    s->m = m;
    s->p = p;
    s->nsteer = m->nsteer;
    s->nrow = m->nsteerable;
    for (k = 0; k < s->nrow; k++)
        s->wheel[k] = -1;
    m->wheel_geometry(p, geo);
    s->scale = 1e-3;
    for (i = 0; i < m->nwheel; i++) {
        const int k1 = m->wheel_steerable1[i];
        const double *g = geo + WS_WHEEL_NGEO * i;
        if (k1 <= 0)
            continue;
        if (k1 > s->nrow)
            return WS_STEER_BAD_INPUT;
        k = k1 - 1;
        s->wheel[k] = i;
        s->x[k] = g[WS_WHEEL_X];
        s->y[k] = g[WS_WHEEL_Y];
        s->alpha[k] = g[WS_WHEEL_ANGLE];
        if (!(isfinite(s->x[k]) && isfinite(s->y[k]) && isfinite(s->alpha[k])))
            return WS_STEER_BAD_INPUT;
        if (hypot(s->x[k], s->y[k]) > s->scale)
            s->scale = hypot(s->x[k], s->y[k]);
    }
    for (k = 0; k < s->nrow; k++)
        if (s->wheel[k] < 0)
            return WS_STEER_BAD_INPUT;
    return WS_STEER_OK;
}

/* q with the steering coordinates at sigma: steering_angles and
 * steering_jacobian read only those. */
static void steered_q(const ws_steer *s, const double sigma[], double q[])
{
    int j;
    for (j = 0; j < s->nsteer; j++)
        q[s->m->steer_q[j]] = sigma[j];
}

/* beta[nrow] at sigma. */
static void angles(const ws_steer *s, const double sigma[], double beta[])
{
    double q[WS_STEER_MAX_Q] = { 0 };
    steered_q(s, sigma, q);
    s->m->steering_angles(q, s->p, beta);
}

/* dbeta_k/dsigma_j, row-major nrow x nsteer: the generator's exact derivative. */
static void angle_jacobian(const ws_steer *s, const double sigma[], double D[])
{
    double q[WS_STEER_MAX_Q] = { 0 };
    steered_q(s, sigma, q);
    s->m->steering_jacobian(q, s->p, D);
}

/* The wheel centre's velocity, and the twist's size that ICR_TOL scales. */
static void centre_velocity(const ws_steer *s, int k, const double tw[3], double u[2])
{
    u[0] = tw[0] - tw[2] * s->y[k];
    u[1] = tw[1] + tw[2] * s->x[k];
}

static double twist_size(const ws_steer *s, const double tw[3])
{
    return fabs(tw[0]) + fabs(tw[1]) + fabs(tw[2]) * s->scale;
}

static int finite_n(const double *v, int n)
{
    int i;
    for (i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

/* Which wheel's centre is at rest, or -1. */
static int wheel_at_icr(const ws_steer *s, const double tw[3])
{
    const double size = twist_size(s, tw);
    int k;
    for (k = 0; k < s->nrow; k++) {
        double u[2];
        centre_velocity(s, k, tw, u);
        if (!(hypot(u[0], u[1]) > ICR_TOL * size))
            return k;
    }
    return -1;
}

/* Normalised rows r[k] = n.u/|u|, their Jacobian J = (rho.u/|u|) dbeta/dsigma
 * (when J is not NULL), and the rolling signs rho.u (when roll is not NULL). */
static void rows(const ws_steer *s, const double sigma[], const double tw[3], double r[],
                 double J[], double roll[])
{
    double beta[WS_STEER_MAX], D[WS_STEER_MAX * WS_STEER_MAX];
    int j, k;
    angles(s, sigma, beta);
    if (J)
        angle_jacobian(s, sigma, D);
    for (k = 0; k < s->nrow; k++) {
        double u[2], un;
        const double a = s->alpha[k] + beta[k], c = cos(a), sn = sin(a);
        centre_velocity(s, k, tw, u);
        un = hypot(u[0], u[1]);
        r[k] = un > 0.0 ? (c * u[0] + sn * u[1]) / un : 0.0;
        if (roll)
            roll[k] = -sn * u[0] + c * u[1];
        if (J)
            for (j = 0; j < s->nsteer; j++)
                J[k * s->nsteer + j] = un > 0.0 ? (-sn * u[0] + c * u[1]) / un * D[k * s->nsteer + j] : 0.0;
    }
}

/* The least-squares solution of J d = -r (J nrow x nsteer), with mu |d|^2
 * added: WS_STEER_RANK where the normal matrix has a pivot below RANK_TOL
 * of its largest diagonal entry. */
static int least_squares(const ws_steer *s, const double J[], const double r[], double mu, double d[])
{
    double A[WS_STEER_MAX * WS_STEER_MAX];
    int i;
    if (ws_la_normal_solve(J, s->nrow, s->nsteer, r, mu, RANK_TOL, A, d))
        return WS_STEER_RANK;
    for (i = 0; i < s->nsteer; i++)
        d[i] = -d[i];
    return WS_STEER_OK;
}

static double sum_sq(const double *r, int n)
{
    double v = 0.0;
    int i;
    for (i = 0; i < n; i++)
        v += r[i] * r[i];
    return v;
}

static double max_abs(const double *r, int n)
{
    double v = 0.0;
    int i;
    for (i = 0; i < n; i++)
        if (fabs(r[i]) > v)
            v = fabs(r[i]);
    return v;
}

/* The row (wheel) with the largest residual. */
static int worst_row(const double *r, int n)
{
    int i, w = 0;
    for (i = 1; i < n; i++)
        if (fabs(r[i]) > fabs(r[w]))
            w = i;
    return w;
}

/* Gauss-Newton from sigma (overwritten only on success), with a halving
 * line search on |r|^2. A singular normal matrix away from the solution
 * (a wheel square to its velocity, where its row is flat in beta) gets a
 * small Levenberg-Marquardt term; the rank is judged at the solution. */
static int gauss_newton(const ws_steer *s, const double tw[3], double sigma[], int *row)
{
    double x[WS_STEER_MAX], xt[WS_STEER_MAX], d[WS_STEER_MAX], r[WS_STEER_MAX], rt[WS_STEER_MAX];
    double J[WS_STEER_MAX * WS_STEER_MAX], f, ft;
    const int n = s->nsteer;
    int it, i, status;

    memcpy(x, sigma, sizeof(double) * (size_t)n);
    rows(s, x, tw, r, J, NULL);
    f = sum_sq(r, s->nrow);
    for (it = 0; it < MAX_ITER; it++) {
        double dmax, lambda = 1.0;
        int halvings;
        if (max_abs(r, s->nrow) <= ROW_TOL) {
            /* Converged; the rows must still fix every coordinate. One more
             * (quadratic) step takes sigma to rounding, whatever iterate
             * crossed the tolerance: the solution is then a smooth function
             * of the twist, as an integrator that differentiates it needs. */
            status = least_squares(s, J, r, 0.0, d);
            if (status) {
                *row = -1;
                return status;
            }
            for (i = 0; i < n; i++)
                sigma[i] = x[i] + d[i];
            return WS_STEER_OK;
        }
        status = least_squares(s, J, r, 0.0, d);
        if (status)
            status = least_squares(s, J, r, 1e-6, d);
        if (status) {
            *row = worst_row(r, s->nrow);
            return WS_STEER_NO_SOLUTION;
        }
        dmax = max_abs(d, n);
        if (dmax > MAX_STEP)
            for (i = 0; i < n; i++)
                d[i] *= MAX_STEP / dmax;
        for (halvings = 0; halvings < 40; halvings++, lambda *= 0.5) {
            for (i = 0; i < n; i++)
                xt[i] = x[i] + lambda * d[i];
            rows(s, xt, tw, rt, NULL, NULL);
            ft = sum_sq(rt, s->nrow);
            if (ft < f)
                break;
        }
        if (halvings == 40) {
            /* No descent along the Gauss-Newton direction: a minimum of |r|
             * that is not a root. */
            *row = worst_row(r, s->nrow);
            return WS_STEER_NO_SOLUTION;
        }
        memcpy(x, xt, sizeof(double) * (size_t)n);
        rows(s, x, tw, r, J, NULL);
        if (f - ft <= 1e-6 * f) {
            /* Near a root Gauss-Newton converges quadratically, |r|^2
             * falling by orders each step; toward a minimum of |r| that is
             * not a root it creeps linearly. A step that gains less than
             * 1e-6 of |r|^2 is that creep. */
            if (max_abs(r, s->nrow) > ROW_TOL) {
                *row = worst_row(r, s->nrow);
                return WS_STEER_NO_SOLUTION;
            }
        }
        f = ft;
    }
    *row = worst_row(r, s->nrow);
    return WS_STEER_NO_CONVERGENCE;
}

static int count_backward(const ws_steer *s, const double sigma[], const double tw[3])
{
    double r[WS_STEER_MAX], roll[WS_STEER_MAX];
    int k, n = 0;
    rows(s, sigma, tw, r, NULL, roll);
    for (k = 0; k < s->nrow; k++)
        if (roll[k] < 0.0)
            n++;
    return n;
}

static int set_wheel(const ws_steer *s, int row, int *wheel, int status)
{
    if (wheel)
        *wheel = row >= 0 && row < s->nrow ? s->wheel[row] : -1;
    return status;
}

int ws_steer_solve(const ws_steer *s, const double twist[3], int mode, double sigma[], int *wheel)
{
    int row = -1, status, back;
    if (!s || !s->m || !twist || !sigma || !finite_n(twist, 3) || !finite_n(sigma, s->nsteer))
        return set_wheel(s, -1, wheel, WS_STEER_BAD_INPUT);
    row = wheel_at_icr(s, twist);
    if (row >= 0)
        return set_wheel(s, row, wheel, WS_STEER_ICR_AT_WHEEL);
    status = gauss_newton(s, twist, sigma, &row);
    if (status)
        return set_wheel(s, row, wheel, status);
    back = mode == WS_STEER_ROLL_FORWARD ? count_backward(s, sigma, twist) : 0;
    if (back > 0) {
        /* Turn the coordinates of the wheels that roll backward by pi, which
         * turns those wheels (by pi for beta = sigma + const) onto the other
         * root, and polish from there; keep it if fewer wheels roll back. */
        double D[WS_STEER_MAX * WS_STEER_MAX], r[WS_STEER_MAX], roll[WS_STEER_MAX], alt[WS_STEER_MAX];
        int j, k;
        rows(s, sigma, twist, r, NULL, roll);
        angle_jacobian(s, sigma, D);
        memcpy(alt, sigma, sizeof(double) * (size_t)s->nsteer);
        for (j = 0; j < s->nsteer; j++)
            for (k = 0; k < s->nrow; k++)
                if (roll[k] < 0.0 && fabs(D[k * s->nsteer + j]) > 1e-6) {
                    alt[j] = sigma[j] + WS_PI;
                    break;
                }
        if (gauss_newton(s, twist, alt, &row) == WS_STEER_OK && count_backward(s, alt, twist) < back)
            memcpy(sigma, alt, sizeof(double) * (size_t)s->nsteer);
    }
    return set_wheel(s, -1, wheel, WS_STEER_OK);
}

int ws_steer_rate(const ws_steer *s, const double sigma[], const double twist[3],
                  const double twist_dot[3], double zeta[], int *wheel)
{
    double beta[WS_STEER_MAX], D[WS_STEER_MAX * WS_STEER_MAX], J[WS_STEER_MAX * WS_STEER_MAX];
    double rhs[WS_STEER_MAX];
    const int n = s ? s->nsteer : 0;
    int j, k, row, status;
    if (!s || !s->m || !sigma || !twist || !twist_dot || !zeta || !finite_n(sigma, n) ||
        !finite_n(twist, 3) || !finite_n(twist_dot, 3))
        return set_wheel(s, -1, wheel, WS_STEER_BAD_INPUT);
    row = wheel_at_icr(s, twist);
    if (row >= 0)
        return set_wheel(s, row, wheel, WS_STEER_ICR_AT_WHEEL);
    angles(s, sigma, beta);
    angle_jacobian(s, sigma, D);
    for (k = 0; k < s->nrow; k++) {
        double u[2];
        const double a = s->alpha[k] + beta[k], c = cos(a), sn = sin(a);
        centre_velocity(s, k, twist, u);
        for (j = 0; j < n; j++)
            J[k * n + j] = (-sn * u[0] + c * u[1]) * D[k * n + j];
        /* least_squares solves J d = -r: r is D twist_dot. */
        rhs[k] = c * twist_dot[0] + sn * twist_dot[1] + (s->x[k] * sn - s->y[k] * c) * twist_dot[2];
    }
    status = least_squares(s, J, rhs, 0.0, zeta);
    return set_wheel(s, -1, wheel, status);
}

int ws_steer_residual(const ws_steer *s, const double sigma[], const double twist[3], double res[])
{
    if (!s || !s->m || !sigma || !twist || !res || !finite_n(sigma, s->nsteer) || !finite_n(twist, 3))
        return WS_STEER_BAD_INPUT;
    rows(s, sigma, twist, res, NULL, NULL);
    return WS_STEER_OK;
}
