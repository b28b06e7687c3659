/* linearize.c: the plant's A and B about the reference (see linearize.h). */
#include "linearize.h"

#include <math.h>
#include <gsl/gsl_errno.h>

#include "control.h"

int ws_linearize(const ws_model *m, const double p[], const ws_plan *plan, double t,
                 const double x_run[], const double tau_run[],
                 double x_star[], double tau_star[], double A[], double B[])
{
    const int nx = m->nq + m->nnu;
    int i, status;

    if (!m->rhs_jacobian)
        return GSL_EINVAL;
    for (i = 0; i < nx; i++)
        x_star[i] = x_run[i];
    if (plan) {
        ws_control ff;
        ws_gains g;
        ws_ref ref;
        ws_gains_default(&g);
        if (ws_control_init(&ff, WS_CONTROL_FEEDFORWARD, m, p, plan, &g, NULL))
            return GSL_EINVAL;
        ws_plan_eval(plan, t, &ref);
        double nudot[2];
        x_star[0] = ref.x;
        x_star[1] = ref.y;
        x_star[2] = ref.theta;
        ws_plan_model_steer(plan, m, &ref, x_star);
        ws_plan_model_nu(plan, &ref, x_star + m->nq, nudot);
        status = ws_control_torque(&ff, t, x_star, tau_star);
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

const char *ws_linearize_about(const ws_plan *plan)
{
    return plan ? "about the reference: the planned posture and velocities, the run's castor and "
                  "wheel angles, the feedforward torque"
                : "about the run's own state and applied torque (the run has no plan)";
}
