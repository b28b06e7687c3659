/* control.c: Kanayama tracking backstepped into computed torque (see control.h). */
#include "control.h"

#include <math.h>
#include <gsl/gsl_errno.h>

/* Default gains.
 * Linearised about the reference, Kanayama's law gives for the lateral and
 * heading errors  e'' + v_r k_th e' + v_r^2 k_y e = 0: critically damped
 * when k_th = 2 sqrt(k_y). k_y = 64 /m^2 (k_th = 16 /m) sets the natural
 * frequency v_r sqrt(k_y) to 8 rad/s at v_r = 1 m/s (the paper run peaks
 * at 1.24 m/s), and k_x = 10 /s gives the longitudinal error a 0.1 s time
 * constant: both far inside the plan's 4 s. The velocity loop of the
 * computed torque must be faster than that pose loop for the backstepping
 * to hold (timescale separation): k_v = 50 /s, a 20 ms time constant,
 * which a 500 Hz zero-order hold still samples 10 times. With these the
 * +20 % mass mismatch ends 0.2 mm and 7 mrad from the goal. */
void ws_gains_default(ws_gains *g)
{
    g->kx = 10.0;
    g->ky = 64.0;
    g->kth = 16.0;
    g->kv[0] = 50.0;
    g->kv[1] = 50.0;
}

int ws_control_rate_ok(const ws_gains *g, double rate)
{
    return g->kv[0] < 2.0 * rate && g->kv[1] < 2.0 * rate;
}

static int gain_ok(double k)
{
    return isfinite(k) && k >= 0.0;
}

int ws_control_init(ws_control *c, ws_control_kind kind, const ws_model *m,
                    const double p[], const ws_plan *plan, const ws_gains *g,
                    const double torque[])
{
    ws_plan_axes ax;
    c->kind = kind;
    c->model = m;
    c->p = p;
    c->plan = plan;
    c->torque = torque;
    if (!m)
        return GSL_EINVAL;
    switch (kind) {
    case WS_CONTROL_NONE:
        return torque ? 0 : GSL_EINVAL;
    case WS_CONTROL_TRACK:
    case WS_CONTROL_FEEDFORWARD:
        if (!p || !plan || !g || ws_plan_find_axes(m, NULL, &ax, NULL))
            return GSL_EINVAL;
        if (!(gain_ok(g->kx) && gain_ok(g->ky) && gain_ok(g->kth) &&
              gain_ok(g->kv[0]) && gain_ok(g->kv[1])))
            return GSL_EINVAL;
        c->gains = *g;
        return 0;
    }
    return GSL_EINVAL;
}

void ws_control_kinematic(const ws_control *c, const double x[],
                          const ws_ref *ref, double nu_c[2])
{
    const double *f = c->plan->ax.f;
    const double th = x[2];
    const double ct = cos(th), st = sin(th);
    /* World forward axis Rot(theta) f and its left normal J Rot(theta) f. */
    const double fw0 = ct * f[0] - st * f[1], fw1 = st * f[0] + ct * f[1];
    const double dx = ref->x - x[0], dy = ref->y - x[1];
    const double ex = fw0 * dx + fw1 * dy;
    const double ey = -fw1 * dx + fw0 * dy;
    const double eth = ws_wrap_angle(ref->theta - th);
    const ws_gains *g = &c->gains;

    if (c->kind == WS_CONTROL_FEEDFORWARD) {
        nu_c[0] = ref->nu[0];
        nu_c[1] = ref->nu[1];
        return;
    }
    nu_c[0] = ref->nu[0] * cos(eth) + g->kx * ex;
    nu_c[1] = ref->nu[1] + ref->nu[0] * (g->ky * ey + g->kth * sin(eth));
}

/* Solve the 2 x 2 system E tau = y. Singular when the determinant is lost
 * in rounding: below 1e-12 of its terms' size, more than 12 of the 16
 * digits of tau would be noise. */
static int solve2(const double E[4], const double y[2], double tau[2])
{
    const double det = E[0] * E[3] - E[1] * E[2];
    const double size = fabs(E[0] * E[3]) + fabs(E[1] * E[2]);
    if (!(fabs(det) > 1e-12 * size))
        return GSL_ESING;
    tau[0] = (E[3] * y[0] - E[1] * y[1]) / det;
    tau[1] = (E[0] * y[1] - E[2] * y[0]) / det;
    return 0;
}

int ws_control_torque(const ws_control *c, double t, const double x[], double tau[])
{
    const ws_model *m = c->model;
    double H[4], h[2], E[4], nu_c[2], a[2], y[2];
    const double *q = x, *nu = x + m->nq;
    const int iv = c->plan ? c->plan->ax.iv : 0, iw = c->plan ? c->plan->ax.iw : 1;
    ws_ref ref;
    int i, status;

    if (c->kind == WS_CONTROL_NONE) {
        for (i = 0; i < m->ntau; i++)
            tau[i] = c->torque[i];
        return 0;
    }
    ws_plan_eval(c->plan, t, &ref);
    ws_control_kinematic(c, x, &ref, nu_c);
    m->reduced_mass(q, c->p, H);
    m->reduced_bias(q, nu, c->p, h);
    m->input_map(q, c->p, E);
    for (i = 0; i < 4; i++)
        if (!isfinite(H[i]) || !isfinite(E[i]))
            return GSL_EBADFUNC;
    /* a = nudot_c in the model's nu order; nu_c and the gains are the
     * planner's (v, omega). */
    a[iv] = ref.nudot[0] + c->gains.kv[0] * (nu_c[0] - nu[iv]);
    a[iw] = ref.nudot[1] + c->gains.kv[1] * (nu_c[1] - nu[iw]);
    y[0] = H[0] * a[0] + H[1] * a[1] + h[0];
    y[1] = H[2] * a[0] + H[3] * a[1] + h[1];
    status = solve2(E, y, tau);
    if (status)
        return status;
    if (!isfinite(tau[0]) || !isfinite(tau[1]))
        return GSL_EBADFUNC;
    return 0;
}
