/* run.c: ws_sim_run: the events a run lands on, and the steps between
 * them (see sim.h). */
#include "sim_state.h"

#include <float.h>
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>

/* The first step the stepper tries; its error control sizes the rest. */
#define H_START 1e-6

typedef struct run {
    sim s;
    gsl_odeiv2_driver *d;
    unsigned long steps;   /* accepted steps */
    double t;              /* the time reached */
    double T;              /* the final time */
    double snap;           /* events closer than this are one */
    double k_ctl;          /* the next control sample is at k_ctl / control_rate */
    int probe_pending;
} run;

/* The next time the run lands on, and the events there. */
typedef struct landing {
    double tn;
    int at_out, at_ctl, at_brk, at_end, at_probe;
} landing;

/* Integrate y from r->t to t1 step by step (GSL's driver loop, made
 * explicit so that the step limit spans the whole run and every accepted
 * state is checked). On failure r->t is the last accepted time. */
static int advance(run *r, double t1)
{
    sim *s = &r->s;
    const unsigned long max_steps = s->cfg->max_steps;
    double *y = s->y;
    if (s->dense && s->dense->d.pushed == 0 && r->t < t1)
        sim_dense_start(s, r->t, y);
    while (r->t < t1) {
        const double t0 = r->t;
        const double *f_start, *f_end;
        int i, status;
        if (max_steps && r->steps >= max_steps) {
            s->what = "the step limit was reached";
            return GSL_EMAXITER;
        }
        if (s->dense && s->h > s->dense->h_cap)
            s->h = s->dense->h_cap;
        status = sim_evolve_step(r->d, &r->t, t1, &s->h, y, &f_start, &f_end);
        if (status) {
            r->t = t0;
            if (status == GSL_FAILURE || status == GSL_ENOPROG)
                s->what = "the step size underflowed: the tolerance cannot be met";
            else if (status != GSL_EBADFUNC)
                s->what = "the GSL stepper failed";
            return status;
        }
        ++r->steps;
        for (i = 0; i <= s->nx; i++)
            if (!isfinite(y[i])) {
                r->t = t0;
                s->what = "the state is not finite";
                return GSL_EBADFUNC;
            }
        if (!s->dyn && !sim_h_definite(s, y)) {
            r->t = t0;
            s->what = sim_h_singular;
            return GSL_EBADFUNC;
        }
        status = sim_after_step(s, t0, r->t, y, s->dydt, s->row_tau);
        if (!status && s->dense)
            status = sim_dense_step(s, r->t, y, f_start, f_end, s->dydt, s->row_tau);
        if (status) {
            r->t = t0;
            return status;
        }
    }
    return GSL_SUCCESS;
}

/* The next landing after r->t: the nearest of the output row, the control
 * sample, the torque law's break, the probe and the final time. */
static landing next_landing(const run *r)
{
    const sim *s = &r->s;
    const ws_sim_config *cfg = s->cfg;
    const double t = r->t, T = r->T, snap = r->snap;
    const double t_ctl = s->sampled ? r->k_ctl / cfg->control_rate : T;
    const double t_probe = r->probe_pending ? cfg->probe_time : T;
    const double t_brk = cfg->next_break ? cfg->next_break(cfg->torque_ctx, t + snap) : T;
    double t_out = s->k_out * cfg->dt_out;
    double tn = T;
    landing l;

    /* With dense output only the other events are landings; the rows
     * before one come from the interpolant, and one within snap of it
     * is taken there, as when every row is a landing. A stretch to the
     * next landing shorter than the interpolant's stencil of
     * WS_DENSE_NODES - 1 steps (the control period of a fast zero-order
     * hold) would get a low degree and then integrate its rows again:
     * there the rows are landings too. s->h is the stepper's proposal
     * (GSL does not shorten it for a step cut short at a landing). */
    if (t_ctl < tn) tn = t_ctl;
    if (t_probe < tn) tn = t_probe;
    if (t_brk < tn) tn = t_brk;
    if (t_out < tn &&
        (!s->dense || tn - t < (WS_DENSE_NODES - 1) * fmin(s->h, s->dense->h_cap)))
        tn = t_out;
    if (s->dense)
        t_out = fmax(t_out, floor(tn / cfg->dt_out + 0.5) * cfg->dt_out);
    l.at_end = T - tn <= snap;
    l.at_out = l.at_end || fabs(t_out - tn) <= snap;
    l.at_ctl = s->sampled && t_ctl - tn <= snap;
    l.at_brk = cfg->next_break && t_brk - tn <= snap;
    l.at_probe = r->probe_pending && t_probe - tn <= snap;
    /* Land exactly on the final time, else on a break (a step across
     * it, even by an ulp, would meet the jump at its last stage and
     * shrink towards nothing), the output row then an ulp away coming
     * next, else exactly on the output sample, else on the probe. */
    if (l.at_end) {
        tn = T;
    } else if (l.at_brk) {
        tn = t_brk;
        l.at_out = t_out == t_brk;
    } else if (fabs(t_out - tn) <= snap)
        tn = t_out;
    else if (l.at_probe)
        tn = t_probe;
    l.tn = tn;
    return l;
}

/* The held torque sampled anew at r->t. */
static int sample_torque(run *r)
{
    sim *s = &r->s;
    const int status = s->cfg->torque(s->cfg->torque_ctx, r->t, s->y, NULL, s->tau_held);
    if (status) {
        s->what = sim_control_failure(status);
        return GSL_EBADFUNC;
    }
    return 0;
}

/* Arrived at the landing l: the stepper restarts at a control sample or a
 * break, the held torque is sampled there, and the row and the probe are
 * delivered when due. */
static int land(run *r, const landing *l)
{
    sim *s = &r->s;
    const ws_sim_config *cfg = s->cfg;
    int status;
    r->t = l->tn;
    if (l->at_ctl || l->at_brk)
        gsl_odeiv2_driver_reset(r->d);
    if (l->at_ctl || (l->at_brk && s->held)) {
        status = sample_torque(r);
        if (status)
            return status;
        while (l->at_ctl && r->k_ctl / cfg->control_rate <= r->t + r->snap)
            r->k_ctl += 1.0;
    }
    if (l->at_out) {
        status = sim_emit_row(s, r->t, s->y, s->dydt, s->row_tau);
        if (status)
            return status;
        while (s->k_out * cfg->dt_out <= r->t + r->snap)
            s->k_out += 1.0;
    }
    if (l->at_probe) {
        r->probe_pending = 0;
        return sim_emit_probe(s, r->t, s->y, s->dydt, s->row_tau);
    }
    return 0;
}

/* From one landing to the next until the final time. */
static int run_loop(run *r)
{
    sim *s = &r->s;
    while (r->t < r->T) {
        const landing l = next_landing(r);
        int status;
        if (s->dense)
            s->dense->limit = l.tn - r->snap;
        status = advance(r, l.tn);
        if (s->dense) {
            /* The rows up to the last accepted step, after a failure of
             * the stepping too; a row that failed stops the run at its time. */
            const int end_status = sim_dense_end(s, s->dydt, s->row_tau);
            if (!status)
                status = end_status;
            if (s->dense->failed && s->what == sim_row_failed)
                r->t = s->dense->t_row;
        }
        if (status)
            return status;
        status = land(r, &l);
        if (status)
            return status;
    }
    return GSL_SUCCESS;
}

/* The run at t = 0: the state x0, the driver, the events' snap, the held
 * torque, and the first row (and the probe when it is due there). */
static int run_start(run *r, ws_sim_stats *st)
{
    sim *s = &r->s;
    const ws_sim_config *cfg = s->cfg;
    double spacing;
    int i, status;

    for (i = 0; i < s->nx; i++)
        s->y[i] = cfg->x0[i];
    s->y[s->nx] = 0.0;
    if (!sim_h_definite(s, s->y)) {
        s->what = sim_h_singular;
        return GSL_EBADFUNC;
    }
    r->d = gsl_odeiv2_driver_alloc_y_new(&s->sys, cfg->stepper, H_START, cfg->atol, cfg->rtol);
    if (!r->d) {
        s->what = "out of memory";
        return GSL_ENOMEM;
    }
    s->h = H_START;

    /* Event times: outputs k dt_out, control samples k / rate, the torque
     * law's breaks (a plan's end among them) and the final time. Those closer than
     * `snap` are one event: the products k dt carry rounding of a few ulp
     * of t, far below snap, and snap is far below any spacing the user
     * asked for. */
    r->T = cfg->duration;
    spacing = cfg->dt_out;
    if (s->sampled && 1.0 / cfg->control_rate < spacing)
        spacing = 1.0 / cfg->control_rate;
    r->snap = 1e-6 * spacing + 8.0 * DBL_EPSILON * r->T;
    r->probe_pending = cfg->probe != NULL;

    if (s->held && (status = sample_torque(r)) != 0)
        return status;
    st->energy0 = s->m->kinetic_energy(s->y, cfg->p_plant);
    status = sim_emit_row(s, 0.0, s->y, s->dydt, s->row_tau);
    if (!status && r->probe_pending && cfg->probe_time <= r->snap) {
        r->probe_pending = 0;
        status = sim_emit_probe(s, 0.0, s->y, s->dydt, s->row_tau);
    }
    return status;
}

int ws_sim_run(const ws_sim_config *cfg, ws_sim_stats *st)
{
    gsl_error_handler_t *old_handler = gsl_set_error_handler_off();
    run r;
    int status, i;

    memset(st, 0, sizeof *st);
    memset(&r, 0, sizeof r);
    r.k_ctl = 1.0;
    if (!sim_config_ok(cfg)) {
        r.s.what = "invalid configuration";
        status = GSL_EINVAL;
    } else {
        if (cfg->saturated_time)
            for (i = 0; i < cfg->model->ntau; i++)
                cfg->saturated_time[i] = 0.0;
        status = sim_init(&r.s, cfg, 1);
        if (status)
            r.s.what = "out of memory";
        else if ((status = run_start(&r, st)) == 0)
            status = run_loop(&r);
    }
    st->rhs_evals = r.s.nevals;
    st->jacobian_evals = r.s.njac;
    st->steps = r.steps;
    st->t = r.t;
    st->what = status ? r.s.what : "";
    /* After a failure y may hold a rejected step; the last row is the truth. */
    if (!status) {
        st->energy = cfg->model->kinetic_energy(r.s.y, cfg->p_plant);
        st->work = r.s.y[r.s.nx];
    }
    if (r.d)
        gsl_odeiv2_driver_free(r.d);
    if (r.s.dense && r.s.dense->redo)
        gsl_odeiv2_driver_free(r.s.dense->redo);
    sim_free(&r.s);
    gsl_set_error_handler(old_handler);
    return status;
}
