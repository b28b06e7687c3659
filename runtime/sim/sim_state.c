/* sim_state.c: the simulator's configuration check, and its state with all
 * its arrays in one block (see sim_state.h). */
#include "sim_state.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>

int sim_config_ok(const ws_sim_config *c)
{
    const ws_model *m = c->model;
    int i;
    if (!m || !c->p_plant || !c->torque || !c->stepper || !c->x0 || !c->row)
        return 0;
    if (ws_sim_stepper_implicit(c->stepper) && !m->rhs_jacobian)
        return 0;
    if (!c->exact_output && !sim_stepper_gives_f(c->stepper))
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

/* The arrays' places in the block at base, or with base NULL only the
 * doubles they take: the one statement of the layout, so that the size
 * and the offsets cannot disagree. Returns that size. */
static size_t layout(sim *s, double *base, int run, double **cache_p, double **dense_mem)
{
    const ws_model *m = s->m;
    const size_t nx = (size_t)s->nx, ny = nx + 1, nt = (size_t)m->ntau, nnu = (size_t)m->nnu;
    size_t used = 0;
#define TAKE(ptr, n) ((ptr) = base ? base + used : NULL, used += (n))
    TAKE(s->tau, nt);
    TAKE(s->tau_held, nt);
    TAKE(s->tau_p, nt);
    TAKE(s->tau_m, nt);
    TAKE(s->dtau_dt, nt);
    TAKE(s->H, nnu * nnu);
    TAKE(s->Jx, nx * nx);
    TAKE(s->Jtau, nx * nt);
    TAKE(s->dtau_dx, nx * nt);
    TAKE(s->y_h, ny);
    TAKE(s->f0, ny);
    TAKE(s->dH, nnu * nnu);
    TAKE(s->dh, nnu);
    TAKE(s->dE, nnu * nt);
    TAKE(s->Q, (size_t)m->nq);
    TAKE(s->qd_d, (size_t)m->nq);
    TAKE(s->tau_d, nt);
    TAKE(*cache_p, (size_t)m->nparam);
    if (run) {
        TAKE(s->y, ny);
        TAKE(s->dydt, ny);
        TAKE(s->row_tau, nt);
        if (s->dense) {
            TAKE(s->dense->yi, ny);
            TAKE(*dense_mem, ws_dense_size((int)ny));
        }
    }
#undef TAKE
    return used;
}

int sim_init(sim *s, const ws_sim_config *cfg, int run)
{
    const ws_model *m = cfg->model;
    double *cache_p, *dense_mem;
    memset(s, 0, sizeof *s);
    s->cfg = cfg;
    s->m = m;
    s->nx = m->nq + m->nnu;
    s->sampled = cfg->control_rate > 0.0;
    s->held = s->sampled || cfg->hold_between_breaks;
    s->dyn = m->dynamics && m->nnu <= WS_DYN_MAX_NU && m->ntau <= WS_DYN_MAX_TAU;
    s->what = "";
    s->k_out = 1.0;
    if (run && !cfg->exact_output)
        s->dense = &s->dense_store;
    s->mem = malloc(sizeof(double) * layout(s, NULL, run, &cache_p, &dense_mem));
    s->saturated = calloc((size_t)m->ntau + 1, sizeof(int));
    if (!s->mem || !s->saturated)
        return GSL_ENOMEM;
    layout(s, s->mem, run, &cache_p, &dense_mem);
    ws_dynamics_cache_init(&s->cache, cache_p);
    s->cacheable = ws_dynamics_cacheable(m);
    s->sys.function = sim_rhs;
    s->sys.jacobian = m->rhs_jacobian ? sim_jacobian : NULL;
    s->sys.dimension = (size_t)s->nx + 1;
    s->sys.params = s;
    if (s->dense) {
        ws_dense_init(&s->dense->d, s->nx + 1, dense_mem);
        s->dense->h_cap = HUGE_VAL;
    }
    return 0;
}

void sim_free(sim *s)
{
    free(s->mem);
    free(s->saturated);
}
