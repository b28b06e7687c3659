/* model_info.c: the descriptor by key (see model_info.h). */
#define _POSIX_C_SOURCE 200809L   /* open_memstream */
#include "model_info.h"

#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "describe.h"
#include "simulate.h"

#define AT(field) offsetof(ws_model, field)
static const struct { const char *key; size_t offset; } sizes[] = {
    { "nq", AT(nq) }, { "nnu", AT(nnu) }, { "ntau", AT(ntau) }, { "nc", AT(nc) },
    { "nparam", AT(nparam) }, { "ncastor", AT(ncastor) }, { "nwheel", AT(nwheel) },
    { "nsteer", AT(nsteer) }, { "nsteerable", AT(nsteerable) }, { "ncheck", AT(ncheck) },
    { "mobility_degree", AT(mobility_degree) }, { "steer_degree", AT(steer_degree) },
    { "reduced_mass_constant", AT(reduced_mass_constant) },
    { "input_map_constant", AT(input_map_constant) },
};

/* Each list, and the size that counts it. */
static const struct { const char *list; size_t offset, count; } lists[] = {
    { "q", AT(q_names), AT(nq) }, { "nu", AT(nu_names), AT(nnu) }, { "tau", AT(tau_names), AT(ntau) },
    { "param", AT(param_names), AT(nparam) }, { "param_unit", AT(param_units), AT(nparam) },
    { "param_doc", AT(param_docs), AT(nparam) }, { "wheel", AT(wheel_names), AT(nwheel) },
    { "check", AT(check_what), AT(ncheck) },
    /* Only a model with motors or friction names its inputs' units. */
    { "tau_unit", AT(tau_units), AT(ntau) },
};
#undef AT

static int int_at(const ws_model *m, size_t offset)
{
    int v;
    memcpy(&v, (const char *)m + offset, sizeof v);
    return v;
}

const ws_model *wdpy_model_at(int i)
{
    int k;
    for (k = 0; k < i && ws_models[k]; k++)
        ;
    return i >= 0 ? ws_models[k] : NULL;
}

int wdpy_size(const ws_model *m, const char *key)
{
    size_t k;
    for (k = 0; k < sizeof sizes / sizeof sizes[0]; k++)
        if (strcmp(sizes[k].key, key) == 0)
            return int_at(m, sizes[k].offset);
    return -1;
}

const char *wdpy_size_key(int k)
{
    return k >= 0 && (size_t)k < sizeof sizes / sizeof sizes[0] ? sizes[k].key : NULL;
}

const char *wdpy_name(const ws_model *m, const char *list, int i)
{
    size_t k;
    for (k = 0; k < sizeof lists / sizeof lists[0]; k++)
        if (strcmp(lists[k].list, list) == 0) {
            const char *const *names;
            if (i < 0 || i >= int_at(m, lists[k].count))
                return NULL;
            memcpy(&names, (const char *)m + lists[k].offset, sizeof names);
            return names ? names[i] : NULL;
        }
    return NULL;
}

int wdpy_driven_q(const ws_model *m, int j) { return j >= 0 && j < m->ntau ? m->driven_q[j] : -1; }

const char *wdpy_model_name(const ws_model *m) { return m->name; }
const char *wdpy_model_source(const ws_model *m) { return m->source; }
void wdpy_params_default(const ws_model *m, double p[]) { m->params_default(p); }

char *wdpy_describe(const ws_model *m)
{
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    if (!f)
        return NULL;
    ws_describe(f, m);
    if (fclose(f)) {
        free(text);
        return NULL;
    }
    return text;
}

void wdpy_text_free(char *text) { free(text); }

int wdpy_layout(int which)
{
    return which == 0 ? (int)sizeof(wdpy_summary) : which == 1 ? (int)sizeof(wdpy_output) : -1;
}
