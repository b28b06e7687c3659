/* model_functions.c: the descriptor's functions as a table, and their batch
 * loops (see model_functions.h). */
#include "model_functions.h"

#include <stddef.h>
#include <string.h>

/* The sizes a shape is made of. */
typedef enum {
    D_1, D_2, D_3, D_NQ, D_NX, D_NNU, D_NTAU, D_NC, D_NPARAM, D_NWHEEL, D_NSTEERABLE, D_NSTEER,
    D_NCASTOR, D_NCHECK, D_NGEO, D_NMEASURED
} dim;

/* How the descriptor's pointer is called: P the parameter vector, A an
 * argument, O an output, R a returned double. */
typedef enum { K_PO, K_PAO, K_APO, K_AAPO, K_AAPOO, K_APOOOO, K_APR } kind;

enum { MAX_SLOTS = 6 };

typedef struct entry {
    const char *name;
    size_t offset;           /* of the pointer in ws_model */
    kind kind;
    const char *args, *outputs;
    dim shape[MAX_SLOTS][2]; /* rows, columns of each slot: arguments, p, outputs */
} entry;

#define AT(field) offsetof(ws_model, field)
#define P { D_NPARAM, D_1 }
#define V(d) { d, D_1 }
static const entry table[] = {
    { "rhs", AT(rhs), K_AAPO, "x tau", "xdot", { V(D_NX), V(D_NTAU), P, V(D_NX) } },
    { "dynamics", AT(dynamics), K_APOOOO, "x", "H h E qdot",
      { V(D_NX), P, { D_NNU, D_NNU }, V(D_NNU), { D_NNU, D_NTAU }, V(D_NQ) } },
    { "kinetic_energy", AT(kinetic_energy), K_APR, "x", "T", { V(D_NX), P, V(D_1) } },
    { "constraint_matrix", AT(constraint_matrix), K_APO, "q", "A", { V(D_NQ), P, { D_NC, D_NQ } } },
    { "null_space", AT(null_space), K_APO, "q", "S", { V(D_NQ), P, { D_NQ, D_NNU } } },
    { "mass_matrix", AT(mass_matrix), K_APO, "q", "M", { V(D_NQ), P, { D_NQ, D_NQ } } },
    { "bias_forces", AT(bias_forces), K_AAPO, "q qdot", "V", { V(D_NQ), V(D_NQ), P, V(D_NQ) } },
    { "reduced_mass", AT(reduced_mass), K_APO, "q", "H", { V(D_NQ), P, { D_NNU, D_NNU } } },
    { "reduced_bias", AT(reduced_bias), K_AAPO, "q nu", "h", { V(D_NQ), V(D_NNU), P, V(D_NNU) } },
    { "input_map", AT(input_map), K_APO, "q", "E", { V(D_NQ), P, { D_NNU, D_NTAU } } },
    { "constraint_forces", AT(constraint_forces), K_AAPO, "x tau", "lambda",
      { V(D_NX), V(D_NTAU), P, V(D_NC) } },
    { "contact_forces", AT(contact_forces), K_AAPO, "x tau", "F",
      { V(D_NX), V(D_NTAU), P, { D_NWHEEL, D_2 } } },
    { "normal_loads", AT(normal_loads), K_AAPO, "x nudot", "N", { V(D_NX), V(D_NNU), P, V(D_NWHEEL) } },
    { "inverse_dynamics", AT(inverse_dynamics), K_AAPO, "x nudot", "tau",
      { V(D_NX), V(D_NNU), P, V(D_NTAU) } },
    { "rhs_jacobian", AT(rhs_jacobian), K_AAPOO, "x tau", "Jx Jtau",
      { V(D_NX), V(D_NTAU), P, { D_NX, D_NX }, { D_NX, D_NTAU } } },
    { "rhs_param_jacobian", AT(rhs_param_jacobian), K_AAPO, "x tau", "Jp",
      { V(D_NX), V(D_NTAU), P, { D_NX, D_NPARAM } } },
    { "wheel_speeds", AT(wheel_speeds), K_APO, "x", "dphi", { V(D_NX), P, V(D_NWHEEL) } },
    { "odometry", AT(odometry), K_AAPO, "q dphi_measured", "nu",
      { V(D_NQ), V(D_NMEASURED), P, V(D_NNU) } },
    { "velocity_map", AT(velocity_map), K_APO, "q", "N", { V(D_NQ), P, { D_NNU, D_NQ } } },
    { "body_twist", AT(body_twist), K_AAPO, "q nu", "twist", { V(D_NQ), V(D_NNU), P, V(D_3) } },
    { "steering_angles", AT(steering_angles), K_APO, "q", "beta", { V(D_NQ), P, V(D_NSTEERABLE) } },
    { "steering_jacobian", AT(steering_jacobian), K_APO, "q", "dbeta",
      { V(D_NQ), P, { D_NSTEERABLE, D_NSTEER } } },
    { "castor_trail", AT(castor_trail), K_PAO, "twist", "beta", { V(D_3), P, V(D_NCASTOR) } },
    { "check_values", AT(check_values), K_PO, "", "values", { P, V(D_NCHECK) } },
    { "wheel_geometry", AT(wheel_geometry), K_PO, "", "geometry", { P, { D_NWHEEL, D_NGEO } } },
};
#undef V
#undef P
#undef AT
enum { NTABLE = sizeof table / sizeof table[0] };

static int size_of(const ws_model *m, dim d)
{
    switch (d) {
    case D_1: return 1;
    case D_2: return 2;
    case D_3: return 3;
    case D_NQ: return m->nq;
    case D_NX: return m->nq + m->nnu;
    case D_NNU: return m->nnu;
    case D_NTAU: return m->ntau;
    case D_NC: return m->nc;
    case D_NPARAM: return m->nparam;
    case D_NWHEEL: return m->nwheel;
    case D_NSTEERABLE: return m->nsteerable;
    case D_NSTEER: return m->nsteer;
    case D_NCASTOR: return m->ncastor;
    case D_NCHECK: return m->ncheck;
    case D_NGEO: return WS_WHEEL_NGEO;
    case D_NMEASURED: return m->nsteer + m->nwheel;
    }
    return 0;
}

int wdpy_function_count(void) { return NTABLE; }
const char *wdpy_function_name(int k) { return k >= 0 && k < NTABLE ? table[k].name : NULL; }
const char *wdpy_function_args(int k) { return k >= 0 && k < NTABLE ? table[k].args : NULL; }
const char *wdpy_function_outputs(int k) { return k >= 0 && k < NTABLE ? table[k].outputs : NULL; }

/* The number of words in a space-separated list. */
static int words(const char *s)
{
    int n = 0, in = 0;
    for (; *s; s++) {
        n += *s != ' ' && !in;
        in = *s != ' ';
    }
    return n;
}

static int nslots(int k) { return words(table[k].args) + 1 + words(table[k].outputs); }

int wdpy_shape(const ws_model *m, int k, int j, int *rows, int *cols)
{
    if (k < 0 || k >= NTABLE || j < 0 || j >= nslots(k))
        return -1;
    *rows = size_of(m, table[k].shape[j][0]);
    *cols = size_of(m, table[k].shape[j][1]);
    return 0;
}

int wdpy_has_function(const ws_model *m, int k)
{
    void (*f)(void);
    if (k < 0 || k >= NTABLE)
        return 0;
    /* Every pointer field has the size and representation of any other
     * function pointer: the copy only tests it for NULL. */
    memcpy(&f, (const char *)m + table[k].offset, sizeof f);
    return f != NULL;
}

typedef void (*fn_po)(const double *, double *);
typedef void (*fn_pao)(const double *, const double *, double *);
typedef void (*fn_apo)(const double *, const double *, double *);
typedef void (*fn_aapo)(const double *, const double *, const double *, double *);
typedef void (*fn_aapoo)(const double *, const double *, const double *, double *, double *);
typedef void (*fn_apoooo)(const double *, const double *, double *, double *, double *, double *);
typedef double (*fn_apr)(const double *, const double *);

/* Argument a and output o of point i. */
#define IN(a) (in[a] + i * in_stride[a])
#define OUT(o) (out[o] + i * size[o])
/* The pointer, copied into a variable of its own type, and the loop. */
#define LOOP(type, call)                                                                        \
    do {                                                                                        \
        type f;                                                                                 \
        memcpy(&f, field, sizeof f);                                                            \
        for (i = 0; i < n; i++)                                                                 \
            call;                                                                               \
    } while (0)

int wdpy_call(const ws_model *m, int k, long n, const double *const in[], const long in_stride[],
              double *const out[])
{
    long size[MAX_SLOTS], i;
    const char *field;
    int o, nin, rows, cols;
    if (!wdpy_has_function(m, k))
        return -1;
    field = (const char *)m + table[k].offset;
    nin = words(table[k].args) + 1;
    for (o = 0; nin + o < nslots(k); o++) {
        wdpy_shape(m, k, nin + o, &rows, &cols);
        size[o] = (long)rows * cols;
    }
    switch (table[k].kind) {
    case K_PO: LOOP(fn_po, f(IN(0), OUT(0))); break;
    case K_PAO: LOOP(fn_pao, f(IN(1), IN(0), OUT(0))); break;
    case K_APO: LOOP(fn_apo, f(IN(0), IN(1), OUT(0))); break;
    case K_AAPO: LOOP(fn_aapo, f(IN(0), IN(1), IN(2), OUT(0))); break;
    case K_AAPOO: LOOP(fn_aapoo, f(IN(0), IN(1), IN(2), OUT(0), OUT(1))); break;
    case K_APOOOO: LOOP(fn_apoooo, f(IN(0), IN(1), OUT(0), OUT(1), OUT(2), OUT(3))); break;
    case K_APR: LOOP(fn_apr, *OUT(0) = f(IN(0), IN(1))); break;
    }
    return 0;
}
