/* plan.c: the flat-output cubic path with a quintic timing law (see plan.h). */
#include "plan.h"

#include <math.h>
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

int ws_plan_find_axes(const ws_model *m, const double p[], ws_plan_axes *ax, const char **why)
{
    int k;
    if (m->nnu != 2 || m->ntau != 2)
        return refuse(why, "the planner needs exactly two velocities and two inputs");
    if (!m->nu_body)
        return refuse(why, "the planner needs constant velocity rows");
    ax->iv = ax->iw = -1;
    for (k = 0; k < 2; k++) {
        const double *row = m->nu_body + 3 * k;
        /* Exact comparisons: these are model-file constants, not computed
         * values, and a forward axis off unit length by rounding is still
         * accepted. */
        if (row[0] == 0.0 && row[1] == 0.0 && row[2] == 1.0)
            ax->iw = k;
        else if (row[2] == 0.0 && fabs(hypot(row[0], row[1]) - 1.0) <= 1e-12)
            ax->iv = k;
    }
    if (ax->iv < 0 || ax->iw < 0 || ax->iv == ax->iw)
        return refuse(why, "the planner needs one velocity along a unit body translation, "
                           "body = [f_x, f_y, 0], and one yaw rate, body = [0, 0, 1]");
    ax->f[0] = m->nu_body[3 * ax->iv];
    ax->f[1] = m->nu_body[3 * ax->iv + 1];
    if (p) {
        /* Turning in place (nu = e_iw) at q = 0: the origin's velocity is
         * rows x and y of S. Entries of S are sums of a few products of
         * model quantities, exact to a few ulps of their size, which the
         * yaw column's other entries (wheel rates) give. */
        double *S = malloc(sizeof(double) * (size_t)(2 * m->nq)), *q = calloc((size_t)m->nq, sizeof(double));
        double scale = 0.0;
        int i, moves;
        if (!S || !q) {
            free(S);
            free(q);
            return refuse(why, "out of memory");
        }
        m->null_space(q, p, S);
        for (i = 0; i < m->nq; i++)
            scale = fmax(scale, fabs(S[2 * i + ax->iw]));
        moves = !(fabs(S[ax->iw]) <= 1e-12 * scale && fabs(S[2 + ax->iw]) <= 1e-12 * scale);
        free(S);
        free(q);
        if (moves)
            return refuse(why, "the planner plans the body origin as a unicycle point, and this "
                               "model's origin moves sideways when it turns: put the origin on "
                               "the fixed wheels' axle line");
    }
    return 0;
}

/* ---- the geometric path and its s-derivatives ------------------------- */

/* World forward axis Rot(theta) f. */
static void forward_world(const double f[2], double theta, double out[2])
{
    const double c = cos(theta), s = sin(theta);
    out[0] = c * f[0] - s * f[1];
    out[1] = s * f[0] + c * f[1];
}

/* p(s) and its first three derivatives with respect to s, one axis. */
static void cubic(const ws_plan *pl, int i, double s, double d[4])
{
    const double pf = pl->p_f[i], pi = pl->p_i[i], a = pl->a[i], b = pl->b[i];
    const double s1 = s - 1.0;
    d[0] = s * s * s * pf - s1 * s1 * s1 * pi + a * s * s * s1 + b * s * s1 * s1;
    d[1] = 3.0 * s * s * pf - 3.0 * s1 * s1 * pi + a * (3.0 * s * s - 2.0 * s)
         + b * (3.0 * s * s - 4.0 * s + 1.0);
    d[2] = 6.0 * s * pf - 6.0 * s1 * pi + a * (6.0 * s - 2.0) + b * (6.0 * s - 4.0);
    d[3] = 6.0 * (pf - pi + a + b);
}

/* Heading of the tangent, modulo 2 pi: the angle theta with f(theta) along p'. */
static double tangent_heading(const ws_plan *pl, double s)
{
    double dx[4], dy[4];
    cubic(pl, 0, s, dx);
    cubic(pl, 1, s, dy);
    return atan2(dy[1], dx[1]) - atan2(pl->ax.f[1], pl->ax.f[0]);
}

int ws_plan_init(ws_plan *pl, const ws_model *m, const double from[3],
                 const double to[3], double tf, double k)
{
    double fi[2], ff[2], prev;
    int i, j, status;

    status = ws_plan_find_axes(m, NULL, &pl->ax, NULL);
    if (status)
        return status;
    if (!(isfinite(tf) && tf > 0.0 && isfinite(k) && k > 0.0))
        return GSL_EINVAL;
    for (i = 0; i < 3; i++)
        if (!isfinite(from[i]) || !isfinite(to[i]))
            return GSL_EINVAL;

    forward_world(pl->ax.f, from[2], fi);
    forward_world(pl->ax.f, to[2], ff);
    for (i = 0; i < 2; i++) {
        pl->p_i[i] = from[i];
        pl->p_f[i] = to[i];
        pl->a[i] = k * ff[i] - 3.0 * to[i];
        pl->b[i] = k * fi[i] + 3.0 * from[i];
    }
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
        double dx[4], dy[4];
        cubic(pl, 0, (double)j / WS_PLAN_NHEAD, dx);
        cubic(pl, 1, (double)j / WS_PLAN_NHEAD, dy);
        if (!(hypot(dx[1], dy[1]) > 1e-9 * k))
            return GSL_ESING;
    }
    return 0;
}

/* ---- evaluation ------------------------------------------------------- */

void ws_plan_eval(const ws_plan *pl, double t, ws_ref *ref)
{
    double u, s, sd, sdd, dx[4], dy[4], sig2, sig, cr, dt, cr3, th1, th2, raw;
    int j;

    if (t >= pl->tf) {
        ref->x = pl->p_f[0];
        ref->y = pl->p_f[1];
        ref->theta = pl->head[WS_PLAN_NHEAD];
        ref->nu[0] = ref->nu[1] = 0.0;
        ref->nudot[0] = ref->nudot[1] = 0.0;
        return;
    }
    u = t > 0.0 ? t / pl->tf : 0.0;
    s = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
    sd = u * u * (30.0 + u * (-60.0 + 30.0 * u)) / pl->tf;
    sdd = u * (60.0 + u * (-180.0 + 120.0 * u)) / (pl->tf * pl->tf);

    cubic(pl, 0, s, dx);
    cubic(pl, 1, s, dy);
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

    ref->x = dx[0];
    ref->y = dy[0];
    ref->theta = pl->head[j] + ws_wrap_angle(raw - pl->head[j]);
    ref->nu[0] = sig * sd;
    ref->nu[1] = th1 * sd;
    ref->nudot[0] = dt / sig * sd * sd + sig * sdd;
    ref->nudot[1] = th2 * sd * sd + th1 * sdd;
}
