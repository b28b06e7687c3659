/* start.c: the run's parameters and initial state (see start.h). */
#include "start.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "definite.h"
#include "message.h"
#include "model_limits.h"
#include "plan.h"

static int derived(const ws_model *m, int k)
{
    return m->param_expr && m->param_expr[k][0] != '\0';
}

/* Every bound wheelgen checked at the defaults, at p. Returns 0, or -1 with
 * the failing quantity in err, after the prefix `what`. */
static int within_bounds(const ws_model *m, const double p[], const char *what,
                         char *err, size_t errlen)
{
    double *v;
    int k;
    /* The base parameters first: a derived one is only as good as they are. */
    for (k = 0; k < m->nparam; k++)
        if (!derived(m, k) && !(fabs(p[k]) <= WS_MODEL_ABSURD))
            return ws_message(err, errlen, "%s: parameter %s = %g is absurd (beyond %g)", what,
                        m->param_names[k], p[k], WS_MODEL_ABSURD);
    for (k = 0; k < m->nparam; k++)
        if (derived(m, k) && !isfinite(p[k]))
            return ws_message(err, errlen, "%s: derived parameter %s = %s is not finite (%g)", what,
                              m->param_names[k], m->param_expr[k], p[k]);
        else if (derived(m, k) && !(fabs(p[k]) <= WS_MODEL_ABSURD))
            return ws_message(err, errlen, "%s: derived parameter %s = %s = %g is absurd (beyond %g)",
                              what, m->param_names[k], m->param_expr[k], p[k], WS_MODEL_ABSURD);
    v = malloc(sizeof(double) * (size_t)(m->ncheck > 0 ? m->ncheck : 1));
    if (!v)
        return ws_message(err, errlen, "out of memory");
    m->check_values(p, v);
    for (k = 0; k < m->ncheck; k++) {
        const int b = m->check_bound[k];
        const char *need = NULL;
        if (!(fabs(v[k]) <= WS_MODEL_ABSURD))
            need = "must be finite and at most 1e12 in size";
        else if (b == WS_BOUND_POSITIVE && !(v[k] > 0.0))
            need = "must be positive";
        else if (b == WS_BOUND_NONNEGATIVE && !(v[k] >= 0.0))
            need = "must not be negative";
        if (need) {
            int r = ws_message(err, errlen, "%s: %s (%s) %s, is %g", what, m->check_what[k],
                         m->check_text[k], need, v[k]);
            free(v);
            return r;
        }
    }
    free(v);
    return 0;
}

int ws_start_params(const ws_model *m, const ws_param_setting set[], int nset, double p_ctrl[],
                    double p_plant[], char *err, size_t errlen)
{
    char what[160];
    int i;
    m->params_default(p_ctrl);
    m->params_default(p_plant);
    for (i = 0; i < nset; i++) {
        p_plant[set[i].index] = set[i].value;
        if (!set[i].plant_only)
            p_ctrl[set[i].index] = set[i].value;
        if (m->derive_params) {
            m->derive_params(p_plant);
            m->derive_params(p_ctrl);
        }
        snprintf(what, sizeof what, "%s %s", set[i].option, set[i].text);
        if (within_bounds(m, p_plant, what, err, errlen) ||
            within_bounds(m, p_ctrl, what, err, errlen))
            return -1;
    }
    return 0;
}

/* The reduced mass matrix at x must be positive definite: else a velocity
 * has no inertia and nudot is undefined. */
static int reduced_mass_definite(const ws_model *m, const double p[], const double x[],
                                 const char *what, char *err, size_t errlen)
{
    double *H = malloc(sizeof(double) * (size_t)(m->nnu * m->nnu));
    int j;
    if (!H)
        return ws_message(err, errlen, "out of memory");
    m->reduced_mass(x, p, H);
    j = ws_definite_fails(H, m->nnu);
    free(H);
    if (j >= 0)
        return ws_message(err, errlen, "%s: velocity %s has no inertia at these parameters "
                    "(the reduced mass matrix H is singular)", what, m->nu_names[j]);
    return 0;
}

/* The body twist of the first motion, along which the castors trail at the
 * start: the flat point's forward axis when the planner supports the model
 * (the plan starts there at rest with zero yaw rate), else the first
 * velocity, read from S at q = 0, where body and world frames agree. */
static int start_twist(const ws_model *m, const double p[], double twist[3])
{
    ws_plan_axes ax;
    double *S, *q;
    int i;
    if (ws_plan_find_axes(m, p, &ax, NULL) == 0) {
        twist[0] = ax.f[0];
        twist[1] = ax.f[1];
        twist[2] = 0.0;
        return 0;
    }
    S = malloc(sizeof(double) * (size_t)(m->nq * m->nnu));
    q = calloc((size_t)m->nq, sizeof(double));
    if (!S || !q) {
        free(S);
        free(q);
        return -1;
    }
    m->null_space(q, p, S);
    for (i = 0; i < 3; i++)
        twist[i] = S[i * m->nnu];
    free(S);
    free(q);
    return 0;
}

/* At rest at from, the castors trailing the first motion. */
static int at_rest(const ws_model *m, const double p_plant[], const double from[3], double x0[],
                   char *err, size_t errlen)
{
    const int nx = m->nq + m->nnu;
    double twist[3];
    double *beta = malloc(sizeof(double) * (size_t)(m->ncastor > 0 ? m->ncastor : 1));
    int i;
    if (!beta || start_twist(m, p_plant, twist)) {
        free(beta);
        return ws_message(err, errlen, "out of memory");
    }
    for (i = 0; i < nx; i++)
        x0[i] = 0.0;
    m->castor_trail(p_plant, twist, beta);
    for (i = 0; i < m->ncastor; i++)
        x0[m->castor_q[i]] = beta[i];
    free(beta);
    x0[0] = from[0];
    x0[1] = from[1];
    x0[2] = from[2];
    for (i = 0; i < m->nq; i++)
        if (!isfinite(x0[i]))
            return ws_message(err, errlen, "model %s: castor_trail is not finite at these parameters",
                        m->name);
    return 0;
}

int ws_start_state(const ws_model *m, const double p_ctrl[], const double p_plant[],
                   const double init[], const char *init_from, const double from[3],
                   const ws_param_setting set[], int nset, double x0[], char *err, size_t errlen)
{
    char what[160];
    int i;
    if (init) {
        /* Beyond the model's sane range no state is physical (1e300 rad
         * of steering, 1e13 m/s): refused here, not found by the energy
         * balance after the run. */
        for (i = 0; i < m->nq + m->nnu; i++) {
            x0[i] = init[i];
            if (!(fabs(x0[i]) <= WS_MODEL_ABSURD))
                return ws_message(err, errlen, "%s: state %s = %g is absurd (beyond %g)", init_from,
                                  i < m->nq ? m->q_names[i] : m->nu_names[i - m->nq], x0[i], WS_MODEL_ABSURD);
        }
    } else if (at_rest(m, p_plant, from, x0, err, errlen)) {
        return -1;
    }
    if (nset > 0) {
        const int last = nset - 1;
        snprintf(what, sizeof what, "%s %s%s", set[last].option, set[last].text,
                 last > 0 ? " with the settings before it" : "");
        if (reduced_mass_definite(m, p_plant, x0, what, err, errlen) ||
            reduced_mass_definite(m, p_ctrl, x0, what, err, errlen))
            return -1;
    }
    return 0;
}
