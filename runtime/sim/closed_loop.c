/* closed_loop.c: the ODE a run integrates: the plant under the torque law,
 * its inputs clipped at their limits, and the input work alongside (see
 * sim.h and sim_state.h). */
#include "sim_state.h"

#include <math.h>
#include <gsl/gsl_errno.h>

#include "definite.h"

const char sim_h_singular[] = "the reduced mass matrix H is not finite or is numerically singular";

const char *sim_control_failure(int status)
{
    return status == GSL_ESING ? "the torque law met a singular matrix (the input map E)"
                               : "the torque law gave a value that is not finite";
}

int sim_applied_torque(sim *s, double t, const double y[], const ws_dynamics *plant, double tau[],
                       int *saturated)
{
    const ws_model *m = s->m;
    int i, status;

    if (s->held) {
        for (i = 0; i < m->ntau; i++)
            tau[i] = s->tau_held[i];
    } else {
        status = s->cfg->torque(s->cfg->torque_ctx, t, y, plant, tau);
        if (status) {
            s->what = sim_control_failure(status);
            return GSL_EBADFUNC;
        }
    }
    for (i = 0; i < m->ntau; i++) {
        const double lim = s->cfg->torque_limit ? s->cfg->torque_limit[i] : HUGE_VAL;
        const int clipped = fabs(tau[i]) > lim;
        if (saturated)
            saturated[i] = clipped;
        if (clipped)
            tau[i] = tau[i] > 0.0 ? lim : -lim;
    }
    return GSL_SUCCESS;
}

/* Checked at the start and, for a model without a dynamics function, once
 * per accepted step and to name the cause when the rhs is not finite (with
 * one, every evaluation factors H anyway). */
int sim_h_definite(sim *s, const double y[])
{
    s->m->reduced_mass(y, s->cfg->p_plant, s->H);
    return ws_definite_fails(s->H, s->m->nnu) < 0;
}

/* With the model's dynamics function, H, h, E and qdot are evaluated once,
 * for the torque law and for nudot = H^-1 (E tau - h); else the torque law
 * and rhs evaluate their own. */
int sim_eval(sim *s, double t, const double y[], double dydt[], double tau[])
{
    const ws_model *m = s->m;
    const double *p = s->cfg->p_plant;
    int i, status;

    if (s->dyn) {
        /* qdot = S nu is dydt's first nq entries: written there, not copied. */
        ws_dynamics plant = { p, s->dH, s->dh, s->dE, dydt, NULL };
        m->dynamics(y, p, s->dH, s->dh, s->dE, dydt);
        if (s->cacheable)
            plant.cache = ws_dynamics_cache_at(&s->cache, m, p, s->dH, s->dE);
        status = sim_applied_torque(s, t, y, &plant, tau, s->saturated);
        if (status)
            return status;
        if (ws_dynamics_nudot(m, &plant, tau, dydt + m->nq)) {
            s->what = sim_h_singular;
            return GSL_EBADFUNC;
        }
    } else {
        status = sim_applied_torque(s, t, y, NULL, tau, s->saturated);
        if (status)
            return status;
        m->rhs(y, tau, p, dydt);
    }
    dydt[s->nx] = sim_joint_power(s, dydt, tau);
    for (i = 0; i <= s->nx; i++)
        if (!isfinite(dydt[i])) {
            s->what = s->dyn || sim_h_definite(s, y) ? "the state derivative is not finite" : sim_h_singular;
            return GSL_EBADFUNC;
        }
    return GSL_SUCCESS;
}

double sim_joint_power(sim *s, const double qdot[], const double tau[])
{
    const ws_model *m = s->m;
    double w = 0.0;
    int i;
    if (!m->joint_forces) {
        for (i = 0; i < m->ntau; i++)
            w += tau[i] * qdot[m->driven_q[i]];
        return w;
    }
    m->joint_forces(qdot, tau, s->cfg->p_plant, s->Q);
    for (i = 0; i < m->nq; i++)
        w += qdot[i] * s->Q[i];
    return w;
}

int sim_rhs(double t, const double y[], double dydt[], void *params)
{
    sim *s = params;
    s->nevals++;
    return sim_eval(s, t, y, dydt, s->tau);
}
