/* run_result.c: one run's figures (see run_result.h). */
#include "run_result.h"

#include <stdlib.h>
#include <string.h>

#include "carve.h"

int ws_run_result_alloc(ws_run_result *res, const ws_model *m)
{
    const ws_part parts[] = { { &res->peak_tau, (size_t)m->ntau }, { &res->peak_speed, (size_t)m->ntau } };
    memset(res, 0, sizeof *res);
    res->mem = ws_carve(parts, sizeof parts / sizeof parts[0]);
    res->mu_wheel = -1;
    return res->mem ? 0 : -1;
}

void ws_run_result_clear(ws_run_result *res, const ws_model *m)
{
    ws_run_result keep = *res;
    memset(res, 0, sizeof *res);
    res->mem = keep.mem;
    res->peak_tau = keep.peak_tau;
    res->peak_speed = keep.peak_speed;
    res->observe = keep.observe;
    res->observe_ctx = keep.observe_ctx;
    memset(res->peak_tau, 0, sizeof(double) * (size_t)m->ntau);
    memset(res->peak_speed, 0, sizeof(double) * (size_t)m->ntau);
    res->mu_wheel = -1;
}

void ws_run_result_free(ws_run_result *res)
{
    free(res->mem);
    res->mem = NULL;
}

const char *ws_run_status_name(ws_run_status s)
{
    static const char *const names[] = { "reached", "missed", "done", "refused", "bad", "failed" };
    return names[s];
}
