/* control.c: Kanayama tracking backstepped into computed torque (see control.h). */
#include "control.h"

#include <math.h>
#include <stdlib.h>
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
 * +20 % mass mismatch ends 0.2 mm and 7 mrad from the goal.
 * The steering loop of class (1,1) cascades k_sigma into the velocity
 * loop: the steering error obeys e'' + k_v e' + k_v k_sigma e = 0, which
 * k_sigma = k_v / 4 = 12.5 /s damps critically, both poles at 25 rad/s,
 * three times the pose loop's 8 rad/s. */
void ws_gains_default(ws_gains *g)
{
    g->kx = 10.0;
    g->ky = 64.0;
    g->kth = 16.0;
    g->kv[0] = 50.0;
    g->kv[1] = 50.0;
    g->ksigma = 12.5;
}



static int gain_ok(double k)
{
    return isfinite(k) && k >= 0.0;
}

int ws_control_passive_steering(const ws_model *m)
{
    int j, i;
    for (j = 0; j < m->nsteer; j++) {
        for (i = 0; i < m->ntau && m->driven_q[i] != m->steer_q[j]; i++)
            ;
        if (i == m->ntau)
            return j;
    }
    return -1;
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
              gain_ok(g->kv[0]) && gain_ok(g->kv[1]) && gain_ok(g->ksigma)))
            return GSL_EINVAL;
        if (ax.steered && ws_control_passive_steering(m) >= 0)
            return GSL_EINVAL;
        c->gains = *g;
        return 0;
    }
    return GSL_EINVAL;
}

/* The pose error of the flat point in the robot frame: e_x along the world
 * forward axis Rot(theta) f, e_y along its left normal; e_th the heading's. */
static void pose_errors(const ws_control *c, const double x[], const ws_ref *ref, double e[3])
{
    const double *f = c->plan->ax.f, *fp = c->plan->ax.c;
    const double th = x[2];
    const double ct = cos(th), st = sin(th);
    /* The flat point is origin + Rot(theta) c. */
    const double fw0 = ct * f[0] - st * f[1], fw1 = st * f[0] + ct * f[1];
    const double dx = ref->cx - (x[0] + (ct * fp[0] - st * fp[1]));
    const double dy = ref->cy - (x[1] + (st * fp[0] + ct * fp[1]));
    e[0] = fw0 * dx + fw1 * dy;
    e[1] = -fw1 * dx + fw0 * dy;
    e[2] = ws_wrap_angle(ref->theta - th);
}

void ws_control_kinematic(const ws_control *c, const double x[],
                          const ws_ref *ref, double nu_c[2])
{
    const ws_gains *g = &c->gains;
    double e[3];

    if (c->kind == WS_CONTROL_FEEDFORWARD) {
        nu_c[0] = ref->nu[0];
        nu_c[1] = ref->nu[1];
        return;
    }
    pose_errors(c, x, ref, e);
    nu_c[0] = ref->nu[0] * cos(e[2]) + g->kx * e[0];
    nu_c[1] = ref->nu[1] + ref->nu[0] * (g->ky * e[1] + g->kth * sin(e[2]));
}

/* Class (1,1): the commanded nu_c = [nu_0; zeta] and the planned nudot
 * (see control.h). The curvature command divides Kanayama's yaw feedback
 * by v_r rather than v_c, so it stays finite at rest, and the car's yaw
 * rate v_c kappa_c agrees with Kanayama's omega_c to first order in the
 * errors. sigma_c is solved from the present steering (continuity). */
static int steered_command(const ws_control *c, const double x[], const ws_ref *ref,
                           double nu_c[2], double ud[2])
{
    const ws_plan *pl = c->plan;
    const ws_model *m = c->model;
    const double sigma = x[m->steer_q[0]];
    double kappa_c, sigma_c, w[3], dw[3], nu_r[2], e[3];
    int status;
    if (ref->steer_status)
        return GSL_ESING;
    ws_plan_model_nu(pl, ref, nu_r, ud);
    if (c->kind == WS_CONTROL_FEEDFORWARD) {
        nu_c[0] = nu_r[0];
        nu_c[1] = nu_r[1];
        return 0;
    }
    pose_errors(c, x, ref, e);
    kappa_c = ref->kappa + c->gains.ky * e[1] + c->gains.kth * sin(e[2]);
    nu_c[0] = (ref->nu[0] * cos(e[2]) + c->gains.kx * e[0]) * (pl->ax.G[0] + pl->ax.G[1] * kappa_c);
    ws_plan_unit_twist(&pl->ax, kappa_c, w, dw);
    sigma_c = sigma;
    status = ws_steer_solve(&pl->steer, w, WS_STEER_NEAREST, &sigma_c, NULL);
    if (status)
        return GSL_ESING;
    nu_c[1] = ref->zeta + c->gains.ksigma * (sigma_c - sigma);
    return 0;
}

/* The torque at (t, x); plant, when not NULL, is the plant's dynamics at x,
 * used when it was evaluated at this law's parameters. */
static int control_torque(const ws_control *c, double t, const double x[], const ws_dynamics *plant,
                          double tau[])
{
    const ws_model *m = c->model;
    double H[4], h[2], E[2 * WS_DYN_MAX_TAU], nu_c[2], uc[2], ud[2], a[2];
    const double *q = x, *nu = x + m->nq, *G;
    ws_ref ref;
    int i, status;

    if (c->kind == WS_CONTROL_NONE) {
        for (i = 0; i < m->ntau; i++)
            tau[i] = c->torque[i];
        return 0;
    }
    if (m->ntau > WS_DYN_MAX_TAU)
        return GSL_EINVAL;
    G = c->plan->ax.G;
    ws_plan_eval(c->plan, t, &ref);
    ws_control_kinematic(c, x, &ref, uc);
    if (c->plan->ax.steered) {
        status = steered_command(c, x, &ref, nu_c, ud);
        if (status)
            return status;
    } else {
        /* The commanded and planned unicycle rates at the flat point, in
         * the model's nu: nu = G (v, omega). */
        for (i = 0; i < 2; i++) {
            nu_c[i] = G[2 * i] * uc[0] + G[2 * i + 1] * uc[1];
            ud[i] = G[2 * i] * ref.nudot[0] + G[2 * i + 1] * ref.nudot[1];
        }
    }
    /* The velocity loop acts per nu. */
    for (i = 0; i < 2; i++)
        a[i] = ud[i] + c->gains.kv[i] * (nu_c[i] - nu[i]);
    if (ws_dynamics_at(plant, m, c->p)) {
        /* The plant's H, h and E at x serve here too: E^+ (H a + h). */
        status = ws_dynamics_torque(m, plant, a, tau);
    } else if (m->inverse_dynamics && m->ntau == m->nnu) {
        /* The generated tau = E^-1 (H a + h), exact where E is square. */
        m->inverse_dynamics(x, a, c->p, tau);
        status = 0;
    } else {
        /* Over-actuated, or a hand-written model without inverse_dynamics:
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
        status = ws_computed_torque(2, m->ntau, H, h, E, a, tau);
    }
    if (status)
        return status;
    for (i = 0; i < m->ntau; i++)
        if (!isfinite(tau[i]))
            return GSL_EBADFUNC;
    return 0;
}

int ws_control_torque(const ws_control *c, double t, const double x[], double tau[])
{
    return control_torque(c, t, x, NULL, tau);
}

/* The law's context: the controller, its plan, and the feedforward at the
 * plant's parameters for the reference state. */
typedef struct flat_law {
    ws_control c, ff;
    ws_plan plan;
} flat_law;

static int law_torque(void *ctx, double t, const double x[], const ws_dynamics *plant, double tau[])
{
    const flat_law *l = ctx;
    return control_torque(&l->c, t, x, plant, tau);
}

static double law_next_break(void *ctx, double t)
{
    const ws_control *c = &((const flat_law *)ctx)->c;
    return c->kind != WS_CONTROL_NONE && c->plan && t < c->plan->tf ? c->plan->tf : HUGE_VAL;
}

static int law_reference_state(const void *ctx, double t, double x_star[], double tau_star[])
{
    const ws_control *c = &((const flat_law *)ctx)->ff;
    ws_ref ref;
    double nudot[2];   /* the flat plans' nu: (v, omega) for (2,0), [v; zeta] for (1,1) */
    ws_plan_eval(c->plan, t, &ref);
    x_star[0] = ref.x;
    x_star[1] = ref.y;
    x_star[2] = ref.theta;
    ws_plan_model_steer(c->plan, c->model, &ref, x_star);
    ws_plan_model_nu(c->plan, &ref, x_star + c->model->nq, nudot);
    return ws_control_torque(c, t, x_star, tau_star);
}

static void law_pose(void *ctx, double t, double pose[3])
{
    ws_plan_reference(&((flat_law *)ctx)->plan, t, pose);
}

int ws_control_law(ws_torque_law *law, const ws_control *c, const ws_plan *plan,
                   const double p_plant[], const ws_gains *g)
{
    static const ws_torque_law none = { 0 };
    flat_law *l = malloc(sizeof *l);
    *law = none;
    if (!l)
        return GSL_ENOMEM;
    l->c = *c;
    l->c.plan = NULL;
    if (plan) {
        l->plan = *plan;
        l->c.plan = &l->plan;
        law->reference_pose = law_pose;
        if (ws_control_init(&l->ff, WS_CONTROL_FEEDFORWARD, c->model, p_plant, &l->plan, g, NULL) == 0)
            law->reference_state = law_reference_state;
    }
    law->ctx = l;
    law->torque = law_torque;
    law->next_break = law_next_break;
    law->free = free;
    return 0;
}
