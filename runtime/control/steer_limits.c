/* steer_limits.c: a run against the model's steering limits (see steer_limits.h). */
#include "steer_limits.h"

#include <math.h>

#include "message.h"

/* The peak |sigma_k| over the samples and its time, against the limit. */
typedef struct peak {
    double angle, t;
} peak;

static void track(peak *pk, double sigma, double t)
{
    if (fabs(sigma) > fabs(pk->angle))
        pk->angle = sigma, pk->t = t;
}

static int beyond(const ws_model *m, int k, const peak *pk, char *err, size_t errlen)
{
    const double limit = m->steer_limit[k];
    if (!(limit > 0.0) || fabs(pk->angle) <= limit)
        return 0;
    return ws_message(err, errlen, "steering coordinate %s would need %.4g rad at t = %.4g s, "
                      "beyond its limit %.4g rad", m->q_names[m->steer_q[k]], pk->angle, pk->t, limit);
}

int ws_limits_flat(const ws_model *m, const ws_plan *pl, char *err, size_t errlen)
{
    peak pk = { 0.0, 0.0 };
    ws_ref r;
    int i;
    if (!m->steer_limit || !pl->ax.steered || m->nsteer != 1)
        return 0;
    for (i = 0; i <= WS_LIMIT_SAMPLES; i++) {
        const double t = pl->tf * i / WS_LIMIT_SAMPLES;
        ws_plan_eval(pl, t, &r);
        track(&pk, r.sigma, t);
    }
    return beyond(m, 0, &pk, err, errlen);
}

int ws_limits_posture(const ws_model *m, const ws_posture_plan *pl, char *err, size_t errlen)
{
    peak pk[WS_POSTURE_MAX_NU] = { { 0.0, 0.0 } };
    ws_posture_ref r;
    int i, k;
    if (!m->steer_limit || m->nsteer > WS_POSTURE_MAX_NU)
        return 0;
    for (i = 0; i <= WS_LIMIT_SAMPLES; i++) {
        const double t = pl->tf * i / WS_LIMIT_SAMPLES;
        if (ws_posture_plan_eval(pl, t, &r))
            continue;   /* init accepted the plan: its own refusals come first */
        for (k = 0; k < m->nsteer; k++)
            track(&pk[k], r.sigma[k], t);
    }
    for (k = 0; k < m->nsteer; k++)
        if (beyond(m, k, &pk[k], err, errlen))
            return -1;
    return 0;
}

int ws_limits_start(const ws_model *m, const double x0[], char *err, size_t errlen)
{
    int k;
    if (!m->steer_limit)
        return 0;
    for (k = 0; k < m->nsteer; k++) {
        const peak pk = { x0[m->steer_q[k]], 0.0 };
        if (beyond(m, k, &pk, err, errlen))
            return -1;
    }
    for (k = 0; k < m->ncastor; k++) {
        const double lo = m->castor_range[2 * k], hi = m->castor_range[2 * k + 1];
        const double beta = ws_wrap_angle(x0[m->castor_q[k]]);
        if (lo <= hi && (beta < lo || beta > hi))
            return ws_message(err, errlen, "castor angle %s would be %.4g rad at t = 0 s, outside "
                              "its range [%.4g, %.4g] rad", m->q_names[m->castor_q[k]], beta, lo, hi);
    }
    return 0;
}
