/* describe.c: the built-in models, listed and described (see describe.h). */
#include "describe.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "message.h"

const ws_model *ws_model_named(const char *option, const char *name)
{
    int i;
    for (i = 0; ws_models[i]; i++)
        if (strcmp(ws_models[i]->name, name) == 0)
            return ws_models[i];
    char line[1024];
    size_t used;
    ws_message(line, sizeof line, "%s %s: unknown model; models/%s.toml is built in by the next make "
               "(known:", option, name, name);
    for (i = 0; ws_models[i] && (used = strlen(line)) + 2 < sizeof line; i++)
        snprintf(line + used, sizeof line - used, " %s", ws_models[i]->name);
    fprintf(stderr, "wheelsim: %s)\n", line);
    return NULL;
}

void ws_list_models(FILE *f)
{
    int i;
    for (i = 0; ws_models[i]; i++)
        fprintf(f, "%s\t%s\tnq %d, nnu %d, ntau %d, %d castor(s), %d steering, class (%d,%d)\n",
                ws_models[i]->name, ws_models[i]->source, ws_models[i]->nq, ws_models[i]->nnu,
                ws_models[i]->ntau, ws_models[i]->ncastor, ws_models[i]->nsteer,
                ws_models[i]->mobility_degree, ws_models[i]->steer_degree);
}

/* The steering limits and castor ranges the planners respect, when the model has any. */
static void limits(FILE *f, const ws_model *m)
{
    int i;
    if (!m->steer_limit)
        return;
    fprintf(f, "steering limits and castor ranges (rad):");
    for (i = 0; i < m->nsteer; i++)
        if (m->steer_limit[i] > 0)
            fprintf(f, " |%s| <= %g", m->q_names[m->steer_q[i]], m->steer_limit[i]);
        else
            fprintf(f, " %s none", m->q_names[m->steer_q[i]]);
    for (i = 0; i < m->ncastor; i++)
        if (m->castor_range[2 * i] <= m->castor_range[2 * i + 1])
            fprintf(f, " %s in [%g, %g]", m->q_names[m->castor_q[i]], m->castor_range[2 * i],
                    m->castor_range[2 * i + 1]);
    fprintf(f, "\n");
}

void ws_describe(FILE *f, const ws_model *m)
{
    double *p = malloc(sizeof(double) * (size_t)(m->nparam > 0 ? m->nparam : 1));
    int i;
    fprintf(f, "model %s (from %s): Campion class (%d,%d), %d velocities in nu, %d constraint rows\n",
            m->name, m->source, m->mobility_degree, m->steer_degree, m->nnu, m->nc);
    fprintf(f, "parameters (--param NAME=VALUE sets a base one; the derived ones follow it):\n");
    if (p)
        m->params_default(p);
    for (i = 0; i < m->nparam; i++) {
        const char *expr = m->param_expr ? m->param_expr[i] : "";
        fprintf(f, "  %-12s %-14.10g %-10s %s [%s%s]\n", m->param_names[i], p ? p[i] : NAN,
                m->param_units[i], m->param_docs[i], expr[0] ? "derived = " : "base", expr);
    }
    fprintf(f, "state x = [q; nu] (--init, %d values):", m->nq + m->nnu);
    for (i = 0; i < m->nq; i++)
        fprintf(f, " %s", m->q_names[i]);
    for (i = 0; i < m->nnu; i++)
        fprintf(f, " %s", m->nu_names[i]);
    if (m->nu_body) {
        fprintf(f, "\nvelocities nu on the body twist (v_x, v_y, omega):\n");
        for (i = 0; i < m->nnu - m->nsteer; i++)
            fprintf(f, "  %-12s [%g, %g, %g]\n", m->nu_names[i], m->nu_body[3 * i],
                    m->nu_body[3 * i + 1], m->nu_body[3 * i + 2]);
    } else {
        fprintf(f, "\nvelocities nu on the body twist: rows that depend on the steering "
                "coordinates (see %s_velocity_map)\n", m->name);
    }
    for (i = m->nnu - m->nsteer; i < m->nnu; i++)
        fprintf(f, "  %-12s the rate of %s\n", m->nu_names[i], m->q_names[m->steer_q[i - (m->nnu - m->nsteer)]]);
    fprintf(f, "inputs tau (--torque, --torque-limit, %d values):", m->ntau);
    for (i = 0; i < m->ntau; i++)
        fprintf(f, " %s", m->tau_names[i]);
    fprintf(f, "\nwheels (%d):", m->nwheel);
    for (i = 0; i < m->nwheel; i++) {
        static const char *const type[] = {"fixed", "castor", "steerable", "swedish"};
        const int sq = m->wheel_steer_q1 ? m->wheel_steer_q1[i] : 0, t = m->wheel_type[i];
        fprintf(f, " %s %s%s%s%s", m->wheel_names[i], t >= 0 && t <= WS_WHEEL_SWEDISH ? type[t] : "?",
                sq ? " steered by " : "", sq ? m->q_names[sq - 1] : "", i + 1 < m->nwheel ? "," : "");
    }
    fprintf(f, "\n");
    limits(f, m);
    free(p);
}
