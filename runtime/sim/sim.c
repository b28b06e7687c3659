/* sim.c: the integration loop: events, zero-order hold, output rows (see sim.h). */
#include "sim.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>

#include "definite.h"
#include "dense.h"

/* Every stepper --stepper offers; the implicit ones need the Jacobian. */
static const struct {
    const char *name;
    const gsl_odeiv2_step_type *const *type;
    int implicit;
} steppers[] = {
    { "rk8pd", &gsl_odeiv2_step_rk8pd, 0 },
    { "rkf45", &gsl_odeiv2_step_rkf45, 0 },
    { "rkck", &gsl_odeiv2_step_rkck, 0 },
    { "rk4", &gsl_odeiv2_step_rk4, 0 },
    { "msadams", &gsl_odeiv2_step_msadams, 0 },
    { "msbdf", &gsl_odeiv2_step_msbdf, 1 },
    { "rk4imp", &gsl_odeiv2_step_rk4imp, 1 },
    { "bsimp", &gsl_odeiv2_step_bsimp, 1 },
};
#define NSTEPPERS (sizeof steppers / sizeof steppers[0])

const gsl_odeiv2_step_type *ws_sim_stepper(const char *name)
{
    size_t i;
    for (i = 0; i < NSTEPPERS; i++)
        if (strcmp(name, steppers[i].name) == 0)
            return *steppers[i].type;
    return NULL;
}

int ws_sim_stepper_implicit(const gsl_odeiv2_step_type *type)
{
    size_t i;
    for (i = 0; i < NSTEPPERS; i++)
        if (type == *steppers[i].type)
            return steppers[i].implicit;
    return 0;
}

const char *ws_sim_stepper_list(void)
{
    return "rk8pd, rkf45, rkck, rk4, msadams, msbdf, rk4imp or bsimp";
}

/* ---- the right-hand side ---------------------------------------------- */

/* Dense output: the interpolant over the current stretch of steps and the
 * rows it owes (see dense_rows). */
typedef struct dense_out {
    ws_dense d;
    double *yi;          /* nx + 1: the interpolated state of a row */
    double limit;        /* rows from here on wait for the landing at the stretch's end */
    double h_cap;        /* the largest step the interpolant's accuracy allows */
    int f_in, f_out;     /* the stepper leaves f at a step's start in dydt_in, at its end in dydt_out */
    double *f_start;     /* a stretch's first node, whose f the first step's dydt_in fills */
    double t_row;        /* the time of the latest row */
    int failed;          /* a row failed: no more are written */
    /* Integrates the rows of an interval the interpolant cannot serve from
     * its start; allocated when first needed. */
    const gsl_odeiv2_system *sys;
    gsl_odeiv2_driver *redo;
} dense_out;

typedef struct sim {
    const ws_sim_config *cfg;
    const ws_model *m;
    int nx;              /* nq + nnu; the ODE has nx + 1 components (work last) */
    int held;            /* zero-order hold: tau_held applies between samples */
    int sampled;         /* samples at k / control_rate (else at the breaks) */
    int dyn;             /* the model's dynamics function gives the rhs */
    double *tau_held;    /* ntau */
    double *tau;         /* ntau, scratch of the right-hand side */
    double *H;           /* nnu x nnu, scratch */
    /* The plant's dynamics at the state being evaluated (models that have
     * a dynamics function): H, h and E, in mem; qdot goes to dydt itself. */
    double *dH, *dh, *dE;
    /* The factors of its state-independent parts, made once per run (the
     * plant's parameters stay); their parameters in mem. */
    ws_dynamics_cache cache;
    int cacheable;       /* whether it keeps anything for the model */
    int *saturated;      /* ntau: whether the last evaluation clipped each input */
    /* Scratch of the Jacobian: the model's Jx (nx x nx) and Jtau (nx x ntau),
     * the torque law's dtau/dx (ntau x nx) and dtau/dt (ntau), the torques
     * and the state (nx + 1) of its difference stencil, and rhs (nx). */
    double *Jx, *Jtau, *dtau_dx, *dtau_dt, *tau_p, *tau_m, *y_h, *f0;
    double *mem;         /* the block all the scratch above lives in */
    unsigned long nevals, njac;
    const char *what;    /* why the last evaluation failed */
    double k_out;        /* the next output row is at k_out dt_out */
    dense_out *dense;    /* NULL with exact_output */
} sim;

static const char *control_failure(int status)
{
    return status == GSL_ESING ? "the torque law met a singular matrix (the input map E)"
                               : "the torque law gave a value that is not finite";
}

/* The torque that reaches the plant at (t, y): the held sample or the torque
 * law, clipped at the limits; saturated[ntau], when not NULL, records which
 * inputs were clipped. */
static int applied_torque(sim *s, double t, const double y[], const ws_dynamics *plant,
                          double tau[], int *saturated)
{
    const ws_model *m = s->m;
    int i, status;

    if (s->held) {
        for (i = 0; i < m->ntau; i++)
            tau[i] = s->tau_held[i];
    } else {
        status = s->cfg->torque(s->cfg->torque_ctx, t, y, plant, tau);
        if (status) {
            s->what = control_failure(status);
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

static const char *const h_singular = "the reduced mass matrix H is not finite or is numerically singular";

/* Whether H(y) is positive definite to working precision. Checked at the
 * start and, for a model without a dynamics function, once per accepted
 * step and to name the cause when the rhs is not finite (with one, every
 * evaluation factors H anyway). */
static int h_definite(sim *s, const double y[])
{
    s->m->reduced_mass(y, s->cfg->p_plant, s->H);
    return ws_definite_fails(s->H, s->m->nnu) < 0;
}

/* dy/dt at (t, y) and the torque applied there. With the model's dynamics
 * function, H, h, E and qdot are evaluated once, for the torque law and for
 * nudot = H^-1 (E tau - h); else the torque law and rhs evaluate their own. */
static int eval(sim *s, double t, const double y[], double dydt[], double tau[])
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
        status = applied_torque(s, t, y, &plant, tau, s->saturated);
        if (status)
            return status;
        if (ws_dynamics_nudot(m, &plant, tau, dydt + m->nq)) {
            s->what = h_singular;
            return GSL_EBADFUNC;
        }
    } else {
        status = applied_torque(s, t, y, NULL, tau, s->saturated);
        if (status)
            return status;
        m->rhs(y, tau, p, dydt);
    }
    dydt[s->nx] = 0.0;
    for (i = 0; i < m->ntau; i++)
        dydt[s->nx] += tau[i] * dydt[m->driven_q[i]];
    for (i = 0; i <= s->nx; i++)
        if (!isfinite(dydt[i])) {
            s->what = s->dyn || h_definite(s, y) ? "the state derivative is not finite" : h_singular;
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

/* ---- the Jacobian of the implicit steppers ------------------------------ *
 * The ODE is y' = f(t, y) with y = [x; W], f = [rhs(x, tau(t, x)); tau . dphi]
 * and tau the applied torque. So df/dx = Jx + Jtau dtau/dx and
 * df/dt = Jtau dtau/dt, with Jx and Jtau the model's generated rhs_jacobian.
 * The torque law is a callback without derivatives: dtau/dx and dtau/dt are
 * central differences of it (the held sample of a zero-order hold does not
 * vary: both are zero there). Nothing depends on W: its column is zero. */

/* The step of a central difference at v. Its error is the truncation
 * h^2 |d3 tau/dv3| / 6 plus the rounding eps |tau| / h, least near
 * h = eps^(1/3) times the scale over which tau varies; with that scale taken
 * as max(|v|, 1) (a metre, a radian, a metre per second, a second), the
 * derivative's relative error is about eps^(2/3) = 4e-11. That is ample:
 * Newton's iteration in msbdf and rk4imp converges to the same solution with
 * any Jacobian near the true one, and in bsimp's linearly implicit steps a
 * Jacobian error of 1e-10 relative moves each step far less than the
 * tolerance the step is held to. */
static double diff_step(double v)
{
    return cbrt(DBL_EPSILON) * fmax(fabs(v), 1.0);
}

static int jacobian_at(sim *s, double t, const double y[], double *dfdy, double dfdt[])
{
    const ws_model *m = s->m;
    const double *p = s->cfg->p_plant;
    const int nx = s->nx, ny = nx + 1, nt = m->ntau;
    double *tau0 = s->tau;
    int i, j, k, status;

    s->njac++;
    status = applied_torque(s, t, y, NULL, tau0, NULL);
    if (status)
        return status;
    if (s->held) {
        for (i = 0; i < nt * nx; i++)
            s->dtau_dx[i] = 0.0;
        for (i = 0; i < nt; i++)
            s->dtau_dt[i] = 0.0;
    } else {
        for (j = 0; j < ny; j++)
            s->y_h[j] = y[j];
        for (j = 0; j < nx; j++) {
            const double h = diff_step(y[j]);
            double step;
            s->y_h[j] = y[j] + h;
            step = s->y_h[j];
            status = applied_torque(s, t, s->y_h, NULL, s->tau_p, NULL);
            s->y_h[j] = y[j] - h;
            step -= s->y_h[j];   /* the step actually taken, exact (Sterbenz) */
            if (!status)
                status = applied_torque(s, t, s->y_h, NULL, s->tau_m, NULL);
            s->y_h[j] = y[j];
            if (status)
                return status;
            for (k = 0; k < nt; k++)
                s->dtau_dx[k * nx + j] = (s->tau_p[k] - s->tau_m[k]) / step;
        }
        {
            /* In t the same, except near the start, where the torque law is
             * not defined before 0: there the one-sided second-order
             * difference (-3 tau(t) + 4 tau(t + h) - tau(t + 2h)) / 2h. */
            const double h = diff_step(t);
            status = applied_torque(s, t + h, y, NULL, s->tau_p, NULL);
            if (!status)
                status = applied_torque(s, t - h >= 0.0 ? t - h : t + 2.0 * h, y, NULL, s->tau_m, NULL);
            if (status)
                return status;
            for (k = 0; k < nt; k++)
                s->dtau_dt[k] = t - h >= 0.0
                    ? (s->tau_p[k] - s->tau_m[k]) / ((t + h) - (t - h))
                    : (-3.0 * tau0[k] + 4.0 * s->tau_p[k] - s->tau_m[k]) / (2.0 * h);
        }
    }

    m->rhs_jacobian(y, tau0, p, s->Jx, s->Jtau);
    m->rhs(y, tau0, p, s->f0);
    for (i = 0; i < nx; i++) {
        double *row = dfdy + (size_t)i * (size_t)ny;
        for (j = 0; j < nx; j++) {
            double a = s->Jx[i * nx + j];
            for (k = 0; k < nt; k++)
                a += s->Jtau[i * nt + k] * s->dtau_dx[k * nx + j];
            row[j] = a;
        }
        row[nx] = 0.0;
        dfdt[i] = 0.0;
        for (k = 0; k < nt; k++)
            dfdt[i] += s->Jtau[i * nt + k] * s->dtau_dt[k];
    }
    /* W' = sum_k tau_k dphi_k, dphi_k the rate of the wheel that input k drives. */
    {
        double *row = dfdy + (size_t)nx * (size_t)ny;
        for (j = 0; j <= nx; j++)
            row[j] = 0.0;
        dfdt[nx] = 0.0;
        for (k = 0; k < nt; k++) {
            const int d = m->driven_q[k];
            const double *rd = dfdy + (size_t)d * (size_t)ny;
            for (j = 0; j < nx; j++)
                row[j] += s->dtau_dx[k * nx + j] * s->f0[d] + tau0[k] * rd[j];
            dfdt[nx] += s->dtau_dt[k] * s->f0[d] + tau0[k] * dfdt[d];
        }
    }
    for (i = 0; i < ny * ny; i++)
        if (!isfinite(dfdy[i])) {
            s->what = "the Jacobian is not finite";
            return GSL_EBADFUNC;
        }
    for (i = 0; i < ny; i++)
        if (!isfinite(dfdt[i])) {
            s->what = "the Jacobian is not finite";
            return GSL_EBADFUNC;
        }
    return GSL_SUCCESS;
}

static int jacobian(double t, const double y[], double *dfdy, double dfdt[], void *params)
{
    return jacobian_at(params, t, y, dfdy, dfdt);
}

/* ---- output rows ------------------------------------------------------ */

/* The row at (t, y). */
static int sample(sim *s, double t, const double y[], double *dydt, double *tau,
                  ws_sim_row *out)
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
    row.energy = s->m->kinetic_energy(y, cfg->p_plant);
    row.work = y[s->nx];
    *out = row;
    return 0;
}

static int emit_probe(sim *s, double t, const double y[], double *dydt, double *tau)
{
    ws_sim_row row;
    int status = sample(s, t, y, dydt, tau, &row);
    if (!status)
        s->cfg->probe(s->cfg->row_ctx, &row);
    return status;
}

static const char row_failed[] = "writing an output row failed";

static int emit_row(sim *s, double t, const double y[], double *dydt, double *tau)
{
    ws_sim_row row;
    int status = sample(s, t, y, dydt, tau, &row);
    if (status)
        return status;
    status = s->cfg->row(s->cfg->row_ctx, &row);
    if (status)
        s->what = row_failed;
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
    status = sample(s, t, y, dydt, tau, &row);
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

/* ---- dense output ------------------------------------------------------ *
 * Rows between landings come from a Hermite interpolant through y and f at
 * the ends of the accepted steps (dense.h): an interval's two ends and the
 * four nearest step ends around it, so degree 11 inside a stretch of five
 * steps or more, lower in shorter ones. Its error on steps of size h is
 * O(h^12), beyond rk8pd's local O(h^9), and the nodes carry the stepper's
 * own error, so the rows are as good as the states at the steps wherever
 * the steps are short enough for the interpolant; the stepper's tolerance
 * alone does not make them so.
 *
 * The error control: the interpolant less its last node (degree two lower)
 * differs from it by about that lower one's error, an estimate (and so a
 * bound for the full degree's error, smaller by a factor of order h^2) in
 * units of the stepper's tolerance, atol + rtol |y|, component by
 * component. It is taken at the interval's rows and at a quarter, half and
 * three quarters of the way, where the error polynomial of the interval
 * peaks. When it is e on an interval of length h, with the lower degree's
 * error growing as h^p, the step that meets the target error e_t is
 * h (e_t / e)^(1/p); the steps after it are capped at that. On a smooth
 * solution the error constant changes slowly from step to step, so the cap
 * set by one interval holds the next ones. Where it does not, an interval
 * whose estimate exceeds the tolerance does not give its rows: they are
 * integrated from its start instead, by a driver of the same stepper and
 * tolerances (its rhs evaluations counted, its steps not: they are not
 * steps of the run). Only intervals that carry rows set the cap: where
 * dt_out is coarser than the steps, no row reads the interpolant between
 * them, and the steps are the stepper's alone.
 *
 * f at the nodes costs nothing: GSL's explicit steppers evaluate it at the
 * new state into the evolve's dydt_out, and at a step's start into its
 * dydt_in; only steppers that do not give it are asked for it (counted). */

/* The error the cap aims at, in units of the tolerance. The estimate varies
 * by a factor of 3 to 10 from one interval to the next, and the cap acts
 * two or three steps after the interval that set it, so it aims well below
 * the tolerance, which costs little at the estimate's order of 10 inside a
 * stretch: 0.03^(1/10) = 0.7 of the step that would just meet it. */
#define CAP_TARGET 0.03

/* The rows the fitted intervals now allow: every output time in (ta, tb]
 * before the limit, and the cap from those intervals. final: the stretch
 * ends at its last node. */
static int dense_rows(sim *s, int final, double *dydt, double *tau)
{
    dense_out *o = s->dense;
    const double dt = s->cfg->dt_out, atol = s->cfg->atol, rtol = s->cfg->rtol;
    while (!o->failed && ws_dense_fit_next(&o->d, final, s->k_out * dt) > 0) {
        const double ta = o->d.ta, h = o->d.tb - ta;
        double e = 0.0, t = ta, to;
        int k, redo, status;
        const double k0 = s->k_out;
        for (k = 0; (to = (k0 + k) * dt) <= o->d.tb && to < o->limit; k++)
            e = fmax(e, ws_dense_error(&o->d, to, atol, rtol));
        if (k == 0)
            continue;
        for (k = 1; k <= 3; k++)
            e = fmax(e, ws_dense_error(&o->d, ta + 0.25 * k * h, atol, rtol));
        o->h_cap = e > 0.0 ? h * pow(CAP_TARGET / e, 1.0 / ws_dense_error_order(&o->d)) : HUGE_VAL;
        redo = !(e <= 1.0);
        if (redo) {
            if (!o->redo) {
                o->redo = gsl_odeiv2_driver_alloc_y_new(o->sys, s->cfg->stepper, h, atol, rtol);
                if (!o->redo) {
                    s->what = "out of memory";
                    return GSL_ENOMEM;
                }
            }
            gsl_odeiv2_driver_reset_hstart(o->redo, h);
            memcpy(o->yi, o->d.ya, sizeof(double) * (size_t)(s->nx + 1));
        }
        for (; (to = s->k_out * dt) <= o->d.tb && to < o->limit; s->k_out += 1.0) {
            if (redo) {
                status = gsl_odeiv2_driver_apply(o->redo, &t, to, o->yi);
                if (status) {
                    if (status != GSL_EBADFUNC)
                        s->what = "the step size underflowed: the tolerance cannot be met";
                    o->failed = 1;
                    return status;
                }
            } else {
                ws_dense_eval(&o->d, to, o->yi);
            }
            o->t_row = to;
            status = emit_row(s, to, o->yi, dydt, tau);
            if (status) {
                o->failed = 1;
                return status;
            }
        }
    }
    return 0;
}

/* The stretch ends at the last accepted step (a landing, or a failure):
 * its remaining rows, and no node carries over. */
static int dense_end(sim *s, double *dydt, double *tau)
{
    int status = dense_rows(s, 1, dydt, tau);
    ws_dense_clear(&s->dense->d);
    s->dense->f_start = NULL;
    return status;
}

/* The node of an accepted step that reached (t, y) from the state the
 * evolve kept, and the rows it allows. */
static int dense_step(sim *s, gsl_odeiv2_driver *d, double t, const double y[], double *dydt, double *tau)
{
    dense_out *o = s->dense;
    double *f;
    int status;
    if (o->f_start) {
        memcpy(o->f_start, d->e->dydt_in, sizeof(double) * (size_t)(s->nx + 1));
        o->f_start = NULL;
    }
    f = ws_dense_push(&o->d, t, y, o->f_out ? d->e->dydt_out : NULL);
    if (!o->f_out) {
        status = rhs(t, y, f, s);
        if (status)
            return status;
    }
    return dense_rows(s, 0, dydt, tau);
}

/* A stretch starts at (t, y): its first node, whose f comes with the first
 * step when the stepper computes it there. */
static int dense_start(sim *s, double t, const double y[])
{
    dense_out *o = s->dense;
    double *f = ws_dense_push(&o->d, t, y, NULL);
    if (o->f_in) {
        o->f_start = f;
        return 0;
    }
    return rhs(t, y, f, s);
}

/* ---- the run ---------------------------------------------------------- */

static int config_ok(const ws_sim_config *c)
{
    const ws_model *m = c->model;
    int i;
    if (!m || !c->p_plant || !c->torque || !c->stepper || !c->x0 || !c->row)
        return 0;
    if (ws_sim_stepper_implicit(c->stepper) && !m->rhs_jacobian)
        return 0;
    if (!(isfinite(c->rtol) && c->rtol > 0.0 && isfinite(c->atol) && c->atol > 0.0))
        return 0;
    if (!(isfinite(c->duration) && c->duration > 0.0 && isfinite(c->dt_out) && c->dt_out > 0.0))
        return 0;
    if (!(isfinite(c->control_rate) && c->control_rate >= 0.0))
        return 0;
    if (c->hold_between_breaks && !c->next_break)
        return 0;
    if (c->probe && !(c->probe_time >= 0.0 && c->probe_time <= c->duration))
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
    if (s->dense && s->dense->d.pushed == 0 && *t < t1) {
        int status = dense_start(s, *t, y);
        if (status)
            return status;
    }
    while (*t < t1) {
        const double t0 = *t;
        int i, status;
        if (max_steps && *steps >= max_steps) {
            s->what = "the step limit was reached";
            return GSL_EMAXITER;
        }
        if (s->dense && d->h > s->dense->h_cap)
            d->h = s->dense->h_cap;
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
        if (!s->dyn && !h_definite(s, y)) {
            *t = t0;
            s->what = h_singular;
            return GSL_EBADFUNC;
        }
        status = after_step(s, t0, *t, y, dydt, tau);
        if (!status && s->dense)
            status = dense_step(s, d, *t, y, dydt, tau);
        if (status) {
            *t = t0;
            return status;
        }
    }
    return GSL_SUCCESS;
}

/* The simulator's state for cfg, its scratch in one block (s->mem), with
 * extra[n_extra] more doubles for the caller. Returns 0 or GSL_ENOMEM. */
static int sim_init(sim *s, const ws_sim_config *cfg, size_t n_extra, double **extra)
{
    const ws_model *m = cfg->model;
    size_t nx, nt, n;
    double *d;
    memset(s, 0, sizeof *s);
    s->cfg = cfg;
    s->m = m;
    s->nx = m->nq + m->nnu;
    s->sampled = cfg->control_rate > 0.0;
    s->held = s->sampled || cfg->hold_between_breaks;
    s->dyn = m->dynamics && m->nnu <= WS_DYN_MAX_NU && m->ntau <= WS_DYN_MAX_TAU;
    s->what = "";
    nx = (size_t)s->nx;
    nt = (size_t)m->ntau;
    /* tau, tau_held, tau_p, tau_m, dtau_dt (nt each); H (nnu^2); Jx (nx^2);
     * Jtau, dtau_dx (nx nt each); y_h (nx + 1); f0 (nx + 1); the plant's
     * dH (nnu^2), dh (nnu), dE (nnu nt); the cache's parameters (nparam). */
    n = 5 * nt + (size_t)(m->nnu * m->nnu) + nx * nx + 2 * nx * nt + 2 * (nx + 1) +
        (size_t)(m->nnu * m->nnu + m->nnu) + (size_t)m->nnu * nt + (size_t)m->nparam + n_extra;
    s->mem = malloc(sizeof(double) * n);
    s->saturated = calloc(nt + 1, sizeof(int));
    if (!s->mem || !s->saturated)
        return GSL_ENOMEM;
    d = s->mem;
    s->tau = d;        d += nt;
    s->tau_held = d;   d += nt;
    s->tau_p = d;      d += nt;
    s->tau_m = d;      d += nt;
    s->dtau_dt = d;    d += nt;
    s->H = d;          d += m->nnu * m->nnu;
    s->Jx = d;         d += nx * nx;
    s->Jtau = d;       d += nx * nt;
    s->dtau_dx = d;    d += nx * nt;
    s->y_h = d;        d += nx + 1;
    s->f0 = d;         d += nx + 1;
    s->dH = d;         d += m->nnu * m->nnu;
    s->dh = d;         d += m->nnu;
    s->dE = d;         d += (size_t)m->nnu * nt;
    ws_dynamics_cache_init(&s->cache, d);
    s->cacheable = ws_dynamics_cacheable(m);
    d += m->nparam;
    *extra = d;
    return 0;
}

static void sim_free(sim *s)
{
    free(s->mem);
    free(s->saturated);
}

int ws_sim_jacobian(const ws_sim_config *cfg, double t, const double y[], const double tau_held[],
                    double dfdy[], double dfdt[])
{
    gsl_error_handler_t *old_handler = gsl_set_error_handler_off();
    double *unused;
    sim s;
    int status = GSL_EINVAL;
    if (config_ok(cfg) && cfg->model->rhs_jacobian) {
        status = sim_init(&s, cfg, 0, &unused);
        if (!status) {
            if (s.held)
                memcpy(s.tau_held, tau_held, sizeof(double) * (size_t)cfg->model->ntau);
            status = jacobian_at(&s, t, y, dfdy, dfdt);
        }
        sim_free(&s);
    }
    gsl_set_error_handler(old_handler);
    return status;
}

int ws_sim_run(const ws_sim_config *cfg, ws_sim_stats *st)
{
    const ws_model *m = cfg->model;
    gsl_error_handler_t *old_handler = gsl_set_error_handler_off();
    gsl_odeiv2_system sys;
    gsl_odeiv2_driver *d = NULL;
    double *y, *dydt, *tau;
    double t = 0.0, T, snap, spacing, k_ctl = 1.0;
    int probe_pending, status, i;
    dense_out dense;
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
    /* y, dydt (nx + 1 each), tau (ntau); for dense output the interpolated
     * state (nx + 1) and the interpolant. */
    {
        const size_t ny = (size_t)(m->nq + m->nnu + 1);
        const size_t n_dense = cfg->exact_output ? 0 : ny + ws_dense_size((int)ny);
        if (sim_init(&s, cfg, 2 * ny + (size_t)m->ntau + n_dense, &y)) {
            st->what = "out of memory";
            status = GSL_ENOMEM;
            goto done;
        }
    }
    dydt = y + s.nx + 1;
    tau = dydt + s.nx + 1;
    s.k_out = 1.0;
    if (!cfg->exact_output) {
        memset(&dense, 0, sizeof dense);
        dense.yi = tau + m->ntau;
        ws_dense_init(&dense.d, s.nx + 1, dense.yi + s.nx + 1);
        dense.h_cap = HUGE_VAL;
        dense.f_in = cfg->stepper->can_use_dydt_in;
        dense.f_out = cfg->stepper->gives_exact_dydt_out;
        dense.sys = &sys;
        s.dense = &dense;
    }
    for (i = 0; i < s.nx; i++)
        y[i] = cfg->x0[i];
    y[s.nx] = 0.0;
    if (!h_definite(&s, y)) {
        st->what = h_singular;
        status = GSL_EBADFUNC;
        goto done;
    }

    sys.function = rhs;
    sys.jacobian = m->rhs_jacobian ? jacobian : NULL;
    sys.dimension = (size_t)s.nx + 1;
    sys.params = &s;
    d = gsl_odeiv2_driver_alloc_y_new(&sys, cfg->stepper, 1e-6, cfg->atol, cfg->rtol);
    if (!d) {
        st->what = "out of memory";
        status = GSL_ENOMEM;
        goto done;
    }

    /* Event times: outputs k dt_out, control samples k / rate, the torque
     * law's breaks (a plan's end among them) and the final time. Those closer than
     * `snap` are one event: the products k dt carry rounding of a few ulp
     * of t, far below snap, and snap is far below any spacing the user
     * asked for. */
    T = cfg->duration;
    spacing = cfg->dt_out;
    if (s.sampled && 1.0 / cfg->control_rate < spacing)
        spacing = 1.0 / cfg->control_rate;
    snap = 1e-6 * spacing + 8.0 * DBL_EPSILON * T;
    probe_pending = cfg->probe != NULL;

    if (s.held) {
        status = cfg->torque(cfg->torque_ctx, 0.0, y, NULL, s.tau_held);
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
    if (probe_pending && cfg->probe_time <= snap) {
        probe_pending = 0;
        status = emit_probe(&s, 0.0, y, dydt, tau);
        if (status)
            goto done_sim;
    }

    while (t < T) {
        const double t_ctl = s.sampled ? k_ctl / cfg->control_rate : T;
        const double t_probe = probe_pending ? cfg->probe_time : T;
        const double t_brk = cfg->next_break ? cfg->next_break(cfg->torque_ctx, t + snap) : T;
        double t_out = s.k_out * cfg->dt_out;
        double tn = T;
        int at_out, at_ctl, at_brk, at_end, at_probe;

        /* With dense output only the other events are landings; the rows
         * before one come from the interpolant, and one within snap of it
         * is taken there, as when every row is a landing. A stretch to the
         * next landing shorter than the interpolant's stencil of
         * WS_DENSE_NODES - 1 steps (the control period of a fast zero-order
         * hold) would get a low degree and then integrate its rows again:
         * there the rows are landings too. d->h is the stepper's proposal
         * (GSL does not shorten it for a step cut short at a landing). */
        if (t_ctl < tn) tn = t_ctl;
        if (t_probe < tn) tn = t_probe;
        if (t_brk < tn) tn = t_brk;
        if (t_out < tn &&
            (!s.dense || tn - t < (WS_DENSE_NODES - 1) * fmin(d->h, dense.h_cap)))
            tn = t_out;
        if (s.dense)
            t_out = fmax(t_out, floor(tn / cfg->dt_out + 0.5) * cfg->dt_out);
        at_end = T - tn <= snap;
        at_out = at_end || fabs(t_out - tn) <= snap;
        at_ctl = s.sampled && t_ctl - tn <= snap;
        at_brk = cfg->next_break && t_brk - tn <= snap;
        at_probe = probe_pending && t_probe - tn <= snap;
        /* Land exactly on the final time, else on a break (a step across
         * it, even by an ulp, would meet the jump at its last stage and
         * shrink towards nothing), the output row then an ulp away coming
         * next, else exactly on the output sample, else on the probe. */
        if (at_end) {
            tn = T;
        } else if (at_brk) {
            tn = t_brk;
            at_out = t_out == t_brk;
        } else if (fabs(t_out - tn) <= snap)
            tn = t_out;
        else if (at_probe)
            tn = t_probe;

        if (s.dense)
            dense.limit = tn - snap;
        status = advance(&s, d, &st->steps, &t, tn, y, dydt, tau);
        if (s.dense) {
            /* The rows up to the last accepted step, after a failure of
             * the stepping too; a row that failed stops the run at its time. */
            const int end_status = dense_end(&s, dydt, tau);
            if (!status)
                status = end_status;
            if (dense.failed && s.what == row_failed)
                t = dense.t_row;
        }
        if (status)
            goto done_sim;
        t = tn;
        if (at_ctl || at_brk)
            gsl_odeiv2_driver_reset(d);
        if (at_ctl || (at_brk && s.held)) {
            status = cfg->torque(cfg->torque_ctx, t, y, NULL, s.tau_held);
            if (status) {
                s.what = control_failure(status);
                status = GSL_EBADFUNC;
                goto done_sim;
            }
            while (at_ctl && k_ctl / cfg->control_rate <= t + snap)
                k_ctl += 1.0;
        }
        if (at_out) {
            status = emit_row(&s, t, y, dydt, tau);
            if (status)
                goto done_sim;
            while (s.k_out * cfg->dt_out <= t + snap)
                s.k_out += 1.0;
        }
        if (at_probe) {
            probe_pending = 0;
            status = emit_probe(&s, t, y, dydt, tau);
            if (status)
                goto done_sim;
        }
    }
    status = GSL_SUCCESS;

done_sim:
    st->rhs_evals = s.nevals;
    st->jacobian_evals = s.njac;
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
    if (s.dense && s.dense->redo)
        gsl_odeiv2_driver_free(s.dense->redo);
    sim_free(&s);
    gsl_set_error_handler(old_handler);
    return status;
}
