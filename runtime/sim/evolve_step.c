/* evolve_step.c: the run's one step, and what it leaves behind (see sim_state.h).
 *
 * The run steps GSL's evolve itself, not through gsl_odeiv2_driver_apply:
 * its step limit spans the whole run, every accepted state is checked, and
 * dense output caps the step. The public API has no such single step of a
 * driver (a driver is still needed: the multistep steppers take their
 * error control from it), nor a way to read the derivatives the stepper
 * computed at a step's ends, which dense output takes as its nodes' f for
 * free. So these two functions read odeiv2's structs, and nothing else
 * does. */
#include "sim_state.h"

int sim_stepper_gives_f(const gsl_odeiv2_step_type *type)
{
    return type->can_use_dydt_in && type->gives_exact_dydt_out;
}

int sim_evolve_step(gsl_odeiv2_driver *d, double *t, double t1, double *h, double y[],
                    const double **f_start, const double **f_end)
{
    const int status = gsl_odeiv2_evolve_apply(d->e, d->c, d->s, d->sys, t, t1, h, y);
    *f_start = d->e->dydt_in;
    *f_end = d->e->dydt_out;
    return status;
}
