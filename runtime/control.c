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
        if (!p || !plan || !g || ws_plan_find_axes(m, p, &ax, NULL))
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
    const double *f = c->plan->ax.f, *fp = c->plan->ax.c;
    const double th = x[2];
    const double ct = cos(th), st = sin(th);
    /* World forward axis Rot(theta) f and its left normal J Rot(theta) f;
     * the errors are those of the flat point, origin + Rot(theta) c. */
    const double fw0 = ct * f[0] - st * f[1], fw1 = st * f[0] + ct * f[1];
    const double dx = ref->cx - (x[0] + (ct * fp[0] - st * fp[1]));
    const double dy = ref->cy - (x[1] + (st * fp[0] + ct * fp[1]));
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

/* E tau = y for E of 2 x n, n >= 2. With more inputs than velocities
 * (over-actuated) many tau give y: take the one of least Euclidean norm,
 * tau = E^T (E E^T)^-1 y, which spreads the effort over all inputs. */
static int solve_inputs(const double *E, int n, const double y[2], double tau[])
{
    double EEt[4] = { 0, 0, 0, 0 }, z[2];
    int i, status;
    if (n == 2)
        return solve2(E, y, tau);
    for (i = 0; i < n; i++) {
        EEt[0] += E[i] * E[i];
        EEt[1] += E[i] * E[n + i];
        EEt[3] += E[n + i] * E[n + i];
    }
    EEt[2] = EEt[1];
    status = solve2(EEt, y, z);
    if (status)
        return status;
    for (i = 0; i < n; i++)
        tau[i] = E[i] * z[0] + E[n + i] * z[1];
    return 0;
}

/* The most inputs the torque law handles: a fixed-size E on the stack. */
#define WS_CONTROL_MAX_TAU 16

int ws_control_torque(const ws_control *c, double t, const double x[], double tau[])
{
    const ws_model *m = c->model;
    double H[4], h[2], E[2 * WS_CONTROL_MAX_TAU], nu_c[2], uc[2], ud[2], a[2], y[2];
    const double *q = x, *nu = x + m->nq, *G;
    ws_ref ref;
    int i, status;

    if (c->kind == WS_CONTROL_NONE) {
        for (i = 0; i < m->ntau; i++)
            tau[i] = c->torque[i];
        return 0;
    }
    if (m->ntau > WS_CONTROL_MAX_TAU)
        return GSL_EINVAL;
    G = c->plan->ax.G;
    ws_plan_eval(c->plan, t, &ref);
    ws_control_kinematic(c, x, &ref, uc);
    /* The commanded and planned unicycle rates at the flat point, in the
     * model's nu: nu = G (v, omega). The velocity loop acts per nu. */
    for (i = 0; i < 2; i++) {
        nu_c[i] = G[2 * i] * uc[0] + G[2 * i + 1] * uc[1];
        ud[i] = G[2 * i] * ref.nudot[0] + G[2 * i + 1] * ref.nudot[1];
        a[i] = ud[i] + c->gains.kv[i] * (nu_c[i] - nu[i]);
    }
    if (m->inverse_dynamics && m->ntau == m->nnu) {
        /* The generated tau = E^-1 (H a + h), exact where E is square. */
        m->inverse_dynamics(x, a, c->p, tau);
        for (i = 0; i < m->ntau; i++)
            if (!isfinite(tau[i]))
                return GSL_EBADFUNC;
        return 0;
    }
    /* Otherwise (over-actuated, or a hand-written model without it):
     * assemble H, h and E here. */
    m->reduced_mass(q, c->p, H);
    m->reduced_bias(q, nu, c->p, h);
    m->input_map(q, c->p, E);
    for (i = 0; i < 4; i++)
        if (!isfinite(H[i]))
            return GSL_EBADFUNC;
    for (i = 0; i < 2 * m->ntau; i++)
        if (!isfinite(E[i]))
            return GSL_EBADFUNC;
    y[0] = H[0] * a[0] + H[1] * a[1] + h[0];
    y[1] = H[2] * a[0] + H[3] * a[1] + h[1];
    status = solve_inputs(E, m->ntau, y, tau);
    if (status)
        return status;
    for (i = 0; i < m->ntau; i++)
        if (!isfinite(tau[i]))
            return GSL_EBADFUNC;
    return 0;
}

int ws_control_torque_cb(void *ctx, double t, const double x[], double tau[])
{
    return ws_control_torque(ctx, t, x, tau);
}
