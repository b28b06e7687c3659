/* dense_output.c: the output rows between a run's landings (see sim.h).
 *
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
 * f at the nodes costs nothing: GSL's steppers evaluate it at a step's
 * start and at the new state, and the step leaves both (sim_evolve_step). */
#include "sim_state.h"

#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>

/* The error the cap aims at, in units of the tolerance. The estimate varies
 * by a factor of 3 to 10 from one interval to the next, and the cap acts
 * two or three steps after the interval that set it, so it aims well below
 * the tolerance, which costs little at the estimate's order of 10 inside a
 * stretch: 0.03^(1/10) = 0.7 of the step that would just meet it. */
#define CAP_TARGET 0.03

/* The redo driver, allocated when first needed, restarted at the fitted
 * interval's start with a step of its length; the row state from there. */
static int redo_start(sim *s, double h)
{
    dense_out *o = s->dense;
    if (!o->redo) {
        o->redo = gsl_odeiv2_driver_alloc_y_new(&s->sys, s->cfg->stepper, h, s->cfg->atol, s->cfg->rtol);
        if (!o->redo) {
            s->what = "out of memory";
            return GSL_ENOMEM;
        }
    }
    gsl_odeiv2_driver_reset_hstart(o->redo, h);
    memcpy(o->yi, o->d.ya, sizeof(double) * (size_t)(s->nx + 1));
    return 0;
}

/* The rows of the fitted interval, from the interpolant or (redo) the
 * redo driver. */
static int interval_rows(sim *s, int redo, double *dydt, double *tau)
{
    dense_out *o = s->dense;
    const double dt = s->cfg->dt_out;
    double t = o->d.ta, to;
    int status;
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
        status = sim_emit_row(s, to, o->yi, dydt, tau);
        if (status) {
            o->failed = 1;
            return status;
        }
    }
    return 0;
}

/* The rows the fitted intervals now allow: every output time in (ta, tb]
 * before the limit, and the cap from those intervals. final: the stretch
 * ends at its last node. */
static int dense_rows(sim *s, int final, double *dydt, double *tau)
{
    dense_out *o = s->dense;
    const double dt = s->cfg->dt_out, atol = s->cfg->atol, rtol = s->cfg->rtol;
    while (!o->failed && ws_dense_fit_next(&o->d, final, s->k_out * dt) > 0) {
        const double ta = o->d.ta, h = o->d.tb - ta;
        double e = 0.0, to;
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
        if (redo && (status = redo_start(s, h)) != 0)
            return status;
        status = interval_rows(s, redo, dydt, tau);
        if (status)
            return status;
    }
    return 0;
}

int sim_dense_end(sim *s, double *dydt, double *tau)
{
    int status = dense_rows(s, 1, dydt, tau);
    ws_dense_clear(&s->dense->d);
    s->dense->f_start = NULL;
    return status;
}

int sim_dense_step(sim *s, double t, const double y[], const double *f_start, const double *f_end,
                   double *dydt, double *tau)
{
    dense_out *o = s->dense;
    if (o->f_start) {
        memcpy(o->f_start, f_start, sizeof(double) * (size_t)(s->nx + 1));
        o->f_start = NULL;
    }
    ws_dense_push(&o->d, t, y, f_end);
    return dense_rows(s, 0, dydt, tau);
}

/* Its f comes with the first step. */
void sim_dense_start(sim *s, double t, const double y[])
{
    s->dense->f_start = ws_dense_push(&s->dense->d, t, y, NULL);
}
