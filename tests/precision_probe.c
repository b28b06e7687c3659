/* precision_probe: evaluates one generated model (double, or float with
 * <NAME>_REAL_FLOAT) at deterministic random points and prints, per point, the
 * exact inputs it used and its rhs, H, h and rhs_jacobian, all as C99 hex floats (%a), so
 * that test_precision can compare them with the 50-digit reference.
 * Built once per model and precision: -DMODEL=hilare -DMODEL_HEADER='"hilare.h"'. */
#include <stdio.h>
#include <string.h>

#include MODEL_HEADER

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define FN(name) CAT(MODEL, CAT(_, name))
#define REAL CAT(MODEL, _real)
#define PARAMS CAT(MODEL, _params)
#define NQ CAT(MODEL_UPPER, _NQ)
#define NNU CAT(MODEL_UPPER, _NNU)
#define NTAU CAT(MODEL_UPPER, _NTAU)
#define NX CAT(MODEL_UPPER, _NX)
#define NPARAM CAT(MODEL_UPPER, _NPARAM)
#define NCASTOR CAT(MODEL_UPPER, _NCASTOR)
#define NSTEER CAT(MODEL_UPPER, _NSTEER)

/* splitmix64: a fixed, portable sequence. */
static unsigned long long state = 0x2545F4914F6CDD1DULL;
static double uniform(double lo, double hi)
{
    unsigned long long z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return lo + (hi - lo) * (double)(z >> 11) / 9007199254740992.0;
}

static void print_array(const char *label, const REAL *v, int n)
{
    int i;
    printf(" %s", label);
    for (i = 0; i < n; ++i) printf(" %a", (double)v[i]);
}

int main(void)
{
    const int points = 200;
    int k, i;
    PARAMS defaults;
    REAL pd[NPARAM];
    typedef char params_are_a_flat_array[sizeof(PARAMS) == sizeof pd ? 1 : -1];
    (void)sizeof(params_are_a_flat_array);
    FN(params_default)(&defaults);
    memcpy(pd, &defaults, sizeof pd);
    for (k = 0; k < points; ++k) {
        REAL x[NX], tau[NTAU], pv[NPARAM], xdot[NX], H[NNU * NNU], h[NNU], Jx[NX * NX], Jtau[NX * NTAU];
        PARAMS p;
        /* Steering coordinates within +-1 rad, as mechanisms allow: a car's
         * velocity rows degenerate at pi/2, where no evaluation is accurate. */
        for (i = 0; i < NQ; ++i) {
            int steer = i >= 3 + NCASTOR && i < 3 + NCASTOR + NSTEER;
            x[i] = (REAL)(steer ? uniform(-1.0, 1.0) : uniform(-3.1, 3.1));
        }
        for (i = 0; i < NNU; ++i) x[NQ + i] = (REAL)uniform(-2.0, 2.0);
        for (i = 0; i < NTAU; ++i) tau[i] = (REAL)uniform(-5.0, 5.0);
        /* Each default scaled into [0.5, 2]; a zero default (massless part) stays zero. */
        for (i = 0; i < NPARAM; ++i) pv[i] = (REAL)(pd[i] * uniform(0.5, 2.0));
        memcpy(&p, pv, sizeof p);
        FN(rhs)(x, tau, &p, xdot);
        FN(reduced_mass)(x, &p, H);
        FN(reduced_bias)(x, x + NQ, &p, h);
        FN(rhs_jacobian)(x, tau, &p, Jx, Jtau);
        print_array("q", x, NQ);
        print_array("nu", x + NQ, NNU);
        print_array("tau", tau, NTAU);
        print_array("p", pv, NPARAM);
        print_array("rhs", xdot, NX);
        print_array("H", H, NNU * NNU);
        print_array("h", h, NNU);
        print_array("Jx", Jx, NX * NX);
        print_array("Jtau", Jtau, NX * NTAU);
        printf("\n");
    }
    return 0;
}
