/* sim.c: the integration loop: events, zero-order hold, output rows (see sim.h). */
#include "sim.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>

#include "definite.h"

const gsl_odeiv2_step_type *ws_sim_stepper(const char *name)
{
    static const struct { const char *name; const gsl_odeiv2_step_type *const *type; } table[] = {
        { "rk8pd", &gsl_odeiv2_step_rk8pd },
        { "rkf45", &gsl_odeiv2_step_rkf45 },
        { "rkck", &gsl_odeiv2_step_rkck },
        { "rk4", &gsl_odeiv2_step_rk4 },
        { "msadams", &gsl_odeiv2_step_msadams },
    };
    size_t i;
    for (i = 0; i < sizeof table / sizeof table[0]; i++)
        if (strcmp(name, table[i].name) == 0)
            return *table[i].type;
    return NULL;
}

/* ---- the right-hand side ---------------------------------------------- */

typedef struct sim {
    const ws_sim_config *cfg;
    const ws_model *m;
    int nx;              /* nq + nnu; the ODE has nx + 1 components (work last) */
    int held;            /* zero-order hold: tau_held applies between samples */
    double *tau_held;    /* ntau */
    double *tau;         /* ntau, scratch of the right-hand side */
    double *H;           /* nnu x nnu, scratch */
    int *saturated;      /* ntau: whether the last evaluation clipped each input */
    unsigned long nevals;
    const char *what;    /* why the last evaluation failed */
} sim;

static const char *control_failure(int status)
{
    return status == GSL_ESING ? "the torque law met a singular matrix (the input map E)"
                               : "the torque law gave a value that is not finite";
}

/* dy/dt at (t, y) and the torque applied there. */
static int eval(sim *s, double t, const double y[], double dydt[], double tau[])
{
    const ws_model *m = s->m;
    const double *p = s->cfg->p_plant;
    int i, status;

    if (s->held) {
        for (i = 0; i < m->ntau; i++)
            tau[i] = s->tau_held[i];
    } else {
        status = s->cfg->torque(s->cfg->torque_ctx, t, y, tau);
        if (status) {
            s->what = control_failure(status);
            return GSL_EBADFUNC;
        }
    }
    for (i = 0; i < m->ntau; i++) {
        const double lim = s->cfg->torque_limit ? s->cfg->torque_limit[i] : HUGE_VAL;
        s->saturated[i] = fabs(tau[i]) > lim;
        if (s->saturated[i])
            tau[i] = tau[i] > 0.0 ? lim : -lim;
    }
    m->reduced_mass(y, p, s->H);
    if (ws_definite_fails(s->H, m->nnu) >= 0) {
        s->what = "the reduced mass matrix H is not finite or is numerically singular";
        return GSL_EBADFUNC;
    }
    m->rhs(y, tau, p, dydt);
    dydt[s->nx] = 0.0;
    for (i = 0; i < m->ntau; i++)
        dydt[s->nx] += tau[i] * dydt[m->driven_q[i]];
    for (i = 0; i <= s->nx; i++)
        if (!isfinite(dydt[i])) {
            s->what = "the state derivative is not finite";
            return GSL_EBADFUNC;
        }
    return GSL_SUCCESS;
}

static int rhs(double t, const double y[], double dydt[], void *params)
{
    sim *s = params;
    s->nevals++;
    return eval(s, t, y, dydt, s->tau);
}

/* ---- output rows ------------------------------------------------------ */

/* The row at (t, y), its reference columns when with_ref. */
static int sample(sim *s, double t, const double y[], double *dydt, double *tau,
                  int with_ref, ws_sim_row *out)
{
    const ws_sim_config *cfg = s->cfg;
    ws_sim_row row;
    int status = eval(s, t, y, dydt, tau);
    if (status)
        return status;
    row.t = t;
    row.x = y;
    row.qdot = dydt;
    row.tau = tau;
    if (cfg->reference && with_ref) {
        cfg->reference(cfg->reference_ctx, t, row.ref);
    } else {
        row.ref[0] = row.ref[1] = row.ref[2] = NAN;
    }
    row.energy = s->m->kinetic_energy(y, cfg->p_plant);
    row.work = y[s->nx];
    *out = row;
    return 0;
}

static int emit_row(sim *s, double t, const double y[], double *dydt, double *tau)
{
    ws_sim_row row;
    int status = sample(s, t, y, dydt, tau, 1, &row);
    if (status)
        return status;
    status = s->cfg->row(s->cfg->row_ctx, &row);
    if (status)
        s->what = "writing an output row failed";
    return status;
}

/* After an accepted step from t0 to t: the step callback and the
 * saturation clock, both from the state the step reached. */
static int after_step(sim *s, double t0, double t, const double y[], double *dydt, double *tau)
{
    const ws_sim_config *cfg = s->cfg;
    ws_sim_row row;
    int i, status;
    if (!cfg->step && !cfg->saturated_time)
        return 0;
    status = sample(s, t, y, dydt, tau, 0, &row);
    if (status)
        return status;
    if (cfg->saturated_time)
        for (i = 0; i < s->m->ntau; i++)
            if (s->saturated[i])
                cfg->saturated_time[i] += t - t0;
    if (cfg->step)
        cfg->step(cfg->row_ctx, &row);
    return 0;
}

/* ---- the run ---------------------------------------------------------- */

static int config_ok(const ws_sim_config *c)
{
    const ws_model *m = c->model;
    int i;
    if (!m || !c->p_plant || !c->torque || !c->stepper || !c->x0 || !c->row)
        return 0;
    if (!(isfinite(c->restart_time) && c->restart_time >= 0.0))
        return 0;
    if (!(isfinite(c->rtol) && c->rtol > 0.0 && isfinite(c->atol) && c->atol > 0.0))
        return 0;
    if (!(isfinite(c->duration) && c->duration > 0.0 && isfinite(c->dt_out) && c->dt_out > 0.0))
        return 0;
    if (!(isfinite(c->control_rate) && c->control_rate >= 0.0))
        return 0;
    if (c->torque_limit)
        for (i = 0; i < m->ntau; i++)
            if (!(c->torque_limit[i] > 0.0))
                return 0;
    for (i = 0; i < m->nq + m->nnu; i++)
        if (!isfinite(c->x0[i]))
            return 0;
    return 1;
}

/* Integrate y from *t to t1 step by step (GSL's driver loop, made explicit
 * so that the step limit spans the whole run and every accepted state is
 * checked). On failure *t is the last accepted time. */
static int advance(sim *s, gsl_odeiv2_driver *d, unsigned long *steps,
                   double *t, double t1, double y[], double *dydt, double *tau)
{
    const unsigned long max_steps = s->cfg->max_steps;
    while (*t < t1) {
        const double t0 = *t;
        int i, status;
        if (max_steps && *steps >= max_steps) {
            s->what = "the step limit was reached";
            return GSL_EMAXITER;
        }
        status = gsl_odeiv2_evolve_apply(d->e, d->c, d->s, d->sys, t, t1, &d->h, y);
        if (status) {
            *t = t0;
            if (status == GSL_FAILURE || status == GSL_ENOPROG)
                s->what = "the step size underflowed: the tolerance cannot be met";
            else if (status != GSL_EBADFUNC)
                s->what = "the GSL stepper failed";
            return status;
        }
        ++*steps;
        for (i = 0; i <= s->nx; i++)
            if (!isfinite(y[i])) {
                *t = t0;
                s->what = "the state is not finite";
                return GSL_EBADFUNC;
            }
        status = after_step(s, t0, *t, y, dydt, tau);
        if (status) {
            *t = t0;
            return status;
        }
    }
    return GSL_SUCCESS;
}

int ws_sim_run(const ws_sim_config *cfg, ws_sim_stats *st)
{
    const ws_model *m = cfg->model;
    gsl_error_handler_t *old_handler = gsl_set_error_handler_off();
    gsl_odeiv2_system sys;
    gsl_odeiv2_driver *d = NULL;
    double *mem = NULL, *y, *dydt, *tau;
    double t = 0.0, T, snap, spacing, k_out = 1.0, k_ctl = 1.0;
    int tf_pending, status, i;
    sim s;

    memset(st, 0, sizeof *st);
    memset(&s, 0, sizeof s);
    st->what = "";
    if (!config_ok(cfg)) {
        st->what = "invalid configuration";
        status = GSL_EINVAL;
        goto done;
    }
    if (cfg->saturated_time)
        for (i = 0; i < m->ntau; i++)
            cfg->saturated_time[i] = 0.0;
    s.cfg = cfg;
    s.m = m;
    s.nx = m->nq + m->nnu;
    s.held = cfg->control_rate > 0.0;
    s.nevals = 0;
    s.what = "";
    /* y, dydt (nx + 1 each), tau, tau, tau_held (ntau each), H (nnu^2). */
    mem = malloc(sizeof(double) * (size_t)(2 * (s.nx + 1) + 3 * m->ntau + m->nnu * m->nnu));
    s.saturated = calloc((size_t)m->ntau + 1, sizeof(int));
    if (!mem || !s.saturated) {
        st->what = "out of memory";
        status = GSL_ENOMEM;
        goto done;
    }
    y = mem;
    dydt = y + s.nx + 1;
    tau = dydt + s.nx + 1;
    s.tau = tau + m->ntau;
    s.tau_held = s.tau + m->ntau;
    s.H = s.tau_held + m->ntau;
    for (i = 0; i < s.nx; i++)
        y[i] = cfg->x0[i];
    y[s.nx] = 0.0;

    sys.function = rhs;
    sys.jacobian = NULL;
    sys.dimension = (size_t)s.nx + 1;
    sys.params = &s;
    d = gsl_odeiv2_driver_alloc_y_new(&sys, cfg->stepper, 1e-6, cfg->atol, cfg->rtol);
    if (!d) {
        st->what = "out of memory";
        status = GSL_ENOMEM;
        goto done;
    }

    /* Event times: outputs k dt_out, control samples k / rate, the plan's
     * end and the final time. Those closer than `snap` are one event: the
     * products k dt carry rounding of a few ulp of t, far below snap, and
     * snap is far below any spacing the user asked for. */
    T = cfg->duration;
    spacing = cfg->dt_out;
    if (s.held && 1.0 / cfg->control_rate < spacing)
        spacing = 1.0 / cfg->control_rate;
    snap = 1e-6 * spacing + 8.0 * DBL_EPSILON * T;
    tf_pending = cfg->restart_time > 0.0 && cfg->restart_time < T - snap;

    if (s.held) {
        status = cfg->torque(cfg->torque_ctx, 0.0, y, s.tau_held);
        if (status) {
            s.what = control_failure(status);
            status = GSL_EBADFUNC;
            goto done_sim;
        }
    }
    st->energy0 = m->kinetic_energy(y, cfg->p_plant);
    status = emit_row(&s, 0.0, y, dydt, tau);
    if (status)
        goto done_sim;

    while (t < T) {
        const double t_out = k_out * cfg->dt_out;
        const double t_ctl = s.held ? k_ctl / cfg->control_rate : T;
        const double t_tf = tf_pending ? cfg->restart_time : T;
        double tn = T;
        int at_out, at_ctl, at_tf, at_end;

        if (t_out < tn) tn = t_out;
        if (t_ctl < tn) tn = t_ctl;
        if (t_tf < tn) tn = t_tf;
        at_end = T - tn <= snap;
        at_out = at_end || t_out - tn <= snap;
        at_ctl = s.held && t_ctl - tn <= snap;
        at_tf = tf_pending && t_tf - tn <= snap;
        /* Land exactly on the final time, else exactly on the output sample. */
        if (at_end)
            tn = T;
        else if (t_out - tn <= snap)
            tn = t_out;

        status = advance(&s, d, &st->steps, &t, tn, y, dydt, tau);
        if (status)
            goto done_sim;
        t = tn;
        if (at_ctl || at_tf)
            gsl_odeiv2_driver_reset(d);
        if (at_ctl) {
            status = cfg->torque(cfg->torque_ctx, t, y, s.tau_held);
            if (status) {
                s.what = control_failure(status);
                status = GSL_EBADFUNC;
                goto done_sim;
            }
            while (k_ctl / cfg->control_rate <= t + snap)
                k_ctl += 1.0;
        }
        if (at_tf)
            tf_pending = 0;
        if (at_out) {
            status = emit_row(&s, t, y, dydt, tau);
            if (status)
                goto done_sim;
            while (k_out * cfg->dt_out <= t + snap)
                k_out += 1.0;
        }
    }
    status = GSL_SUCCESS;

done_sim:
    st->rhs_evals = s.nevals;
    st->t = t;
    st->what = status ? s.what : "";
    /* After a failure y may hold a rejected step; the last row is the truth. */
    if (!status) {
        st->energy = m->kinetic_energy(y, cfg->p_plant);
        st->work = y[s.nx];
    }
done:
    if (d)
        gsl_odeiv2_driver_free(d);
    free(mem);
    free(s.saturated);
    gsl_set_error_handler(old_handler);
    return status;
}
