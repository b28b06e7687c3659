/* control_posture.c: posture-error feedback and computed torque (see control_posture.h). */
#include "control_posture.h"

#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>

#include "plan.h"

#define MAX_TAU 16

/* Default gains.
 * The kinematic loop gives edot = -k_p e per position component and the same
 * for the heading: k_p = k_theta = 10 /s, a 0.1 s time constant, as the
 * Kanayama law's k_x, far inside the plan's 4 s. The steering loop
 * k_sigma = 20 /s (50 ms) keeps the wheels on their reference direction
 * faster than the posture loop moves it. The computed torque's velocity
 * loop, k_v (default 50 /s, 20 ms), must be faster than both for the
 * backstepping to hold (timescale separation). */
void ws_posture_gains_default(ws_posture_gains *g, double kv)
{
    g->kp = 10.0;
    g->kth = 10.0;
    g->ksigma = 20.0;
    g->kv = kv;
}

int ws_posture_unreached(const ws_model *m, const double p[], const double q[])
{
    const int n = m->nnu, nt = m->ntau;
    double E[WS_POSTURE_MAX_NU * MAX_TAU], EEt[WS_POSTURE_MAX_NU * WS_POSTURE_MAX_NU];
    double eval[WS_POSTURE_MAX_NU], evec[WS_POSTURE_MAX_NU * WS_POSTURE_MAX_NU];
    int i, lo = 0, hi = 0, big = 0;
    if (n > WS_POSTURE_MAX_NU || nt > MAX_TAU)
        return -2;
    m->input_map(q, p, E);
    for (i = 0; i < n * nt; i++)
        if (!isfinite(E[i]))
            return -2;
    ws_dynamics_gram(n, nt, E, EEt);
    {
        /* E E^T's eigenvalues are the squared singular values of E; its
         * eigenvector of the least one is E's left null direction. */
        gsl_matrix_view A = gsl_matrix_view_array(EEt, (size_t)n, (size_t)n);
        gsl_vector_view L = gsl_vector_view_array(eval, (size_t)n);
        gsl_matrix_view V = gsl_matrix_view_array(evec, (size_t)n, (size_t)n);
        gsl_eigen_symmv_workspace *wp = gsl_eigen_symmv_alloc((size_t)n);
        if (!wp)
            return -2;
        gsl_eigen_symmv(&A.matrix, &L.vector, &V.matrix, wp);
        gsl_eigen_symmv_free(wp);
    }
    for (i = 1; i < n; i++) {
        if (eval[i] < eval[lo])
            lo = i;
        if (eval[i] > eval[hi])
            hi = i;
    }
    /* Rank lost when the least singular value is below 1e-6 of the largest
     * (1e-12 in the squares): E E^T's rounding leaves ~1e-16 of the largest. */
    if (eval[lo] > 1e-12 * eval[hi])
        return -1;
    for (i = 1; i < n; i++)
        if (fabs(evec[i * n + lo]) > fabs(evec[big * n + lo]))
            big = i;
    return big;
}

static int gain_ok(double k)
{
    return isfinite(k) && k >= 0.0;
}

int ws_posture_control_init(ws_posture_control *c, ws_control_kind kind, const ws_model *m,
                            const double p[], const ws_posture_plan *plan,
                            const ws_posture_gains *g)
{
    c->kind = kind;
    c->model = m;
    c->p = p;
    c->plan = plan;
    if (!m || !p || !plan || !g || (kind != WS_CONTROL_TRACK && kind != WS_CONTROL_FEEDFORWARD))
        return GSL_EINVAL;
    if (!ws_posture_plan_supports(m, NULL) || m->ntau > MAX_TAU || !m->inverse_dynamics)
        return GSL_EINVAL;
    if (!(gain_ok(g->kp) && gain_ok(g->kth) && gain_ok(g->ksigma) && gain_ok(g->kv)))
        return GSL_EINVAL;
    c->gains = *g;
    return 0;
}

/* The torque at (t, x); plant as in control.c's control_torque. */
static int posture_torque(const ws_posture_control *c, double t, const double x[], const ws_dynamics *plant,
                          double tau[])
{
    const ws_model *m = c->model;
    const int dm = m->nnu - m->nsteer;
    const double *q = x, *nu = x + m->nq, th = x[2];
    const double ct = cos(th), st = sin(th);
    const ws_posture_gains *g = &c->gains;
    double nu_c[WS_POSTURE_MAX_NU], a[WS_POSTURE_MAX_NU], tw[3];
    ws_posture_ref ref;
    int i, status;

    status = ws_posture_plan_eval(c->plan, t, &ref);
    if (status)
        return status;
    if (c->kind == WS_CONTROL_FEEDFORWARD) {
        for (i = 0; i < m->nnu; i++)
            nu_c[i] = ref.nu[i];
    } else {
        const double ex = ref.pose[0] - x[0], ey = ref.pose[1] - x[1];
        /* The commanded twist in the run's body frame. */
        tw[0] = ct * (ref.rate[0] + g->kp * ex) + st * (ref.rate[1] + g->kp * ey);
        tw[1] = -st * (ref.rate[0] + g->kp * ex) + ct * (ref.rate[1] + g->kp * ey);
        tw[2] = ref.rate[2] + g->kth * ws_wrap_angle(ref.pose[2] - th);
        /* With steering the wheels allow only some twists at the run's
         * steering; a t_c off them is projected (GSL_EDOM: eta_c is the
         * least-squares fit), and the steering loop turns the wheels. */
        status = ws_posture_eta(m, c->p, q, tw, nu_c);
        if (status && status != GSL_EDOM)
            return status;
        for (i = 0; i < m->nsteer; i++)
            nu_c[dm + i] = ref.nu[dm + i] +
                           g->ksigma * ws_wrap_angle(ref.sigma[i] - q[m->steer_q[i]]);
    }
    for (i = 0; i < m->nnu; i++) {
        a[i] = ref.nudot[i] + g->kv * (nu_c[i] - nu[i]);
        if (!isfinite(a[i]))
            return GSL_EBADFUNC;
    }
    /* tau = E^+ (H a + h): exact where E is square, the minimum-norm
     * solution where the robot is over-actuated; from the plant's H, h and
     * E when they are at these parameters, else the generated one. */
    if (ws_dynamics_at(plant, m, c->p)) {
        status = ws_dynamics_torque(m, plant, a, tau);
        if (status)
            return status;
    } else {
        m->inverse_dynamics(x, a, c->p, tau);
    }
    for (i = 0; i < m->ntau; i++)
        if (!isfinite(tau[i]))
            return GSL_EBADFUNC;
    return 0;
}

int ws_posture_control_torque(const ws_posture_control *c, double t, const double x[], double tau[])
{
    return posture_torque(c, t, x, NULL, tau);
}

/* The law's context: the controller, its plan, and the feedforward at the
 * plant's parameters for the reference state. */
typedef struct posture_law {
    ws_posture_control c, ff;
    ws_posture_plan plan;
} posture_law;

static int law_torque(void *ctx, double t, const double x[], const ws_dynamics *plant, double tau[])
{
    const posture_law *l = ctx;
    return posture_torque(&l->c, t, x, plant, tau);
}

static double law_next_break(void *ctx, double t)
{
    const posture_law *l = ctx;
    return t < l->plan.tf ? l->plan.tf : HUGE_VAL;
}

static int law_reference_state(const void *ctx, double t, double x_star[], double tau_star[])
{
    const ws_posture_control *c = &((const posture_law *)ctx)->ff;
    const ws_model *m = c->model;
    ws_posture_ref ref;
    int i, status = ws_posture_plan_eval(c->plan, t, &ref);
    if (status)
        return status;
    for (i = 0; i < 3; i++)
        x_star[i] = ref.pose[i];
    for (i = 0; i < m->nsteer; i++)
        x_star[m->steer_q[i]] = ref.sigma[i];
    for (i = 0; i < m->nnu; i++)
        x_star[m->nq + i] = ref.nu[i];
    return ws_posture_control_torque(c, t, x_star, tau_star);
}

static void law_pose(void *ctx, double t, double pose[3])
{
    ws_posture_plan_reference(&((posture_law *)ctx)->plan, t, pose);
}

int ws_posture_control_law(ws_torque_law *law, const ws_posture_control *c,
                           const ws_posture_plan *plan, const double p_plant[])
{
    static const ws_torque_law none = { 0 };
    posture_law *l = malloc(sizeof *l);
    *law = none;
    if (!l)
        return GSL_ENOMEM;
    l->plan = *plan;
    l->c = *c;
    l->c.plan = &l->plan;
    if (ws_posture_control_init(&l->ff, WS_CONTROL_FEEDFORWARD, c->model, p_plant, &l->plan,
                                &c->gains) == 0)
        law->reference_state = law_reference_state;
    law->ctx = l;
    law->torque = law_torque;
    law->next_break = law_next_break;
    law->reference_pose = law_pose;
    law->free = free;
    return 0;
}
