/* output_rows.c: the rows, the probe and the step callback a run delivers
 * (see sim.h). */
#include "sim_state.h"

const char sim_row_failed[] = "writing an output row failed";

/* The row at (t, y). */
static int sample(sim *s, double t, const double y[], double *dydt, double *tau, ws_sim_row *out)
{
    const ws_sim_config *cfg = s->cfg;
    ws_sim_row row;
    int status = sim_eval(s, t, y, dydt, tau);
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

int sim_emit_probe(sim *s, double t, const double y[], double *dydt, double *tau)
{
    ws_sim_row row;
    int status = sample(s, t, y, dydt, tau, &row);
    if (!status)
        s->cfg->probe(s->cfg->row_ctx, &row);
    return status;
}

int sim_emit_row(sim *s, double t, const double y[], double *dydt, double *tau)
{
    ws_sim_row row;
    int status = sample(s, t, y, dydt, tau, &row);
    if (status)
        return status;
    status = s->cfg->row(s->cfg->row_ctx, &row);
    if (status)
        s->what = sim_row_failed;
    return status;
}

int sim_after_step(sim *s, double t0, double t, const double y[], double *dydt, double *tau)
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
