/* linearize.c: the plant's A and B about the reference (see linearize.h). */
#include "linearize.h"

#include <math.h>
#include <gsl/gsl_errno.h>


int ws_linearize(const ws_model *m, const double p[], ws_reference_state_fn reference,
                 const void *reference_ctx, double t, const double x_run[], const double tau_run[],
                 double x_star[], double tau_star[], double A[], double B[])
{
    const int nx = m->nq + m->nnu;
    int i, status;

    if (!m->rhs_jacobian)
        return GSL_EINVAL;
    for (i = 0; i < nx; i++)
        x_star[i] = x_run[i];
    if (reference) {
        status = reference(reference_ctx, t, x_star, tau_star);
        if (status)
            return status;
    } else {
        for (i = 0; i < m->ntau; i++)
            tau_star[i] = tau_run[i];
    }
    m->rhs_jacobian(x_star, tau_star, p, A, B);
    for (i = 0; i < nx * nx; i++)
        if (!isfinite(A[i]))
            return GSL_EBADFUNC;
    for (i = 0; i < nx * m->ntau; i++)
        if (!isfinite(B[i]))
            return GSL_EBADFUNC;
    return 0;
}

const char *ws_linearize_about(int has_reference)
{
    return has_reference ? "about the reference: the planned posture, steering and velocities, the "
                           "run's castor and wheel angles, the feedforward torque"
                         : "about the run's own state and applied torque (the run has no plan)";
}
