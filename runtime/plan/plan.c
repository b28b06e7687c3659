/* plan.c: the flat-output path (plan_path.h) with a quintic timing law (see plan.h). */
#include "plan.h"
#include "plan_path.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>

#define WS_PI 3.14159265358979323846

double ws_wrap_angle(double a)
{
    double w = fmod(a, 2.0 * WS_PI);   /* (-2pi, 2pi) */
    if (w > WS_PI)
        w -= 2.0 * WS_PI;
    else if (w <= -WS_PI)
        w += 2.0 * WS_PI;
    return w;
}

static int refuse(const char **why, const char *what)
{
    if (why)
        *why = what;
    return GSL_EINVAL;
}

/* Class (1,1): one velocity row, which must see the flat point's forward
 * motion (G[0] != 0) for f's sign and for nu_0 to measure the motion at
 * kappa = 0; and the steerable wheels, for ell. */
static int steered_axes(const ws_model *m, const double p[], ws_plan_axes *ax, const char **why)
{
    const double *row = m->nu_body;
    ws_steer st;
    int k;
    if (ws_steer_init(&st, m, p))
        return refuse(why, "the planner needs the steerable wheels' geometry and steering "
                           "angles, which this model descriptor lacks");
    if (row[0] * ax->f[0] + row[1] * ax->f[1] < 0.0) {
        ax->f[0] = -ax->f[0];
        ax->f[1] = -ax->f[1];
    }
    ax->G[0] = row[0] * ax->f[0] + row[1] * ax->f[1];
    ax->G[1] = row[0] * ax->c[1] - row[1] * ax->c[0] + row[2];
    ax->G[2] = ax->G[3] = 0.0;
    if (!(ax->G[0] > 1e-12 * (fabs(row[0]) + fabs(row[1]) + 1e-300)))
        return refuse(why, "the velocity row does not measure the flat point's forward motion, "
                           "so it cannot drive the car straight");
    ax->ell = 1e-3;
    for (k = 0; k < st.nrow; k++)
        ax->ell = fmax(ax->ell, hypot(st.x[k] - ax->c[0], st.y[k] - ax->c[1]));
    ax->steered = 1;
    return 0;
}

int ws_plan_find_axes(const ws_model *m, const double p[], ws_plan_axes *ax, const char **why)
{
    double *geo, n[2], w[2], along, det, best = 0.0;
    int i, k, fixed = -1;
    const int car = m->mobility_degree == 1 && m->steer_degree == 1;
    if (!(m->mobility_degree == 2 && m->steer_degree == 0 && m->nnu == 2) &&
        !(car && m->nnu == 2 && m->nsteer == 1))
        return refuse(why, "the planner plans only Campion's classes (2,0) and (1,1), robots "
                           "whose fixed wheels share one axle line");
    if (!m->nu_body)
        return refuse(why, "the planner needs constant velocity rows");
    if (m->ntau < m->nnu)
        return refuse(why, "the controller needs at least as many inputs as velocities");
    for (i = 0; i < m->nwheel && fixed < 0; i++)
        if (m->wheel_type[i] == WS_WHEEL_FIXED)
            fixed = i;
    if (fixed < 0 || !m->wheel_geometry || !p)
        return refuse(why, "the planner needs the fixed wheels' geometry, which this model "
                           "descriptor lacks");
    geo = malloc(sizeof(double) * (size_t)(WS_WHEEL_NGEO * m->nwheel));
    if (!geo)
        return refuse(why, "out of memory");
    m->wheel_geometry(p, geo);
    w[0] = geo[WS_WHEEL_NGEO * fixed + WS_WHEEL_X];
    w[1] = geo[WS_WHEEL_NGEO * fixed + WS_WHEEL_Y];
    n[0] = cos(geo[WS_WHEEL_NGEO * fixed + WS_WHEEL_ANGLE]);
    n[1] = sin(geo[WS_WHEEL_NGEO * fixed + WS_WHEEL_ANGLE]);
    free(geo);
    if (!(isfinite(w[0]) && isfinite(w[1]) && isfinite(n[0]) && isfinite(n[1])))
        return refuse(why, "the fixed wheel's position or angle is not finite");
    /* The axle line is w + t n; its point nearest the origin is w - (w.n) n.
     * (Classes (2,0) and (1,1) mean every fixed wheel lies on this one line.) */
    along = w[0] * n[0] + w[1] * n[1];
    ax->c[0] = w[0] - along * n[0];
    ax->c[1] = w[1] - along * n[1];
    ax->f[0] = -n[1];
    ax->f[1] = n[0];
    ax->steered = 0;
    ax->ell = 0.0;
    if (car)
        return steered_axes(m, p, ax, why);
    /* Forward is perpendicular to the axle, signed along the velocity row
     * with the largest translation along it. */
    for (k = 0; k < 2; k++) {
        const double *row = m->nu_body + 3 * k;
        const double dot = row[0] * ax->f[0] + row[1] * ax->f[1];
        if (fabs(dot) > fabs(best))
            best = dot;
    }
    if (best < 0.0) {
        ax->f[0] = -ax->f[0];
        ax->f[1] = -ax->f[1];
    }
    /* The origin's body twist for (v, omega) at c: v f + omega (c_y, -c_x)
     * in translation, omega in yaw; nu_k = row_k . twist. */
    for (k = 0; k < 2; k++) {
        const double *row = m->nu_body + 3 * k;
        ax->G[2 * k] = row[0] * ax->f[0] + row[1] * ax->f[1];
        ax->G[2 * k + 1] = row[0] * ax->c[1] - row[1] * ax->c[0] + row[2];
    }
    /* The generator checks that the velocity rows span the mobility, so G
     * is regular; a determinant lost in rounding means rows that do not. */
    det = ax->G[0] * ax->G[3] - ax->G[1] * ax->G[2];
    if (!(fabs(det) > 1e-12 * (fabs(ax->G[0] * ax->G[3]) + fabs(ax->G[1] * ax->G[2]))))
        return refuse(why, "the velocity rows do not span the unicycle motion of the flat point");
    return 0;
}

void ws_plan_unit_twist(const ws_plan_axes *ax, double kappa, double w[3], double dw[3])
{
    w[0] = ax->f[0] + kappa * ax->c[1];
    w[1] = ax->f[1] - kappa * ax->c[0];
    w[2] = kappa;
    dw[0] = ax->c[1];
    dw[1] = -ax->c[0];
    dw[2] = 1.0;
}

/* ---- the geometric path and its s-derivatives ------------------------- */

/* World forward axis Rot(theta) f. */
static void forward_world(const double f[2], double theta, double out[2])
{
    const double c = cos(theta), s = sin(theta);
    out[0] = c * f[0] - s * f[1];
    out[1] = s * f[0] + c * f[1];
}

/* Heading of the tangent, modulo 2 pi: the angle theta with f(theta) along p'. */
static double tangent_heading(const ws_plan *pl, double s)
{
    double dx[5], dy[5];
    ws_plan_path(pl, 0, s, dx);
    ws_plan_path(pl, 1, s, dy);
    return atan2(dy[1], dx[1]) - atan2(pl->ax.f[1], pl->ax.f[0]);
}

/* The flat point in the world for the origin's posture pose. */
static void flat_point(const ws_plan_axes *ax, const double pose[3], double out[2])
{
    const double c = cos(pose[2]), s = sin(pose[2]);
    out[0] = pose[0] + c * ax->c[0] - s * ax->c[1];
    out[1] = pose[1] + s * ax->c[0] + c * ax->c[1];
}

/* The path's geometric curvature kappa = p' x p'' / |p'|^3 and its first
 * two derivatives in s. */
static void curvature(const ws_plan *pl, double s, double k[3])
{
    double dx[5], dy[5];
    ws_plan_path(pl, 0, s, dx);
    ws_plan_path(pl, 1, s, dy);
    {
        const double sig2 = dx[1] * dx[1] + dy[1] * dy[1];
        const double s3 = 1.0 / (sig2 * sqrt(sig2)), s5 = s3 / sig2, s7 = s5 / sig2;
        const double cr = dx[1] * dy[2] - dy[1] * dx[2];      /* p' x p'' */
        const double cr1 = dx[1] * dy[3] - dy[1] * dx[3];     /* its s-derivative p' x p''' */
        const double cr2 = dx[2] * dy[3] - dy[2] * dx[3]      /* and the next, p'' x p''' */
                         + (dx[1] * dy[4] - dy[1] * dx[4]);   /* + p' x p'''' */
        const double dt = dx[1] * dx[2] + dy[1] * dy[2];      /* p' . p'', half |p'|^2's derivative */
        const double dt1 = dx[2] * dx[2] + dy[2] * dy[2] + dx[1] * dx[3] + dy[1] * dy[3];
        k[0] = cr * s3;
        k[1] = cr1 * s3 - 3.0 * cr * dt * s5;
        k[2] = cr2 * s3 - 6.0 * cr1 * dt * s5 - 3.0 * cr * dt1 * s5 + 15.0 * cr * dt * dt * s7;
    }
}

/* The cosine of the angle between the velocity row and w(kappa) in the
 * metric (v_x, v_y, ell omega) (see WS_PLAN_MIN_ROW_COS). */
static double row_cosine(const ws_plan_axes *ax, const double row[3], double kappa)
{
    double w[3], dw[3];
    ws_plan_unit_twist(ax, kappa, w, dw);
    return fabs(row[0] * w[0] + row[1] * w[1] + row[2] * w[2]) /
           (sqrt(row[0] * row[0] + row[1] * row[1] + row[2] * row[2] / (ax->ell * ax->ell)) *
            sqrt(w[0] * w[0] + w[1] * w[1] + ax->ell * ax->ell * w[2] * w[2]));
}

/* (1,1): the steering along the path on the heading grid, each solve
 * started from the previous one. The first continues, in curvature steps
 * of at most 0.05 / ell (steering steps of about 0.05 rad), from the
 * straight-ahead steering nearest the model's sigma = 0: the branch the
 * model file calls straight, whichever way its wheels' rolling axes point. */
static int plan_steering(ws_plan *pl, const ws_model *m, const double p[])
{
    double sigma = 0.0, k0[3];
    int i, j, n, wheel;
    if (ws_steer_init(&pl->steer, m, p)) {
        snprintf(pl->why, sizeof pl->why, "the model lacks the steerable wheels' geometry");
        return GSL_EINVAL;
    }
    curvature(pl, 0.0, k0);
    n = (int)ceil(fabs(k0[0]) * pl->ax.ell / 0.05);
    for (i = 0; i < n; i++) {
        double w[3], dw[3];
        ws_plan_unit_twist(&pl->ax, k0[0] * i / n, w, dw);
        if (ws_steer_solve(&pl->steer, w, WS_STEER_NEAREST, &sigma, &wheel))
            break;   /* the grid's first solve below reports it */
    }
    for (j = 0; j <= WS_PLAN_NHEAD; j++) {
        const double s = (double)j / WS_PLAN_NHEAD;
        double k[3], w[3], dw[3], cs;
        int status;
        curvature(pl, s, k);
        cs = row_cosine(&pl->ax, m->nu_body, k[0]);
        ws_plan_unit_twist(&pl->ax, k[0], w, dw);
        if (!(cs >= WS_PLAN_MIN_ROW_COS)) {
            double at = sigma;
            const int solved = ws_steer_solve(&pl->steer, w, WS_STEER_NEAREST, &at, NULL) == 0;
            snprintf(pl->why, sizeof pl->why, "at s = %.3f the path's curvature %.4g 1/m needs "
                     "%s = %.4g rad, where the velocity row '%s' is singular (cosine %.4f < %g)",
                     s, k[0], m->q_names[m->steer_q[0]], solved ? at : NAN, m->nu_names[0], cs,
                     WS_PLAN_MIN_ROW_COS);
            return GSL_ERANGE;
        }
        status = ws_steer_solve(&pl->steer, w, WS_STEER_NEAREST, &sigma, &wheel);
        if (status) {
            snprintf(pl->why, sizeof pl->why, "at s = %.3f (curvature %.4g 1/m), wheel %s: %s",
                     s, k[0], wheel >= 0 && m->wheel_names ? m->wheel_names[wheel] : "?",
                     ws_steer_status_text(status));
            return GSL_EDOM;
        }
        pl->sigma[j] = sigma;
    }
    return 0;
}

int ws_plan_init(ws_plan *pl, const ws_model *m, const double p[], const double from[3],
                 const double to[3], double tf, double k)
{
    return ws_plan_init_ends(pl, m, p, from, to, tf, k, 0);
}

int ws_plan_init_ends(ws_plan *pl, const ws_model *m, const double p[], const double from[3],
                      const double to[3], double tf, double k, int straight_ends)
{
    double fi[2], ff[2], ci[2], cf[2], prev;
    int i, j, status;

    pl->why[0] = '\0';
    pl->straight_ends = straight_ends;
    status = ws_plan_find_axes(m, p, &pl->ax, NULL);
    if (status)
        return status;
    if (!(isfinite(tf) && tf > 0.0 && isfinite(k) && k > 0.0))
        return GSL_EINVAL;
    for (i = 0; i < 3; i++)
        if (!isfinite(from[i]) || !isfinite(to[i]))
            return GSL_EINVAL;

    forward_world(pl->ax.f, from[2], fi);
    forward_world(pl->ax.f, to[2], ff);
    flat_point(&pl->ax, from, ci);
    flat_point(&pl->ax, to, cf);
    ws_plan_path_init(pl, ci, cf, fi, ff, k);
    pl->tf = tf;

    /* Unwrap the heading on a grid, starting from theta_i itself. Evaluation
     * then picks the branch nearest the grid value, which keeps theta_ref
     * continuous as long as it turns by far less than pi per cell; a larger
     * jump means the tangent (nearly) vanishes in that cell: a cusp. */
    pl->head[0] = from[2];
    prev = from[2];
    for (j = 1; j <= WS_PLAN_NHEAD; j++) {
        const double raw = tangent_heading(pl, (double)j / WS_PLAN_NHEAD);
        const double step = ws_wrap_angle(raw - prev);
        if (fabs(step) > WS_PI / 4.0)
            return GSL_ESING;
        prev += step;
        pl->head[j] = prev;
    }
    /* A tangent that vanishes exactly on a grid point has no heading. */
    for (j = 0; j <= WS_PLAN_NHEAD; j++) {
        double dx[5], dy[5];
        ws_plan_path(pl, 0, (double)j / WS_PLAN_NHEAD, dx);
        ws_plan_path(pl, 1, (double)j / WS_PLAN_NHEAD, dy);
        if (!(hypot(dx[1], dy[1]) > 1e-9 * k))
            return GSL_ESING;
    }
    return pl->ax.steered ? plan_steering(pl, m, p) : 0;
}

/* ---- evaluation ------------------------------------------------------- */

/* The origin's position from the flat point and the heading. */
static void origin_of(const ws_plan *pl, ws_ref *ref)
{
    const double c = cos(ref->theta), s = sin(ref->theta);
    ref->x = ref->cx - (c * pl->ax.c[0] - s * pl->ax.c[1]);
    ref->y = ref->cy - (s * pl->ax.c[0] + c * pl->ax.c[1]);
}

/* (1,1): sigma at curvature kappa from the start sigma0, and sigma_kappa. */
static int steer_at(const ws_plan *pl, double kappa, double sigma0, double *sigma, double *dsigma)
{
    double w[3], dw[3];
    int status;
    ws_plan_unit_twist(&pl->ax, kappa, w, dw);
    *sigma = sigma0;
    status = ws_steer_solve(&pl->steer, w, WS_STEER_NEAREST, sigma, NULL);
    return status ? status : ws_steer_rate(&pl->steer, sigma, w, dw, dsigma, NULL);
}

/* (1,1): the steering reference at path parameter s with rates sd, sdd. */
static void steer_ref(const ws_plan *pl, double s, double sd, double sdd, ws_ref *ref)
{
    double k[3], sg, sk, sp, skp, sm, skm, h;
    int j = (int)(s * WS_PLAN_NHEAD + 0.5);
    j = j < 0 ? 0 : j > WS_PLAN_NHEAD ? WS_PLAN_NHEAD : j;
    curvature(pl, s, k);
    ref->kappa = k[0];
    ref->sigma = pl->sigma[j];
    ref->zeta = ref->zetadot = 0.0;
    h = WS_PLAN_DKAPPA / pl->ax.ell;
    ref->steer_status = steer_at(pl, k[0], pl->sigma[j], &sg, &sk);
    if (!ref->steer_status)
        ref->steer_status = steer_at(pl, k[0] + h, sg, &sp, &skp);
    if (!ref->steer_status)
        ref->steer_status = steer_at(pl, k[0] - h, sg, &sm, &skm);
    if (ref->steer_status)
        return;
    ref->sigma = sg;
    ref->zeta = sk * k[1] * sd;
    ref->zetadot = (skp - skm) / (2.0 * h) * (k[1] * sd) * (k[1] * sd)
                 + sk * (k[2] * sd * sd + k[1] * sdd);
}

void ws_plan_eval(const ws_plan *pl, double t, ws_ref *ref)
{
    double u, s, sd, sdd, dx[5], dy[5], sig2, sig, cr, dt, cr3, th1, th2, raw;
    int j;

    if (t >= pl->tf) {
        ref->cx = pl->p_f[0];
        ref->cy = pl->p_f[1];
        ref->theta = pl->head[WS_PLAN_NHEAD];
        ref->nu[0] = ref->nu[1] = 0.0;
        ref->nudot[0] = ref->nudot[1] = 0.0;
        origin_of(pl, ref);
        ref->kappa = ref->sigma = ref->zeta = ref->zetadot = 0.0;
        ref->steer_status = 0;
        if (pl->ax.steered)
            steer_ref(pl, 1.0, 0.0, 0.0, ref);
        return;
    }
    u = t > 0.0 ? t / pl->tf : 0.0;
    s = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
    sd = u * u * (30.0 + u * (-60.0 + 30.0 * u)) / pl->tf;
    sdd = u * (60.0 + u * (-180.0 + 120.0 * u)) / (pl->tf * pl->tf);

    ws_plan_path(pl, 0, s, dx);
    ws_plan_path(pl, 1, s, dy);
    sig2 = dx[1] * dx[1] + dy[1] * dy[1];
    sig = sqrt(sig2);
    cr = dx[1] * dy[2] - dy[1] * dx[2];     /* p' x p'' */
    dt = dx[1] * dx[2] + dy[1] * dy[2];     /* p' . p'' */
    cr3 = dx[1] * dy[3] - dy[1] * dx[3];    /* p' x p''' */
    th1 = cr / sig2;                        /* dtheta/ds */
    th2 = cr3 / sig2 - 2.0 * cr * dt / (sig2 * sig2);

    j = (int)(s * WS_PLAN_NHEAD + 0.5);
    if (j < 0)
        j = 0;
    if (j > WS_PLAN_NHEAD)
        j = WS_PLAN_NHEAD;
    raw = tangent_heading(pl, s);

    ref->cx = dx[0];
    ref->cy = dy[0];
    ref->theta = pl->head[j] + ws_wrap_angle(raw - pl->head[j]);
    origin_of(pl, ref);
    ref->nu[0] = sig * sd;
    ref->nu[1] = th1 * sd;
    ref->nudot[0] = dt / sig * sd * sd + sig * sdd;
    ref->nudot[1] = th2 * sd * sd + th1 * sdd;
    ref->kappa = ref->sigma = ref->zeta = ref->zetadot = 0.0;
    ref->steer_status = 0;
    if (pl->ax.steered)
        steer_ref(pl, s, sd, sdd, ref);
}

void ws_plan_model_nu(const ws_plan *pl, const ws_ref *ref, double nu[], double nudot[])
{
    const double *G = pl->ax.G;
    int i;
    if (pl->ax.steered) {
        nu[0] = G[0] * ref->nu[0] + G[1] * ref->nu[1];
        nudot[0] = G[0] * ref->nudot[0] + G[1] * ref->nudot[1];
        nu[1] = ref->zeta;
        nudot[1] = ref->zetadot;
        return;
    }
    for (i = 0; i < 2; i++) {
        nu[i] = G[2 * i] * ref->nu[0] + G[2 * i + 1] * ref->nu[1];
        nudot[i] = G[2 * i] * ref->nudot[0] + G[2 * i + 1] * ref->nudot[1];
    }
}

void ws_plan_model_steer(const ws_plan *pl, const ws_model *m, const ws_ref *ref, double q[])
{
    if (pl->ax.steered)
        q[m->steer_q[0]] = ref->sigma;
}

void ws_plan_reference(void *ctx, double t, double pose[3])
{
    ws_ref ref;
    ws_plan_eval(ctx, t, &ref);
    pose[0] = ref.x;
    pose[1] = ref.y;
    pose[2] = ref.theta;
}
