/* rhs_bench.c: times one generated model's rhs and, for HILARE, checks and
 * times SymPy's C for the same functions on the same inputs.
 *
 * Built by scripts/bench/run, once per model, at -O2:
 *   cc -std=c99 -O2 -I<dir> -DWB_HEADER='"NAME.h"' -DWB_MODEL=NAME -DWB_UPPER=NAME_UPPER
 *      [-DWB_PEER] rhs_bench.c <dir>/NAME.c [sympy_hilare.c] -lm
 * WB_PEER links scripts/bench/sympy_hilare.py's output (flat p[] in
 * model-file order, the order of the params struct).
 *
 *   rhs_bench time REPS CALLS   median ns per rhs call over REPS repetitions of
 *                               CALLS calls; with a peer the two sides alternate
 *                               (the order flips every repetition) and the
 *                               median of the per-repetition ratios is printed
 *   rhs_bench check N           (peer only) max relative difference of H, h, E
 *                               and rhs at N random states and parameters;
 *                               exit 1 above the tolerance
 *
 * Output is one "key value" pair a line, for the run script to parse. */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include WB_HEADER

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define FN(suffix) CAT(WB_MODEL, suffix)
#define SIZE(suffix) CAT(WB_UPPER, suffix)

#define NX SIZE(_NX)
#define NQ SIZE(_NQ)
#define NNU SIZE(_NNU)
#define NTAU SIZE(_NTAU)
#define NPARAM SIZE(_NPARAM)
typedef FN(_params) wb_params;

/* Cycling through several states keeps the compiler and the branch predictor
 * from specialising on one input; 64 states fit in L1. */
#define NSTATE 64

#ifdef WB_PEER
void sympy_hilare_reduced_mass(const double q[], const double p[], double H[]);
void sympy_hilare_reduced_bias(const double q[], const double nu[], const double p[], double h[]);
void sympy_hilare_input_map(const double q[], const double p[], double E[]);
void sympy_hilare_rhs(const double x[], const double tau[], const double p[], double xdot[]);

/* The peer takes the parameters as a flat array in field order; the struct
 * has no padding exactly when its size is NPARAM doubles. */
typedef char wb_params_are_flat[sizeof(wb_params) == NPARAM * sizeof(double) ? 1 : -1];
static void params_flat(const wb_params *p, double flat[NPARAM]) { memcpy(flat, p, sizeof(wb_params)); }
#endif

static unsigned long long rng_state = 88172645463325252ULL;
/* xorshift64: deterministic, so every run times the same states. */
static double uniform(double lo, double hi)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return lo + (hi - lo) * (double)(rng_state >> 11) / 9007199254740992.0;
}

/* Angles anywhere on the circle, speeds and torques of the paper's run. */
static void random_input(double x[NX], double tau[NTAU])
{
    int i;
    for (i = 0; i < NQ; i++) x[i] = uniform(-3.14159, 3.14159);
    for (i = NQ; i < NX; i++) x[i] = uniform(-1.0, 1.0);
    for (i = 0; i < NTAU; i++) tau[i] = uniform(-2.0, 2.0);
}

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return 1e9 * (double)ts.tv_sec + (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static double xs[NSTATE][NX], taus[NSTATE][NTAU];
static volatile double sink; /* the results are used, so no call is dead */

static double time_ours(const wb_params *p, long calls)
{
    double xdot[NX], acc = 0.0, t0 = now_ns();
    long i;
    for (i = 0; i < calls; i++) {
        FN(_rhs)(xs[i % NSTATE], taus[i % NSTATE], p, xdot);
        acc += xdot[NX - 1];
    }
    sink = acc;
    return (now_ns() - t0) / (double)calls;
}

#ifdef WB_PEER
static double time_peer(const double *p, long calls)
{
    double xdot[NX], acc = 0.0, t0 = now_ns();
    long i;
    for (i = 0; i < calls; i++) {
        sympy_hilare_rhs(xs[i % NSTATE], taus[i % NSTATE], p, xdot);
        acc += xdot[NX - 1];
    }
    sink = acc;
    return (now_ns() - t0) / (double)calls;
}
#endif

static int run_time(int reps, long calls)
{
    wb_params p;
    double *ours = malloc((size_t)reps * sizeof *ours);
    int r, i;
#ifdef WB_PEER
    double *peer = malloc((size_t)reps * sizeof *peer), *ratio = malloc((size_t)reps * sizeof *ratio);
    double flat[NPARAM];
    if (!peer || !ratio) return 1;
#endif
    if (!ours) return 1;
    FN(_params_default)(&p);
    for (i = 0; i < NSTATE; i++) random_input(xs[i], taus[i]);
    time_ours(&p, calls / 10 + 1); /* warm caches and clocks */
#ifdef WB_PEER
    params_flat(&p, flat);
    time_peer(flat, calls / 10 + 1);
    for (r = 0; r < reps; r++) {
        if (r % 2) {
            peer[r] = time_peer(flat, calls);
            ours[r] = time_ours(&p, calls);
        } else {
            ours[r] = time_ours(&p, calls);
            peer[r] = time_peer(flat, calls);
        }
        ratio[r] = peer[r] / ours[r];
    }
    printf("peer_ns %.3f\n", median(peer, reps));
    printf("ratio %.3f\n", median(ratio, reps));
    free(peer);
    free(ratio);
#else
    for (r = 0; r < reps; r++) ours[r] = time_ours(&p, calls);
#endif
    printf("ours_ns %.3f\n", median(ours, reps));
    free(ours);
    return 0;
}

#ifdef WB_PEER
/* |a - b| over the largest |b| of the vector: entries of H and h can cancel
 * to near zero, so an entrywise relative error would measure the noise. */
static double vec_err(const double *a, const double *b, int n)
{
    double num = 0.0, den = 0.0;
    int i;
    for (i = 0; i < n; i++) {
        double e = fabs(a[i] - b[i]);
        if (e != e) return INFINITY; /* a NaN on either side */
        if (e > num) num = e;
        if (fabs(b[i]) > den) den = fabs(b[i]);
    }
    return den > 0.0 ? num / den : num;
}

/* Both sides round O(100) operations each (a few 1e-16 relative apiece) and
 * the 2x2 solve in rhs amplifies that by cond(H), below 1e3 for parameters
 * within a factor 2 of the defaults; 1e-10 leaves a wide margin, while any
 * difference in the derivation itself shows at 1e-3 or more. */
#define CHECK_TOL 1e-10

static int run_check(int n)
{
    static const char *what[4] = {"H", "h", "E", "rhs"};
    double worst[4] = {0, 0, 0, 0};
    int k, i, bad = 0;
    for (k = 0; k < n; k++) {
        wb_params p;
        double flat[NPARAM], x[NX], tau[NTAU], e;
        double a[NX], b[NX];
        FN(_params_default)(&p);
        params_flat(&p, flat);
        for (i = 0; i < NPARAM; i++) flat[i] *= uniform(0.5, 2.0);
        memcpy(&p, flat, sizeof p);
        random_input(x, tau);
        FN(_reduced_mass)(x, &p, a);
        sympy_hilare_reduced_mass(x, flat, b);
        if ((e = vec_err(a, b, NNU * NNU)) > worst[0]) worst[0] = e;
        FN(_reduced_bias)(x, x + NQ, &p, a);
        sympy_hilare_reduced_bias(x, x + NQ, flat, b);
        if ((e = vec_err(a, b, NNU)) > worst[1]) worst[1] = e;
        FN(_input_map)(x, &p, a);
        sympy_hilare_input_map(x, flat, b);
        if ((e = vec_err(a, b, NNU * NTAU)) > worst[2]) worst[2] = e;
        FN(_rhs)(x, tau, &p, a);
        sympy_hilare_rhs(x, tau, flat, b);
        if ((e = vec_err(a, b, NX)) > worst[3]) worst[3] = e;
    }
    for (i = 0; i < 4; i++) {
        printf("err_%s %.3e\n", what[i], worst[i]);
        if (!(worst[i] <= CHECK_TOL)) {
            fprintf(stderr, "rhs_bench: %s differs from SymPy by %.3e (relative) > %.0e\n", what[i], worst[i], CHECK_TOL);
            bad = 1;
        }
    }
    return bad;
}
#endif

static long positive(const char *s, const char *what)
{
    char *end;
    long v = strtol(s, &end, 10);
    if (*s == '\0' || *end != '\0' || v <= 0) {
        fprintf(stderr, "rhs_bench: %s: '%s' is not a positive integer\n", what, s);
        exit(2);
    }
    return v;
}

int main(int argc, char **argv)
{
    if (argc == 4 && strcmp(argv[1], "time") == 0)
        return run_time((int)positive(argv[2], "REPS"), positive(argv[3], "CALLS"));
#ifdef WB_PEER
    if (argc == 3 && strcmp(argv[1], "check") == 0) return run_check((int)positive(argv[2], "N"));
#endif
    fprintf(stderr, "usage: rhs_bench time REPS CALLS | rhs_bench check N\n");
    return 2;
}
