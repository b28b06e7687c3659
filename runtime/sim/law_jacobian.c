/* law_jacobian.c: the closed loop's Jacobian for the implicit steppers,
 * the torque law's part by central differences (see sim.h).
 *
 * The ODE is y' = f(t, y) with y = [x; W], f = [rhs(x, tau(t, x)); tau . dphi]
 * and tau the applied torque. So df/dx = Jx + Jtau dtau/dx and
 * df/dt = Jtau dtau/dt, with Jx and Jtau the model's generated rhs_jacobian.
 * The torque law is a callback without derivatives: dtau/dx and dtau/dt are
 * central differences of it (the held sample of a zero-order hold does not
 * vary: both are zero there). Nothing depends on W: its column is zero.
 * With joint forces (motors, friction) W' = qdot . Q(qdot, tau), whose
 * derivative along each direction is a central difference too. */
#include "sim_state.h"

#include <float.h>
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>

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

/* dtau/dx into s->dtau_dx and dtau/dt into s->dtau_dt at (t, y), where the
 * applied torque is tau0. */
static int law_derivatives(sim *s, double t, const double y[], const double tau0[])
{
    const int nx = s->nx, nt = s->m->ntau;
    int j, k, status;
    for (j = 0; j <= nx; j++)
        s->y_h[j] = y[j];
    for (j = 0; j < nx; j++) {
        const double h = diff_step(y[j]);
        double step;
        s->y_h[j] = y[j] + h;
        step = s->y_h[j];
        status = sim_applied_torque(s, t, s->y_h, NULL, s->tau_p, NULL);
        s->y_h[j] = y[j] - h;
        step -= s->y_h[j];   /* the step actually taken, exact (Sterbenz) */
        if (!status)
            status = sim_applied_torque(s, t, s->y_h, NULL, s->tau_m, NULL);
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
        status = sim_applied_torque(s, t + h, y, NULL, s->tau_p, NULL);
        if (!status)
            status = sim_applied_torque(s, t - h >= 0.0 ? t - h : t + 2.0 * h, y, NULL, s->tau_m, NULL);
        if (status)
            return status;
        for (k = 0; k < nt; k++)
            s->dtau_dt[k] = t - h >= 0.0
                ? (s->tau_p[k] - s->tau_m[k]) / ((t + h) - (t - h))
                : (-3.0 * tau0[k] + 4.0 * s->tau_p[k] - s->tau_m[k]) / (2.0 * h);
    }
    return GSL_SUCCESS;
}

/* d/de of sim_joint_power(qdot + e dq, tau0 + e dt) at e = 0, qdot = f0's
 * first nq entries, the directions read at strides sq and st. The step
 * moves no entry by more than diff_step of it. */
static double power_slope(sim *s, const double tau0[], const double *dq, int sq, const double *dt, int st)
{
    const int nq = s->m->nq, nt = s->m->ntau;
    double rate = 0.0, e, up;
    int i;
    for (i = 0; i < nq; i++)
        rate = fmax(rate, fabs(dq[i * sq]) / diff_step(s->f0[i]));
    for (i = 0; i < nt; i++)
        rate = fmax(rate, fabs(dt[i * st]) / diff_step(tau0[i]));
    if (rate == 0.0)
        return 0.0;
    e = 1.0 / rate;
    for (i = 0; i < nq; i++)
        s->qd_d[i] = s->f0[i] + e * dq[i * sq];
    for (i = 0; i < nt; i++)
        s->tau_d[i] = tau0[i] + e * dt[i * st];
    up = sim_joint_power(s, s->qd_d, s->tau_d);
    for (i = 0; i < nq; i++)
        s->qd_d[i] = s->f0[i] - e * dq[i * sq];
    for (i = 0; i < nt; i++)
        s->tau_d[i] = tau0[i] - e * dt[i * st];
    return (up - sim_joint_power(s, s->qd_d, s->tau_d)) / (2.0 * e);
}

/* dfdy and dfdt from the model's Jacobian at (y, tau0) and the torque
 * law's derivatives. */
static void assemble(sim *s, const double y[], const double tau0[], double *dfdy, double dfdt[])
{
    const ws_model *m = s->m;
    const int nx = s->nx, ny = nx + 1, nt = m->ntau;
    double *row;
    int i, j, k;
    m->rhs_jacobian(y, tau0, s->cfg->p_plant, s->Jx, s->Jtau);
    m->rhs(y, tau0, s->cfg->p_plant, s->f0);
    for (i = 0; i < nx; i++) {
        row = dfdy + (size_t)i * (size_t)ny;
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
    row = dfdy + (size_t)nx * (size_t)ny;
    for (j = 0; j <= nx; j++)
        row[j] = 0.0;
    dfdt[nx] = 0.0;
    if (m->joint_forces) {
        for (j = 0; j < nx; j++)
            row[j] = power_slope(s, tau0, dfdy + j, ny, s->dtau_dx + j, nx);
        dfdt[nx] = power_slope(s, tau0, dfdt, 1, s->dtau_dt, 1);
        return;
    }
    for (k = 0; k < nt; k++) {
        const int d = m->driven_q[k];
        const double *rd = dfdy + (size_t)d * (size_t)ny;
        for (j = 0; j < nx; j++)
            row[j] += s->dtau_dx[k * nx + j] * s->f0[d] + tau0[k] * rd[j];
        dfdt[nx] += s->dtau_dt[k] * s->f0[d] + tau0[k] * dfdt[d];
    }
}

static int jacobian_at(sim *s, double t, const double y[], double *dfdy, double dfdt[])
{
    const int nx = s->nx, ny = nx + 1, nt = s->m->ntau;
    double *tau0 = s->tau;
    int i, status;

    s->njac++;
    status = sim_applied_torque(s, t, y, NULL, tau0, NULL);
    if (status)
        return status;
    if (s->held) {
        for (i = 0; i < nt * nx; i++)
            s->dtau_dx[i] = 0.0;
        for (i = 0; i < nt; i++)
            s->dtau_dt[i] = 0.0;
    } else {
        status = law_derivatives(s, t, y, tau0);
        if (status)
            return status;
    }
    assemble(s, y, tau0, dfdy, dfdt);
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

int sim_jacobian(double t, const double y[], double *dfdy, double dfdt[], void *params)
{
    return jacobian_at(params, t, y, dfdy, dfdt);
}

int ws_sim_jacobian(const ws_sim_config *cfg, double t, const double y[], const double tau_held[],
                    double dfdy[], double dfdt[])
{
    gsl_error_handler_t *old_handler = gsl_set_error_handler_off();
    sim s;
    int status = GSL_EINVAL;
    if (sim_config_ok(cfg) && cfg->model->rhs_jacobian) {
        status = sim_init(&s, cfg, 0);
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
